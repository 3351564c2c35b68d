package io.github.qualmdp.eval;

import io.github.qualmdp.mdp.FlatMdp;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Shape;
import io.github.qualmdp.sim.World;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import java.util.stream.IntStream;

import org.apache.commons.math3.special.Erf;

/**
 * The oracle's grid MDP: cells of side {@code cell} over the area (the last column and row may be
 * narrower), cell index {@code ix · ny + iy}, the reward of a cell taken at its centre, and the
 * transitions of the true dynamics (docs/architecture.md §2) from a start point uniform in the cell's free part.
 *
 * <p>Row (cell, action) = Σ<sub>o</sub> P(o) · T(cell, direction(action, o)) over the three move
 * outcomes, where T(cell, d) is the distribution of the end cell of a displacement along direction
 * {@code d}. Where no such move can meet an obstacle, T factorises into x and y: on each axis the end
 * coordinate is the start (uniform over the cell's extent) plus the step's component plus N(0, σ²),
 * clipped to the area. Its distribution over that axis's cells is computed exactly (a uniform convolved
 * with a Gaussian, truncated at ±{@value #TRUNCATION} σ and renormalised: at most 2·10<sup>-9</sup> of
 * the mass is dropped), once per position along the axis: a {@link Kernel}, which the solver applies
 * as a stencil. When every cell is whole and the step is a whole number of cells, the distribution
 * of the end cell's offset is the same from every cell: one kernel ({@link #unit}) then serves every
 * position, axis and direction. Where a move along {@code d} can meet an obstacle (the cell stretched by the step
 * along {@code d} and by {@value #TRUNCATION} σ all round meets the obstacle's bounding box), T(cell, d)
 * is an explicit row estimated from {@code samples} moves along {@code d} from start points drawn
 * uniformly in the cell's free part (16 tries each; a start never found leaves the robot in the cell),
 * counted by end cell. Every random draw of cell {@code c} comes from one generator seeded by (seed,
 * c), so the model is a function of the world, the cell size, the samples and the seed.
 */
final class OracleGrid {
    /** Half-width, in standard deviations, of the Gaussian noise the kernels integrate over. */
    static final double TRUNCATION = 6;
    /** Starts tried per sampled move before a cell counts as inside an obstacle. */
    private static final int FREE_TRIES = 16;

    final int nx;
    final int ny;
    final double x0;
    final double y0;
    final double cell;
    final double[] reward;
    /** P(outcome o of action a) = {@code outcomeProbability[a][o]}. */
    final double[][] outcomeProbability;
    /** The direction outcome o of action a moves along = {@code outcomeDirection[a][o]}. */
    final int[][] outcomeDirection;
    /** The x kernel of a move along each direction (directions sharing a shift share the instance). */
    final Kernel[] xKernel;
    /** The y kernel of a move along each direction. */
    final Kernel[] yKernel;
    /** The explicit rows of each direction. */
    final Explicit[] explicit;
    /**
     * When the grid is translation-invariant (whole cells, a step of {@link #shiftCells} cells), the
     * one end-offset kernel of every cell and axis without the step (n = 1); else null. Every
     * kernel above is then this one, shifted by the step.
     */
    final Kernel unit;
    /** The step in cells when {@link #unit} is set, else 0. */
    final int shiftCells;

    private OracleGrid(int nx, int ny, double x0, double y0, double cell, double[] reward,
                       double[][] outcomeProbability, int[][] outcomeDirection, Kernel[] xKernel, Kernel[] yKernel,
                       Explicit[] explicit, Kernel unit, int shiftCells) {
        this.nx = nx;
        this.ny = ny;
        this.x0 = x0;
        this.y0 = y0;
        this.cell = cell;
        this.reward = reward;
        this.outcomeProbability = outcomeProbability;
        this.outcomeDirection = outcomeDirection;
        this.xKernel = xKernel;
        this.yKernel = yKernel;
        this.explicit = explicit;
        this.unit = unit;
        this.shiftCells = shiftCells;
    }

    /**
     * One axis's end-cell distribution for a move with a fixed shift, per start position {@code j}:
     * P(end index = clamp(j + lo + k, 0, n−1) | start in cell j) = {@code w[k · n + j]}, for k in
     * [0, band). Clamping the index is exact: the area clips the end coordinate into the edge cell.
     */
    static final class Kernel {
        final int n;
        final int lo;
        final int band;
        final double[] w;

        Kernel(int n, int lo, int band, double[] w) {
            this.n = n;
            this.lo = lo;
            this.band = band;
            this.w = w;
        }

