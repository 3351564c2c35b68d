package io.github.qualmdp.eval;

import io.github.qualmdp.mdp.ValueIterationOptions;
import io.github.qualmdp.sim.DynamicSystem;
import io.github.qualmdp.sim.DynamicSystem.Variable;

import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import java.util.stream.IntStream;

/**
 * The yardstick of a policy in a system whose state is its observation (a control task): value
 * iteration on the true dynamics over a fine uniform grid of the system's variables, the cells
 * per variable given (a periodic variable's grid wraps), each cell's transitions and reward
 * R(cell, a) estimated from {@code samples} steps of the true dynamics from start points drawn
 * uniformly in the cell. A step from a terminal point, or into one, leads to an absorbing state of
 * value 0, so no reward follows a terminal state. The oracle acts by the cell that holds the state.
 *
 * <p>Deterministic for a given system, cells, discount and options, whatever the number of
 * threads: every cell draws from its own generator, seeded by the options' seed and the cell's
 * index, and the sweeps are Jacobi sweeps. The sweeps stop when the residual is below
 * ε(1−γ)/(2γ) with ε = {@value #EPSILON} times the largest |R| over the grid's cells and actions
 * (so the policy is ε-optimal on the grid MDP whatever the reward's units), or after
 * {@link ValueIterationOptions#DEFAULT_MAX_ITERATIONS} sweeps.
 */
public final class GridOracle implements Controller {
    /** Relative accuracy of the grid MDP's values (times the largest |reward|). */
    static final double EPSILON = 1e-4;
    /** Cells per block of the parallel estimate (each block is built on one thread, in order). */
    private static final int BLOCK = 2048;

    private final Variable[] vars;
    private final int[] cells;
    private final int[] policy;
    private final double[] values;
    private final int sweeps;

    /** Oracle settings: sampled steps per cell and action, and the seed of those samples. */
    public record Options(int samples, long seed) {
        public Options {
            if (samples < 1) {
                throw new IllegalArgumentException("oracle samples must be >= 1, got " + samples);
            }
        }

        /** 16 samples per cell and action, seed 7. */
        public static Options defaults() {
            return new Options(16, 7L);
        }
    }

    private GridOracle(Variable[] vars, int[] cells, int[] policy, double[] values, int sweeps) {
        this.vars = vars;
        this.cells = cells;
        this.policy = policy;
        this.values = values;
        this.sweeps = sweeps;
    }

    /**
     * Builds and solves the grid MDP of {@code system} with {@code cells[k]} cells on variable k and
     * discount {@code gamma}, on every available core.
     *
     * @throws IllegalArgumentException when the observation is not the state, the cells do not
     *         match the variables or are not positive, or the grid exceeds {@code Integer.MAX_VALUE} cells
     */
    public static GridOracle solve(DynamicSystem system, int[] cells, double gamma, Options o) {
        io.github.qualmdp.mdp.Discount.check("discount", gamma);
        Variable[] vars = system.variables().toArray(new Variable[0]);
        if (system.schema().size() != vars.length) {
            throw new IllegalArgumentException("a grid oracle needs the observation to be the state: " + system.name()
                    + " observes " + system.schema().size() + " values of " + vars.length + " variables");
        }
        if (cells.length != vars.length) {
            throw new IllegalArgumentException(cells.length + " cell counts for " + vars.length + " variables");
        }
        long n = 1;
        for (int c : cells) {
            if (c < 1) {
                throw new IllegalArgumentException("cells per variable must be >= 1, got " + Arrays.toString(cells));
            }
            n *= c;
            if (n > Integer.MAX_VALUE - 1) {
                throw new IllegalArgumentException("an oracle grid of " + Arrays.toString(cells) + " cells is too large");
            }
        }
        Transitions tr = Transitions.estimate(system, vars, cells.clone(), (int) n, o);
        return tr.solve(vars, cells.clone(), gamma);
    }

    /** Number of cells of the grid (its states, the absorbing one aside). */
    public int states() {
        return values.length;
    }

    /** The sweeps value iteration took. */
    public int sweeps() {
        return sweeps;
    }

    /** The value of the cell that holds {@code state}. */
    public double value(double[] state) {
        return values[cellOf(vars, cells, state)];
    }

    @Override
    public int act(double[] state) {
        return policy[cellOf(vars, cells, state)];
    }

    /** The index of the cell that holds {@code state} (periodic values folded, others clamped to the grid). */
    static int cellOf(Variable[] vars, int[] cells, double[] state) {
        int index = 0;
        for (int k = 0; k < vars.length; k++) {
            Variable v = vars[k];
            double f = (v.fold(state[k]) - v.lo()) / v.range();
            int i = (int) Math.floor(f * cells[k]);
            i = i < 0 ? 0 : i >= cells[k] ? cells[k] - 1 : i;
            index = index * cells[k] + i;
        }
        return index;
    }

