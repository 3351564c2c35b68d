package io.github.qualmdp.eval;

import io.github.qualmdp.mdp.ValueIterationOptions;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.sim.World;


/**
 * The yardstick of every learned policy (docs/architecture.md §2): value iteration on a fine uniform grid
 * over the area (default cell = step / 10) whose transitions are those of the true dynamics from
 * a start point uniform in the cell's free part: computed exactly where no move can meet an
 * obstacle and applied as x and y stencils, and estimated from {@code samples} moves per cell and
 * move direction where one can (see {@link OracleGrid}, solved by {@link StencilIteration}). A
 * cell's reward is the reward at its centre. The oracle acts by the cell that contains the
 * position. Deterministic for a given world, options and seed (whatever the number of threads);
 * {@link OracleCache} keeps a solved one in a file.
 */
public final class Oracle implements Controller {
    /** The oracle's policy is ε-optimal on its grid MDP for this ε. */
    static final double EPSILON = 1e-4;
    private static final int MAX_SWEEPS = ValueIterationOptions.DEFAULT_MAX_ITERATIONS;

    private final double xMin;
    private final double yMin;
    private final double cell;
    private final int nx;
    private final int ny;
    private final int[] policy;
    private final double[] values;
    private final int iterations;

    /**
     * Oracle settings: cell size in metres; sampled moves per cell and move direction, where a move
     * can meet an obstacle; the seed of those samples.
     */
    public record Options(double cell, int samples, long seed) {
        public Options {
            if (!(cell > 0)) {
                throw new IllegalArgumentException("oracle cell must be > 0, got " + cell);
            }
            if (samples < 1) {
                throw new IllegalArgumentException("oracle samples must be >= 1, got " + samples);
            }
        }

        /** Cells of step / 10, 64 samples per cell and direction near obstacles, seed 7. */
        public static Options defaults(Scenario s) {
            return new Options(s.step() / 10, 64, 7L);
        }
    }

    private Oracle(Scenario s, double cell, int[] policy, double[] values, int iterations) {
        this.xMin = s.area().xMin();
        this.yMin = s.area().yMin();
        this.cell = cell;
        this.nx = OracleGrid.cells(s.area().xMax() - xMin, cell);
        this.ny = OracleGrid.cells(s.area().yMax() - yMin, cell);
        this.policy = policy;
        this.values = values;
        this.iterations = iterations;
    }

    /** Builds and solves the oracle's grid MDP with discount {@code gamma}, on every available core. */
    public static Oracle solve(Scenario scenario, World world, double gamma, Options o) {
        return solve(scenario, world, gamma, o, Runtime.getRuntime().availableProcessors());
    }

    /** {@link #solve(Scenario, World, double, Options)} on {@code threads} threads (the result does not depend on them). */
    static Oracle solve(Scenario scenario, World world, double gamma, Options o, int threads) {
        OracleGrid grid = OracleGrid.estimate(scenario, world, o.cell(), o.samples(), o.seed());
        StencilIteration.Result r = StencilIteration.solve(grid, gamma, stopThreshold(gamma), MAX_SWEEPS, threads);
        return new Oracle(scenario, o.cell(), r.policy(), r.values(), r.iterations());
    }

    /** The residual below which the oracle's sweeps stop: ε(1−γ)/(2γ) with ε = {@value #EPSILON}. */
    static double stopThreshold(double gamma) {
        return ValueIterationOptions.defaults().withGamma(gamma).withEpsilon(EPSILON).stopThreshold();
    }

    /** The grid cell that holds {@code (x, y)}. */
    public int cellOf(double x, double y) {
        return OracleGrid.index(x, y, xMin, yMin, cell, nx, ny);
    }

    @Override
    public int act(double[] state) {
        return policy[cellOf(state[0], state[1])];
    }

    /** The oracle's optimal value at {@code (x, y)}. */
    public double value(double x, double y) {
        return values[cellOf(x, y)];
    }

    /** Number of grid cells (states). */
    public int states() {
        return policy.length;
    }

    /** Cell size in metres. */
    public double cell() {
        return cell;
    }

    /** Cells along x and along y; cell index = ix * ny + iy. */
    public int[] shape() {
        return new int[] {nx, ny};
    }

    /** Value-iteration sweeps the oracle took. */
    public int iterations() {
        return iterations;
    }

    /** An oracle restored from its arrays (for {@link OracleCache}); null when they do not fit the grid. */
    static Oracle restore(Scenario scenario, double cell, int[] policy, double[] values, int iterations) {
        Oracle o = new Oracle(scenario, cell, policy, values, iterations);
        return (long) o.nx * o.ny == policy.length && values.length == policy.length ? o : null;
    }

    /** The policy, one action per cell (not a copy: for {@link OracleCache}). */
    int[] policyArray() {
        return policy;
    }

    /** The values, one per cell (not a copy: for {@link OracleCache}). */
    double[] valuesArray() {
        return values;
    }

    /** Cells of the oracle's grid over {@code s}'s area with options {@code o}, computed without overflow. */
    public static long cellCount(Scenario s, Options o) {
        double nx = Math.max(1, Math.ceil((s.area().xMax() - s.area().xMin()) / o.cell() - 1e-9));
        double ny = Math.max(1, Math.ceil((s.area().yMax() - s.area().yMin()) / o.cell() - 1e-9));
        double n = nx * ny;
        return n >= Long.MAX_VALUE ? Long.MAX_VALUE : (long) n;
    }

    /** Bytes the oracle needs per cell while it is built and solved (successor lists, CSR rows, values). */
    public static final long BYTES_PER_CELL = 512;

    /**
     * Refuses an oracle that cannot be built: more cells than an array holds (bad input), or more
     * than the heap that is left can hold (about {@value #BYTES_PER_CELL} bytes a cell).
     *
     * @throws io.github.qualmdp.files.InvalidInputException naming the cell count and the remedy
     * @throws io.github.qualmdp.mdp.ModelTooLargeException when it would not fit in the heap
     */
    public static void requireFeasible(Scenario s, Options o) {
        long n = cellCount(s, o);
        if (n > Integer.MAX_VALUE - 8) {
            throw new io.github.qualmdp.files.InvalidInputException(String.format(java.util.Locale.ROOT,
                    "oracle: a grid of %.3g cells of %s m over the area %s x %s m is beyond any memory; use a coarser "
                            + "--oracle-cell", (double) n, o.cell(), s.area().width(), s.area().height()));
        }
        io.github.qualmdp.mdp.ModelTooLargeException.requireFits("oracle grid of " + n + " cells of " + o.cell()
                + " m (use a coarser --oracle-cell)", n * BYTES_PER_CELL);
    }
}