        /** This one-position kernel at every position of an axis of {@code cells}, offsets moved by {@code shift}. */
        Kernel replicated(int cells, int shift) {
            double[] r = new double[band * cells];
            for (int k = 0; k < band; k++) {
                Arrays.fill(r, k * cells, (k + 1) * cells, w[k * n]);
            }
            return new Kernel(cells, lo + shift, band, r);
        }

        /** The weight of offset {@code k} at position {@code j}. */
        double weight(int k, int j) {
            return w[k * n + j];
        }
    }

    /**
     * The explicit rows T(cell, d) of one direction: {@code cells} increasing, row r's end cells
     * {@code col[ptr[r] … ptr[r+1])} with probabilities {@code p[…]}; {@code firstOfColumn[ix]}
     * is the first r whose cell lies in column ix or beyond (length nx + 1).
     */
    static final class Explicit {
        final int[] cells;
        final int[] ptr;
        final int[] col;
        final double[] p;
        final int[] firstOfColumn;

        Explicit(int[] cells, int[] ptr, int[] col, double[] p, int nx, int ny) {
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
    }

    /** Whether {@code extent} is {@code n} whole cells (to 1e-9 of a cell). */
    private static boolean whole(double extent, double cell, int n) {
        return Math.abs(extent / cell - n) < 1e-9 * Math.max(1, n);
    }

    static int cells(double extent, double cell) {
        return Math.max(1, (int) Math.ceil(extent / cell - 1e-9));
    }

