package io.github.qualmdp.qtree;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * The uniform grid of the baseline as a {@link QTree} ({@link QTree#uniformGrid}): cuts at the
 * multiples of each variable's cell size, split in a balanced tree, leaves in row-major order.
 */
final class UniformGrid {
    private UniformGrid() {
    }

    /**
     * A uniform grid as a Q-tree: on each variable the cell boundaries are the multiples
     * {@code k * cellSize} strictly inside {@code (lo, hi)}, so cells are
     * {@code (k*c, (k+1)*c]} (the first closed at {@code lo}); the tree splits the first variable
     * completely (balanced: the middle boundary first), then the next inside each cell, and so on.
     * Leaves therefore run in row-major order of cells, the first variable slowest. Rewards are
     * NaN and counts 0 until {@link QTree#withStatistics}.
     */
    static QTree of(List<String> variables, double[] lo, double[] hi, double cellSize) {
        if (!(cellSize > 0) || !Double.isFinite(cellSize)) {
            throw new IllegalArgumentException("cellSize must be positive and finite, got " + cellSize);
        }
        double[] sizes = new double[lo.length];
        Arrays.fill(sizes, cellSize);
        return of(variables, lo, hi, sizes);
    }

    /**
     * A uniform grid with a cell size of its own on every variable ({@code cellSizes[v]} on
     * variable v): the cuts of variable v are the multiples of its size strictly inside
     * {@code (lo[v], hi[v])}, as {@link #of(List, double[], double[], double)} cuts them.
     */
    static QTree of(List<String> variables, double[] lo, double[] hi, double[] cellSizes) {
        for (double c : cellSizes) {
            if (!(c > 0) || !Double.isFinite(c)) {
                throw new IllegalArgumentException("cellSize must be positive and finite, got " + c);
            }
        }
        Box domain = Box.domain(lo, hi);
        if (variables.size() != lo.length || cellSizes.length != lo.length) {
            throw new IllegalArgumentException(variables.size() + " variables, " + lo.length + " bounds, "
                    + cellSizes.length + " cell sizes");
        }
        double[][] cuts = new double[lo.length][];
        for (int v = 0; v < lo.length; v++) {
            double cellSize = cellSizes[v];
            List<Double> c = new ArrayList<>();
            long k = (long) Math.floor(lo[v] / cellSize);
            for (; ; k++) {
                double b = k * cellSize;
                if (b >= hi[v]) {
                    break;
                }
                if (b > lo[v]) {
                    c.add(b);
                }
                if (c.size() > 10_000_000) {
                    throw new IllegalArgumentException("grid of cell size " + cellSize + " has too many cells");
                }
            }
            cuts[v] = c.stream().mapToDouble(Double::doubleValue).toArray();
        }
        return QTree.of(variables, domain, grid(cuts, 0, 0, cuts[0].length));
    }

    private static QNode grid(double[][] cuts, int v, int from, int to) {
        if (from >= to) {
            return v + 1 < cuts.length ? grid(cuts, v + 1, 0, cuts[v + 1].length) : QTree.leaf(Double.NaN, 0);
        }
        int mid = (from + to) >>> 1;
        return new QNode.Split(v, cuts[v][mid], grid(cuts, v, from, mid), grid(cuts, v, mid + 1, to));
    }
}
