package io.github.qualmdp.eval;

import io.github.qualmdp.scenario.Shape;
import io.github.qualmdp.sim.World;

import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import java.util.stream.IntStream;

/**
 * The oracle grid's explicit rows near obstacles ({@link OracleGrid}): where a move along a
 * direction can meet an obstacle, T(cell, d) is estimated from sampled moves instead of the axis
 * kernels. The explicit rows of one direction: {@code cells} increasing, row r's end cells
 * {@code col[ptr[r] … ptr[r+1])} with probabilities {@code p[…]}; {@code firstOfColumn[ix]}
 * is the first r whose cell lies in column ix or beyond (length nx + 1).
 */
final class ObstacleRows {
    final int[] cells;
    final int[] ptr;
    final int[] col;
    final double[] p;
    final int[] firstOfColumn;

    ObstacleRows(int[] cells, int[] ptr, int[] col, double[] p, int nx, int ny) {
        this.cells = cells;
        this.ptr = ptr;
        this.col = col;
        this.p = p;
        this.firstOfColumn = new int[nx + 1];
        int r = 0;
        for (int ix = 0; ix <= nx; ix++) {
            while (r < cells.length && cells[r] < ix * ny) {
                r++;
            }
            firstOfColumn[ix] = r;
        }
    }

    /** Starts tried per sampled move before a cell counts as inside an obstacle. */
    private static final int FREE_TRIES = 16;

    /**
     * Which (direction, cell) pairs need explicit rows: those whose cell, stretched by the step
     * along the direction and by the kernels' reach all round, meets an obstacle's bounding box.
     */
    static boolean[][] mask(List<Shape> obstacles, int dirs, int nx, int ny, double x0, double y0,
                                            double xMax, double yMax, double cell, double step, double sigma) {
        int n = nx * ny;
        double reach = AxisKernel.TRUNCATION * sigma + 1e-9 * Math.max(1, step);
        boolean[][] isExplicit = new boolean[dirs][n];
        for (int c = 0; c < n; c++) {
            double lx = x0 + (c / ny) * cell;
            double ly = y0 + (c % ny) * cell;
            double hx = Math.min(xMax, lx + cell);
            double hy = Math.min(yMax, ly + cell);
            for (int d = 0; d < dirs; d++) {
                double[] u = World.unit(d);
                double bx0 = lx + Math.min(0, step * u[0]) - reach;
                double bx1 = hx + Math.max(0, step * u[0]) + reach;
                double by0 = ly + Math.min(0, step * u[1]) - reach;
                double by1 = hy + Math.max(0, step * u[1]) + reach;
                for (Shape s : obstacles) {
                    if (bx0 <= s.maxX() && s.minX() <= bx1 && by0 <= s.maxY() && s.minY() <= by1) {
                        isExplicit[d][c] = true;
                        break;
                    }
                }
            }
        }
        return isExplicit;
    }

    /**
     * The explicit rows of every direction: {@code samples} moves along each explicit direction of
     * every cell that has one ({@code isExplicit[d][c]}), sampled in parallel (each cell from its
     * own stream), counted by end cell.
     */
    static ObstacleRows[] estimate(World world, boolean[][] isExplicit, double x0, double y0, double xMax,
                                   double yMax, double cell, int nx, int ny, int samples, long seed) {
        int n = nx * ny;
        int[] withRows = IntStream.range(0, n).filter(c -> {
            for (boolean[] row : isExplicit) {
                if (row[c]) {
                    return true;
                }
            }
            return false;
        }).toArray();
        int[][][] ends = new int[withRows.length][][];
        IntStream.range(0, withRows.length).parallel().forEach(i -> {
            int c = withRows[i];
            ends[i] = sample(world, c, x0, y0, xMax, yMax, cell, nx, ny, samples, seed, isExplicit);
        });
        ObstacleRows[] ex = new ObstacleRows[isExplicit.length];
        for (int d = 0; d < ex.length; d++) {
            ex[d] = of(d, withRows, ends, isExplicit[d], samples, nx, ny);
        }
        return ex;
    }

    /** The sorted end cells of {@code samples} moves along each explicit direction of cell {@code c} (null for others). */
    private static int[][] sample(World world, int c, double x0, double y0, double xMax, double yMax, double cell,
                                  int nx, int ny, int samples, long seed, boolean[][] isExplicit) {
        int ix = c / ny;
        int iy = c % ny;
        double lx = x0 + ix * cell;
        double ly = y0 + iy * cell;
        double hx = Math.min(xMax, lx + cell);
        double hy = Math.min(yMax, ly + cell);
        SplittableRandom rng = new SplittableRandom(mix(seed, c));
        double[] next = new double[2];
        int[][] out = new int[isExplicit.length][];
        for (int d = 0; d < isExplicit.length; d++) {
            if (!isExplicit[d][c]) {
                continue;
            }
            int[] e = new int[samples];
            for (int k = 0; k < samples; k++) {
                double px = 0;
                double py = 0;
                boolean free = false;
                for (int tries = 0; tries < FREE_TRIES && !free; tries++) {
                    px = lx + rng.nextDouble() * (hx - lx);
                    py = ly + rng.nextDouble() * (hy - ly);
                    free = world.isFree(px, py);
                }
                if (!free) {
                    e[k] = c; // a cell inside an obstacle: never entered, kept in place
                    continue;
                }
                world.displace(px, py, d, rng.nextGaussian(), rng.nextGaussian(), next);
                e[k] = OracleGrid.index(next[0], next[1], x0, y0, cell, nx, ny);
            }
            Arrays.sort(e);
            out[d] = e;
        }
        return out;
    }

    /** The explicit rows of direction {@code d} from the sampled end cells {@code ends} of the cells {@code withRows}. */
    private static ObstacleRows of(int d, int[] withRows, int[][][] ends, boolean[] isExplicit, int samples,
                                         int nx, int ny) {
        int rows = 0;
        long nnz = 0;
        for (int i = 0; i < withRows.length; i++) {
            if (isExplicit[withRows[i]]) {
                rows++;
                nnz += distinct(ends[i][d]);
            }
        }
        int[] cells = new int[rows];
        int[] ptr = new int[rows + 1];
        int[] col = new int[(int) nnz];
        double[] p = new double[(int) nnz];
        int r = 0;
        int k = 0;
        for (int i = 0; i < withRows.length; i++) {
            int c = withRows[i];
            if (!isExplicit[c]) {
                continue;
            }
            int[] e = ends[i][d];
            for (int j = 0; j < e.length; j++) {
                if (j == 0 || e[j] != e[j - 1]) {
                    col[k++] = e[j];
                }
                p[k - 1] += 1.0 / samples;
            }
            cells[r] = c;
            ptr[++r] = k;
        }
        return new ObstacleRows(cells, ptr, col, p, nx, ny);
    }

    private static int distinct(int[] sorted) {
        int m = 0;
        for (int j = 0; j < sorted.length; j++) {
            if (j == 0 || sorted[j] != sorted[j - 1]) {
                m++;
            }
        }
        return m;
    }

    /** A generator seed of cell {@code c} from the oracle's seed: every draw of a cell comes from one stream. */
    static long mix(long seed, long c) {
        long z = seed * 0x9E3779B97F4A7C15L + c * 0xBF58476D1CE4E5B9L;
        z = (z ^ (z >>> 30)) * 0xBF58476D1CE4E5B9L;
        z = (z ^ (z >>> 27)) * 0x94D049BB133111EBL;
        return z ^ (z >>> 31);
    }
}
