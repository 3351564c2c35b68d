package io.github.qualmdp.eval;

import io.github.qualmdp.mdp.FlatMdp;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.sim.World;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;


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
 * with a Gaussian, truncated at ±{@value AxisKernel#TRUNCATION} σ and renormalised: at most 2·10<sup>-9</sup> of
 * the mass is dropped), once per position along the axis: an {@link AxisKernel}, which the solver applies
 * as a stencil. When every cell is whole and the step is a whole number of cells, the distribution
 * of the end cell's offset is the same from every cell: one kernel ({@link #unit}) then serves every
 * position, axis and direction. Where a move along {@code d} can meet an obstacle (the cell stretched by the step
 * along {@code d} and by {@value AxisKernel#TRUNCATION} σ all round meets the obstacle's bounding box), T(cell, d)
 * is an explicit row estimated from {@code samples} moves along {@code d} from start points drawn
 * uniformly in the cell's free part (16 tries each; a start never found leaves the robot in the cell),
 * counted by end cell. Every random draw of cell {@code c} comes from one generator seeded by (seed,
 * c), so the model is a function of the world, the cell size, the samples and the seed.
 */
final class OracleGrid {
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
    final AxisKernel[] xKernel;
    /** The y kernel of a move along each direction. */
    final AxisKernel[] yKernel;
    /** The explicit rows of each direction. */
    final ObstacleRows[] explicit;
    /**
     * When the grid is translation-invariant (whole cells, a step of {@link #shiftCells} cells), the
     * one end-offset kernel of every cell and axis without the step (n = 1); else null. Every
     * kernel above is then this one, shifted by the step.
     */
    final AxisKernel unit;
    /** The step in cells when {@link #unit} is set, else 0. */
    final int shiftCells;

    private OracleGrid(int nx, int ny, double x0, double y0, double cell, double[] reward,
                       double[][] outcomeProbability, int[][] outcomeDirection, AxisKernel[] xKernel, AxisKernel[] yKernel,
                       ObstacleRows[] explicit, AxisKernel unit, int shiftCells) {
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
        AxisKernel[] xk = new AxisKernel[dirs];
        AxisKernel[] yk = new AxisKernel[dirs];
        // translation-invariant when every cell is whole and the step is a whole number of cells
        double ratio = step / cell;
        int shiftCells = (int) Math.round(ratio);
        boolean uniform = Math.abs(ratio - shiftCells) < 1e-9 * Math.max(1, ratio)
                && whole(xMax - x0, cell, nx) && whole(yMax - y0, cell, ny);
        AxisKernel unit = uniform ? AxisKernel.of(1, 0, cell, cell, 0, sigma) : null;
        kernels(xk, yk, unit, shiftCells, nx, ny, x0, y0, xMax, yMax, cell, step, sigma);
        double[] reward = new double[n];
        for (int c = 0; c < n; c++) {
            int ix = c / ny;
            int iy = c % ny;
            double lx = x0 + ix * cell;
            double ly = y0 + iy * cell;
            reward[c] = world.reward((lx + Math.min(xMax, lx + cell)) / 2, (ly + Math.min(yMax, ly + cell)) / 2);
        }
        boolean[][] isExplicit = ObstacleRows.mask(scenario.obstacles(), dirs, nx, ny, x0, y0, xMax, yMax, cell, step,
                sigma);
        ObstacleRows[] ex = ObstacleRows.estimate(world, isExplicit, x0, y0, xMax, yMax, cell, nx, ny, samples, seed);
        return new OracleGrid(nx, ny, x0, y0, cell, reward, op, od, xk, yk, ex, unit, uniform ? shiftCells : 0);
    }








    /**
     * Fills the x and y kernels of every direction ({@code xk}, {@code yk}); directions sharing a
     * shift share the instance, each the translation-invariant {@code unit} shifted by the step when
     * it is set.
     */
    private static void kernels(AxisKernel[] xk, AxisKernel[] yk, AxisKernel unit, int shiftCells, int nx, int ny,
                                double x0, double y0, double xMax, double yMax, double cell, double step,
                                double sigma) {
        AxisKernel[] xByShift = new AxisKernel[3];
        AxisKernel[] yByShift = new AxisKernel[3];
        for (int d = 0; d < xk.length; d++) {
            double[] u = World.unit(d);
            int sx = (int) Math.signum(u[0]) + 1;
            int sy = (int) Math.signum(u[1]) + 1;
            if (xByShift[sx] == null) {
                xByShift[sx] = unit != null ? unit.replicated(nx, (sx - 1) * shiftCells)
                        : AxisKernel.of(nx, x0, xMax, cell, step * u[0], sigma);
            }
            if (yByShift[sy] == null) {
                yByShift[sy] = unit != null ? unit.replicated(ny, (sy - 1) * shiftCells)
                        : AxisKernel.of(ny, y0, yMax, cell, step * u[1], sigma);
            }
            xk[d] = xByShift[sx];
            yk[d] = yByShift[sy];
        }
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
        for (ObstacleRows e : explicit) {
            r += e.cells.length;
        }
        return r;
    }

    /**
     * Adds {@code weight · T(cell, d)} into {@code acc} (dense over cells), recording newly touched
     * cells in {@code touched}; returns the new count of touched cells.
     */
    private int addDirection(int c, int d, double weight, double[] acc, boolean[] seen, int[] touched, int m) {
        ObstacleRows e = explicit[d];
        int r = Arrays.binarySearch(e.cells, c);
        if (r >= 0) {
            for (int k = e.ptr[r]; k < e.ptr[r + 1]; k++) {
                m = touch(e.col[k], weight * e.p[k], acc, seen, touched, m);
            }
            return m;
        }
        int ix = c / ny;
        int iy = c % ny;
        AxisKernel kx = xKernel[d];
        AxisKernel ky = yKernel[d];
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