    /**
     * The grid MDP in compressed rows: row {@code c * A + a} lists the targets (cells, or
     * {@code n} for the absorbing state) and their probabilities, and the mean reward.
     */
    private record Transitions(int n, int actions, int[] rowStart, int[] target, float[] prob, double[] reward) {
        static Transitions estimate(DynamicSystem system, Variable[] vars, int[] cells, int n, Options o) {
            int actions = system.schema().actions().size();
            int blocks = (n + BLOCK - 1) / BLOCK;
            List<Block> built = IntStream.range(0, blocks).parallel()
                    .mapToObj(b -> Block.build(system, vars, cells, n, actions, o, b * BLOCK, Math.min(n, (b + 1) * BLOCK)))
                    .toList();
            int entries = built.stream().mapToInt(b -> b.target.length).sum();
            int[] rowStart = new int[n * actions + 1];
            int[] target = new int[entries];
            float[] prob = new float[entries];
            double[] reward = new double[n * actions];
            int at = 0;
            int row = 0;
            for (Block b : built) {
                for (int r = 0; r < b.rowLength.length; r++) {
                    rowStart[row] = at + b.rowOffset[r];
                    reward[row] = b.reward[r];
                    row++;
                }
                System.arraycopy(b.target, 0, target, at, b.target.length);
                System.arraycopy(b.prob, 0, prob, at, b.prob.length);
                at += b.target.length;
            }
            rowStart[row] = at;
            return new Transitions(n, actions, rowStart, target, prob, reward);
        }

        GridOracle solve(Variable[] vars, int[] cells, double gamma) {
            double rMax = 0;
            for (double r : reward) {
                rMax = Math.max(rMax, Math.abs(r));
            }
            double threshold = EPSILON * Math.max(rMax, Double.MIN_NORMAL) * (1 - gamma) / (2 * gamma);
            double[] v = new double[n + 1];
            double[] next = new double[n + 1];
            int[] policy = new int[n];
            int sweeps = 0;
            double residual = Double.POSITIVE_INFINITY;
            while (residual >= threshold && sweeps < ValueIterationOptions.DEFAULT_MAX_ITERATIONS) {
                double[] from = v;
                double[] to = next;
                residual = IntStream.range(0, (n + BLOCK - 1) / BLOCK).parallel().mapToDouble(b -> {
                    double res = 0;
                    for (int c = b * BLOCK, end = Math.min(n, c + BLOCK); c < end; c++) {
                        double best = Double.NEGATIVE_INFINITY;
                        int arg = 0;
                        for (int a = 0; a < actions; a++) {
                            int row = c * actions + a;
                            double q = 0;
                            for (int e = rowStart[row]; e < rowStart[row + 1]; e++) {
                                q += prob[e] * from[target[e]];
                            }
                            q = reward[row] + gamma * q;
                            if (q > best) {
                                best = q;
                                arg = a;
                            }
                        }
                        to[c] = best;
                        policy[c] = arg;
                        res = Math.max(res, Math.abs(best - from[c]));
                    }
                    return res;
                }).max().orElse(0);
                next = from;
                v = to;
                sweeps++;
            }
            return new GridOracle(vars, cells, policy, Arrays.copyOf(v, n), sweeps);
        }
    }

    /** The rows of cells {@code from..to-1}, every action, in order. */
    private record Block(int[] rowLength, int[] rowOffset, double[] reward, int[] target, float[] prob) {
        static Block build(DynamicSystem system, Variable[] vars, int[] cells, int n, int actions, Options o,
                           int from, int to) {
            int rows = (to - from) * actions;
            int k = o.samples();
            int[] rowLength = new int[rows];
            int[] rowOffset = new int[rows];
            double[] reward = new double[rows];
            int[] target = new int[rows * k];
            float[] prob = new float[rows * k];
            int d = vars.length;
            double[] lo = new double[d];
            double[] point = new double[d];
            double[] next = new double[d];
            int[] hits = new int[k];
            int at = 0;
            for (int c = from; c < to; c++) {
                SplittableRandom rng = new SplittableRandom(o.seed() * 0x9E3779B97F4A7C15L + c);
                cellLow(vars, cells, c, lo);
                for (int a = 0; a < actions; a++) {
                    double sum = 0;
                    for (int s = 0; s < k; s++) {
                        for (int j = 0; j < d; j++) {
                            point[j] = lo[j] + rng.nextDouble() * vars[j].range() / cells[j];
                        }
                        if (system.terminal(point)) {
                            hits[s] = n;
                            continue;
                        }
                        sum += system.step(point, a, rng, next);
                        hits[s] = system.terminal(next) ? n : cellOf(vars, cells, next);
                    }
                    Arrays.sort(hits);
                    int row = (c - from) * actions + a;
                    rowOffset[row] = at;
                    reward[row] = sum / k;
                    for (int s = 0; s < k; ) {
                        int e = s;
                        while (e < k && hits[e] == hits[s]) {
                            e++;
                        }
                        target[at] = hits[s];
                        prob[at] = (float) ((double) (e - s) / k);
                        at++;
                        s = e;
                    }
                    rowLength[row] = at - rowOffset[row];
                }
            }
            return new Block(rowLength, rowOffset, reward, Arrays.copyOf(target, at), Arrays.copyOf(prob, at));
        }

        /** The lower corner of cell {@code c}. */
        private static void cellLow(Variable[] vars, int[] cells, int c, double[] lo) {
            for (int k = vars.length - 1; k >= 0; k--) {
                int i = c % cells[k];
                c /= cells[k];
                lo[k] = vars[k].lo() + vars[k].range() * i / cells[k];
            }
        }
    }
}
