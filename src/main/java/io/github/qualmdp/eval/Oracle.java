package io.github.qualmdp.eval;

import io.github.qualmdp.mdp.FlatMdp;
import io.github.qualmdp.mdp.Solution;
import io.github.qualmdp.mdp.Sweep;
import io.github.qualmdp.mdp.ValueIteration;
import io.github.qualmdp.mdp.ValueIterationOptions;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.sim.World;

import java.util.Arrays;
import java.util.SplittableRandom;
import java.util.stream.IntStream;

/**
 * The yardstick of every learned policy (DESIGN.md §2): value iteration on a fine uniform grid
 * over the area (default cell = step / 10) whose transitions are estimated from the true
 * dynamics: for each cell and action, {@code samples} moves from start points drawn uniformly in
 * the cell's free part, counted by the cell where they end. A cell's reward is the reward at its
 * centre. The oracle acts by the cell that contains the position. Deterministic for a given
 * world, options and seed; {@link OracleCache} keeps a solved one in a file.
 */
public final class Oracle implements Controller {
    private final double xMin;
    private final double yMin;
    private final double cell;
    private final int nx;
    private final int ny;
    private final int[] policy;
    private final double[] values;
    private final int iterations;

    /** Oracle settings: cell size in metres, sampled moves per cell and action, the seed. */
    public record Options(double cell, int samples, long seed) {
        public Options {
            if (!(cell > 0)) {
                throw new IllegalArgumentException("oracle cell must be > 0, got " + cell);
            }
            if (samples < 1) {
                throw new IllegalArgumentException("oracle samples must be >= 1, got " + samples);
            }
        }

        /** Cells of step / 10, 64 samples per cell and action, seed 7. */
        public static Options defaults(Scenario s) {
            return new Options(s.step() / 10, 64, 7L);
        }
    }

    private Oracle(Scenario s, double cell, int[] policy, double[] values, int iterations) {
        this.xMin = s.area().xMin();
        this.yMin = s.area().yMin();
        this.cell = cell;
        this.nx = cells(s.area().xMax() - xMin, cell);
        this.ny = cells(s.area().yMax() - yMin, cell);
        this.policy = policy;
        this.values = values;
        this.iterations = iterations;
    }

    private static int cells(double extent, double cell) {
        return Math.max(1, (int) Math.ceil(extent / cell - 1e-9));
    }

    /** Builds and solves the oracle's grid MDP with discount {@code gamma}. */
    public static Oracle solve(Scenario scenario, World world, double gamma, Options o) {
        double x0 = scenario.area().xMin();
        double y0 = scenario.area().yMin();
        int nx = cells(scenario.area().xMax() - x0, o.cell());
        int ny = cells(scenario.area().yMax() - y0, o.cell());
        int n = nx * ny;
        int actions = world.schema().actions().size();
        double xMax = scenario.area().xMax();
        double yMax = scenario.area().yMax();
        int[][][] succ = new int[n][actions][];
        double[][][] prob = new double[n][actions][];
        double[] reward = new double[n];
        IntStream.range(0, n).parallel().forEach(c -> {
            int ix = c / ny;
            int iy = c % ny;
            double lx = x0 + ix * o.cell();
            double ly = y0 + iy * o.cell();
            double hx = Math.min(xMax, lx + o.cell());
            double hy = Math.min(yMax, ly + o.cell());
            reward[c] = world.reward((lx + hx) / 2, (ly + hy) / 2);
            SplittableRandom rng = new SplittableRandom(mix(o.seed(), c));
            double[] next = new double[2];
            int[] ends = new int[o.samples()];
            for (int a = 0; a < actions; a++) {
                int m = 0;
                for (int k = 0; k < o.samples(); k++) {
                    double px = 0;
                    double py = 0;
                    boolean free = false;
                    for (int tries = 0; tries < 16 && !free; tries++) {
                        px = lx + rng.nextDouble() * (hx - lx);
                        py = ly + rng.nextDouble() * (hy - ly);
                        free = world.isFree(px, py);
                    }
                    if (!free) {
                        ends[m++] = c; // a cell inside an obstacle: never entered, kept in place
                        continue;
                    }
                    world.move(px, py, a, rng, next);
                    ends[m++] = index(next[0], next[1], x0, y0, o.cell(), nx, ny);
                }
                Arrays.sort(ends, 0, m);
                int distinct = 0;
                for (int k = 0; k < m; k++) {
                    if (k == 0 || ends[k] != ends[k - 1]) {
                        distinct++;
                    }
                }
                int[] s = new int[distinct];
                double[] p = new double[distinct];
                int j = -1;
                for (int k = 0; k < m; k++) {
                    if (k == 0 || ends[k] != ends[k - 1]) {
                        s[++j] = ends[k];
                    }
                    p[j] += 1.0 / m;
                }
                succ[c][a] = s;
                prob[c][a] = p;
            }
        });
        FlatMdp.Builder b = FlatMdp.builder(n, world.schema().actions());
        b.rewards(reward);
        for (int c = 0; c < n; c++) {
            for (int a = 0; a < actions; a++) {
                b.addRow(c, a, succ[c][a], normalised(prob[c][a]));
            }
        }
        FlatMdp mdp = b.build();
        Solution sol = ValueIteration.solve(mdp, ValueIterationOptions.defaults().withGamma(gamma).withEpsilon(1e-4)
                .withSweep(Sweep.GAUSS_SEIDEL));
        return new Oracle(scenario, o.cell(), sol.policy(), sol.values(), sol.iterations());
    }

    private static double[] normalised(double[] p) {
        double sum = 0;
        for (double v : p) {
            sum += v;
        }
        double[] out = p.clone();
        for (int i = 0; i < out.length; i++) {
            out[i] /= sum;
        }
        return out;
    }

    private static long mix(long seed, long c) {
        long z = seed * 0x9E3779B97F4A7C15L + c * 0xBF58476D1CE4E5B9L;
        z = (z ^ (z >>> 30)) * 0xBF58476D1CE4E5B9L;
        z = (z ^ (z >>> 27)) * 0x94D049BB133111EBL;
        return z ^ (z >>> 31);
    }

    private static int index(double x, double y, double x0, double y0, double cell, int nx, int ny) {
        int ix = Math.min(nx - 1, Math.max(0, (int) Math.floor((x - x0) / cell)));
        int iy = Math.min(ny - 1, Math.max(0, (int) Math.floor((y - y0) / cell)));
        return ix * ny + iy;
    }

    /** The grid cell that holds {@code (x, y)}. */
    public int cellOf(double x, double y) {
        return index(x, y, xMin, yMin, cell, nx, ny);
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
