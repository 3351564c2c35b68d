package io.github.qualmdp.eval;

import io.github.qualmdp.scenario.Area;
import io.github.qualmdp.sim.World;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;
import java.util.SplittableRandom;

/**
 * Where a policy loses against the oracle: the area cut into {@code nx × ny} cells, and in each
 * the mean of {@code J_oracle − J_model} over episodes from free starts drawn uniformly in the
 * cell, both controllers run with common random numbers (the same start and move stream per
 * episode, {@link Evaluator#atStarts}), so a cell where the two take the same decisions on every
 * path loses exactly 0. A cell in which no free start was found (inside an obstacle) is NaN. The
 * cells weigh alike in {@link #mean}, so it is not the evaluation's loss of {@code J} (whose starts
 * are uniform over the free area). Deterministic for a given seed; the loss array is copied in and
 * out.
 *
 * @param area    the area the cells cut
 * @param loss    {@code loss[i][j]} of the cell {@code i} along x and {@code j} along y, NaN without a start
 * @param perCell the episodes of a cell with free starts
 */
public record LossMap(Area area, double[][] loss, int perCell) {
    /** Draws of a start in a cell before the cell is taken for an obstacle's. */
    private static final int ATTEMPTS = 256;

    public LossMap {
        Objects.requireNonNull(area, "area");
        if (loss.length == 0 || loss[0].length == 0) {
            throw new IllegalArgumentException("no cell");
        }
        if (perCell < 1) {
            throw new IllegalArgumentException("perCell must be >= 1, got " + perCell);
        }
        double[][] copy = new double[loss.length][];
        for (int i = 0; i < loss.length; i++) {
            if (loss[i].length != loss[0].length) {
                throw new IllegalArgumentException("column " + i + " has " + loss[i].length + " cells, column 0 "
                        + loss[0].length);
            }
            copy[i] = loss[i].clone();
        }
        loss = copy;
    }

    /** A copy of the cells' losses, {@code [i][j]} with {@code i} along x. */
    @Override
    public double[][] loss() {
        double[][] copy = new double[loss.length][];
        for (int i = 0; i < loss.length; i++) {
            copy[i] = loss[i].clone();
        }
        return copy;
    }

    /**
     * The loss map of {@code model} against {@code oracle} in {@code world} with discount
     * {@code gamma}: {@code nx × ny} cells of {@code area}, {@code perCell} episodes a cell, starts
     * and streams from {@code seed}. Both controllers must be thread-safe.
     */
    public static LossMap of(World world, Area area, double gamma, Controller oracle, Controller model, int nx,
                             int ny, int perCell, long seed) {
        if (nx < 1 || ny < 1 || perCell < 1) {
            throw new IllegalArgumentException("cells " + nx + " x " + ny + ", " + perCell + " a cell");
        }
        SplittableRandom rng = new SplittableRandom(seed);
        List<double[]> starts = new ArrayList<>();
        int[][] first = new int[nx][ny];
        int[][] count = new int[nx][ny];
        double w = area.width() / nx;
        double h = area.height() / ny;
        for (int i = 0; i < nx; i++) {
            for (int j = 0; j < ny; j++) {
                first[i][j] = starts.size();
                for (int k = 0; k < perCell; k++) {
                    for (int a = 0; a < ATTEMPTS; a++) {
                        double x = area.xMin() + (i + rng.nextDouble()) * w;
                        double y = area.yMin() + (j + rng.nextDouble()) * h;
                        if (world.isFree(x, y)) {
                            starts.add(new double[] {x, y});
                            break;
                        }
                    }
                }
                count[i][j] = starts.size() - first[i][j];
            }
        }
        double[][] loss = new double[nx][ny];
        if (starts.isEmpty()) {
            for (double[] col : loss) {
                Arrays.fill(col, Double.NaN);
            }
            return new LossMap(area, loss, perCell);
        }
        Evaluator ev = Evaluator.atStarts(world, gamma, starts.toArray(new double[0][]), rng.nextLong());
        double[] jo = ev.returns(oracle);
        double[] jm = ev.returns(model);
        for (int i = 0; i < nx; i++) {
            for (int j = 0; j < ny; j++) {
                int n = count[i][j];
                double sum = 0;
                for (int e = first[i][j]; e < first[i][j] + n; e++) {
                    sum += jo[e] - jm[e];
                }
                loss[i][j] = n == 0 ? Double.NaN : sum / n;
            }
        }
        return new LossMap(area, loss, perCell);
    }

    /** Cells along x. */
    public int nx() {
        return loss.length;
    }

    /** Cells along y. */
    public int ny() {
        return loss[0].length;
    }

    /** The loss of the cell that holds {@code (x, y)} (NaN outside the area or in a cell without a start). */
    public double at(double x, double y) {
        if (!(x >= area.xMin() && x <= area.xMax() && y >= area.yMin() && y <= area.yMax())) {
            return Double.NaN;
        }
        int i = Math.min(nx() - 1, (int) ((x - area.xMin()) / area.width() * nx()));
        int j = Math.min(ny() - 1, (int) ((y - area.yMin()) / area.height() * ny()));
        return loss[i][j];
    }

    /** The largest loss of a cell (0 when none is positive). */
    public double max() {
        double m = 0;
        for (double[] col : loss) {
            for (double v : col) {
                if (v > m) {
                    m = v;
                }
            }
        }
        return m;
    }

    /** The mean loss of the cells that have starts (NaN when none has). */
    public double mean() {
        double sum = 0;
        int n = 0;
        for (double[] col : loss) {
            for (double v : col) {
                if (!Double.isNaN(v)) {
                    sum += v;
                    n++;
                }
            }
        }
        return n == 0 ? Double.NaN : sum / n;
    }
}