    /** The grid model of {@code world} (see the class comment). */
    static OracleGrid estimate(Scenario scenario, World world, double cell, int samples, long seed) {
        double x0 = scenario.area().xMin();
        double y0 = scenario.area().yMin();
        double xMax = scenario.area().xMax();
        double yMax = scenario.area().yMax();
        int nx = cells(xMax - x0, cell);
        int ny = cells(yMax - y0, cell);
        int n = nx * ny;
        int actions = world.schema().actions().size();
        double step = scenario.step();
        double sigma = scenario.noise().sigma();
        double[][] op = new double[actions][3];
        int[][] od = new int[actions][3];
        for (int a = 0; a < actions; a++) {
            for (int o = 0; o < 3; o++) {
                op[a][o] = world.outcomeProbability(o);
                od[a][o] = World.direction(a, o);
            }
        }
        int dirs = actions;
        Kernel[] xk = new Kernel[dirs];
        Kernel[] yk = new Kernel[dirs];
        Kernel[] xByShift = new Kernel[3];
        Kernel[] yByShift = new Kernel[3];
        // translation-invariant when every cell is whole and the step is a whole number of cells
        double ratio = step / cell;
        int shiftCells = (int) Math.round(ratio);
        boolean uniform = Math.abs(ratio - shiftCells) < 1e-9 * Math.max(1, ratio)
                && whole(xMax - x0, cell, nx) && whole(yMax - y0, cell, ny);
        Kernel unit = uniform ? axis(1, 0, cell, cell, 0, sigma) : null;
        for (int d = 0; d < dirs; d++) {
            double[] u = World.unit(d);
            int sx = (int) Math.signum(u[0]) + 1;
            int sy = (int) Math.signum(u[1]) + 1;
            if (xByShift[sx] == null) {
                xByShift[sx] = uniform ? unit.replicated(nx, (sx - 1) * shiftCells)
                        : axis(nx, x0, xMax, cell, step * u[0], sigma);
            }
            if (yByShift[sy] == null) {
                yByShift[sy] = uniform ? unit.replicated(ny, (sy - 1) * shiftCells)
                        : axis(ny, y0, yMax, cell, step * u[1], sigma);
            }
            xk[d] = xByShift[sx];
            yk[d] = yByShift[sy];
        }
        double[] reward = new double[n];
        for (int c = 0; c < n; c++) {
            int ix = c / ny;
            int iy = c % ny;
            double lx = x0 + ix * cell;
            double ly = y0 + iy * cell;
            reward[c] = world.reward((lx + Math.min(xMax, lx + cell)) / 2, (ly + Math.min(yMax, ly + cell)) / 2);
        }
        // which (cell, direction) pairs need explicit rows
        List<Shape> obstacles = scenario.obstacles();
        double reach = TRUNCATION * sigma + 1e-9 * Math.max(1, step);
        boolean[][] isExplicit = new boolean[dirs][n];
        int[] explicitDirs = new int[n];
        for (int c = 0; c < n; c++) {
            int ix = c / ny;
            int iy = c % ny;
            double lx = x0 + ix * cell;
            double ly = y0 + iy * cell;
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
                        explicitDirs[c]++;
                        break;
                    }
                }
            }
        }
        int[] withRows = IntStream.range(0, n).filter(c -> explicitDirs[c] > 0).toArray();
        int[][][] ends = new int[withRows.length][][];
        IntStream.range(0, withRows.length).parallel().forEach(i -> {
            int c = withRows[i];
            ends[i] = sample(world, c, x0, y0, xMax, yMax, cell, nx, ny, samples, seed, isExplicit);
        });
        Explicit[] ex = new Explicit[dirs];
        for (int d = 0; d < dirs; d++) {
            ex[d] = explicitRows(d, withRows, ends, isExplicit[d], samples, nx, ny);
        }
        return new OracleGrid(nx, ny, x0, y0, cell, reward, op, od, xk, yk, ex, unit, uniform ? shiftCells : 0);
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
                e[k] = index(next[0], next[1], x0, y0, cell, nx, ny);
            }
            Arrays.sort(e);
            out[d] = e;
        }
        return out;
    }

    private static Explicit explicitRows(int d, int[] withRows, int[][][] ends, boolean[] isExplicit, int samples,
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
        return new Explicit(cells, ptr, col, p, nx, ny);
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

    /**
     * The kernel of one axis with {@code n} cells from {@code origin} (the last one ending at
     * {@code max}), for a move of {@code shift} plus N(0, σ²).
     */
    static Kernel axis(int n, double origin, double max, double cell, double shift, double sigma) {
        int[] first = new int[n];
        double[][] probs = new double[n][];
        int lo = Integer.MAX_VALUE;
        int hi = Integer.MIN_VALUE;
        for (int j = 0; j < n; j++) {
            double l = origin + j * cell;
            double w = Math.min(max, l + cell) - l;
            double from = l + shift - TRUNCATION * sigma;
            double to = l + w + shift + TRUNCATION * sigma;
            int kMin = (int) Math.floor((from - origin) / cell);
            int kMax = (int) Math.floor((to - origin) / cell);
            double[] p = new double[kMax - kMin + 1];
            double sum = 0;
            double below = endCdf(origin + kMin * (double) cell, l, w, shift, sigma);
            for (int k = kMin; k <= kMax; k++) {
                double above = endCdf(origin + (k + 1) * (double) cell, l, w, shift, sigma);
                double q = Math.max(0, above - below);
                p[k - kMin] = q;
                sum += q;
                below = above;
            }
            for (int k = 0; k < p.length; k++) {
                p[k] /= sum;
            }
            first[j] = kMin;
            probs[j] = p;
            lo = Math.min(lo, kMin - j);
            hi = Math.max(hi, kMax - j);
        }
        int band = hi - lo + 1;
        double[] wts = new double[band * n];
        for (int j = 0; j < n; j++) {
            int k0 = first[j] - j - lo;
            for (int k = 0; k < probs[j].length; k++) {
                wts[(k0 + k) * n + j] = probs[j][k];
            }
        }
        return new Kernel(n, lo, band, wts);
    }

    /**
     * P(l + w·U + shift + σZ &lt; t) for U uniform on [0, 1) and Z standard normal:
     * (σ/w)·[G((t−l−shift)/σ) − G((t−l−shift−w)/σ)] with G(z) = zΦ(z) + φ(z) the antiderivative of Φ.
     */
    static double endCdf(double t, double l, double w, double shift, double sigma) {
        double a = t - l - shift;
        if (sigma == 0) {
            return Math.min(1, Math.max(0, a / w));
        }
        return Math.min(1, Math.max(0, sigma / w * (g(a / sigma) - g((a - w) / sigma))));
    }

    private static double g(double z) {
        double cdf = 0.5 * Erf.erfc(-z / Math.sqrt(2));
        double pdf = Math.exp(-0.5 * z * z) / Math.sqrt(2 * Math.PI);
        return z * cdf + pdf;
    }

    static long mix(long seed, long c) {
        long z = seed * 0x9E3779B97F4A7C15L + c * 0xBF58476D1CE4E5B9L;
        z = (z ^ (z >>> 30)) * 0xBF58476D1CE4E5B9L;
        z = (z ^ (z >>> 27)) * 0x94D049BB133111EBL;
        return z ^ (z >>> 31);
    }

    static int index(double x, double y, double x0, double y0, double cell, int nx, int ny) {
        int ix = Math.min(nx - 1, Math.max(0, (int) Math.floor((x - x0) / cell)));
        int iy = Math.min(ny - 1, Math.max(0, (int) Math.floor((y - y0) / cell)));
        return ix * ny + iy;
    }

    int states() {
        return nx * ny;
    }

    int actions() {
        return outcomeDirection.length;
    }

    /** Number of explicit (cell, direction) rows. */
    int explicitRows() {
        int r = 0;
        for (Explicit e : explicit) {
            r += e.cells.length;
        }
        return r;
    }

    /**
     * Adds {@code weight · T(cell, d)} into {@code acc} (dense over cells), recording newly touched
     * cells in {@code touched}; returns the new count of touched cells.
     */
    private int addDirection(int c, int d, double weight, double[] acc, boolean[] seen, int[] touched, int m) {
        Explicit e = explicit[d];
        int r = Arrays.binarySearch(e.cells, c);
        if (r >= 0) {
            for (int k = e.ptr[r]; k < e.ptr[r + 1]; k++) {
                m = touch(e.col[k], weight * e.p[k], acc, seen, touched, m);
            }
            return m;
        }
        int ix = c / ny;
        int iy = c % ny;
        Kernel kx = xKernel[d];
        Kernel ky = yKernel[d];
        for (int a = 0; a < kx.band; a++) {
            double wa = kx.weight(a, ix);
            if (wa == 0) {
                continue;
            }
            int tx = Math.min(nx - 1, Math.max(0, ix + kx.lo + a));
            for (int b = 0; b < ky.band; b++) {
                double wb = ky.weight(b, iy);
                if (wb == 0) {
                    continue;
                }
                int ty = Math.min(ny - 1, Math.max(0, iy + ky.lo + b));
                m = touch(tx * ny + ty, weight * wa * wb, acc, seen, touched, m);
            }
        }
        return m;
    }

    private static int touch(int t, double p, double[] acc, boolean[] seen, int[] touched, int m) {
        if (!seen[t]) {
            seen[t] = true;
            touched[m++] = t;
        }
        acc[t] += p;
        return m;
    }

    /** Row (cell, action) as increasing end cells and their probabilities (each positive). */
    Row transitions(int c, int action) {
        int n = states();
        double[] acc = new double[n];
        boolean[] seen = new boolean[n];
        int[] touched = new int[n];
        return transitions(c, action, acc, seen, touched);
    }

    private Row transitions(int c, int action, double[] acc, boolean[] seen, int[] touched) {
        int m = 0;
        for (int o = 0; o < 3; o++) {
            double p = outcomeProbability[action][o];
            if (p > 0) {
                m = addDirection(c, outcomeDirection[action][o], p, acc, seen, touched, m);
            }
        }
        Arrays.sort(touched, 0, m);
        List<Integer> keep = new ArrayList<>(m);
        for (int i = 0; i < m; i++) {
            if (acc[touched[i]] > 0) {
                keep.add(touched[i]);
            }
        }
        int[] s = new int[keep.size()];
        double[] p = new double[keep.size()];
        for (int i = 0; i < s.length; i++) {
            s[i] = keep.get(i);
            p[i] = acc[s[i]];
        }
        for (int i = 0; i < m; i++) {
            acc[touched[i]] = 0;
            seen[touched[i]] = false;
        }
        return new Row(s, p);
    }

    /** A row of the explicit form. */
    record Row(int[] successors, double[] probabilities) {
    }

    /** The same model as an explicit flat MDP (a reference for the stencil solver; small grids only). */
    FlatMdp toFlatMdp(List<String> actionNames) {
        int n = states();
        int a = actions();
        double[] acc = new double[n];
        boolean[] seen = new boolean[n];
        int[] touched = new int[n];
        List<Row> rows = new ArrayList<>(n * a);
        long nnz = 0;
        for (int c = 0; c < n; c++) {
            for (int ac = 0; ac < a; ac++) {
                Row r = transitions(c, ac, acc, seen, touched);
                rows.add(r);
                nnz += r.successors().length;
            }
        }
        FlatMdp.Builder b = FlatMdp.builder(n, actionNames, nnz);
        b.rewards(reward);
        int i = 0;
        for (int c = 0; c < n; c++) {
            for (int ac = 0; ac < a; ac++) {
                Row r = rows.get(i++);
                b.addRow(c, ac, r.successors(), r.probabilities());
            }
        }
        return b.build();
    }
}
