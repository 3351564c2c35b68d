package io.github.qualmdp.refine;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.mdp.FlatMdp;
import io.github.qualmdp.mdp.Occupancy;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * A finer reference model's Q-values {@code Q(s, a)} at every sample's state at t: a uniform grid
 * of {@code cell} metres learned from the same data with the refinement's learning options and
 * solved, once per refinement. Shared by the criteria that read it ({@link ReferencePolicy},
 * {@link ReferenceSpread}, {@link ReferenceRegret}), with the two split searches they use: the
 * threshold that most reduces the loss of one action per side, and the one that most reduces the
 * squared error of the values.
 *
 * <p>A sample's policy loss is weighed by how much the reference's own policy visits its state
 * ({@link #weight}): by the performance-difference lemma a policy loses
 * {@code Σ_s d(s) (V(s) − Q(s, π(s)))}, {@code d} the discounted occupancy from the start
 * distribution, so a wrong action where every path to a goal passes costs more than one in a
 * corner that nothing crosses. The samples lie where the exploration went, not where the policy
 * goes; the weight corrects for that. {@link #weightsUnder} gives the same weights for another
 * policy (the refined model's own, for {@link ReferenceRegret}).
 */
final class ReferenceValues {
    /**
     * The fewest samples a side of a split on the reference keeps: the reference, not the box's own
     * samples, says what the box should do, and the motion prior (or the counts) estimate a small
     * box's moves. Larger minimums (20, the density rule's 40) kept less of the reference's policy on
     * the tuning worlds (docs/history.md).
     */
    static final int MIN_SAMPLES = 5;

    /** Mass of the occupancy left unsummed, as a fraction of the whole. */
    private static final double OCCUPANCY_TOLERANCE = 1e-9;

    private final List<String> actions;
    private final double[][] q;
    private final double[] weight;
    private final FlatMdp flat;
    private final int[] stateOf;
    private final double[] mu;
    private final int[] policy;
    private final int[] cellOf;
    private final int cells;
    private final double gamma;

    private ReferenceValues(List<String> actions, double[][] q, double[] weight, FlatMdp flat, int[] stateOf,
                            double[] mu, int[] policy, int[] cellOf, double gamma) {
        this.actions = actions;
        this.q = q;
        this.weight = weight;
        this.flat = flat;
        this.stateOf = stateOf;
        this.mu = mu;
        this.policy = policy;
        this.cellOf = cellOf;
        this.cells = Arrays.stream(cellOf).max().orElse(-1) + 1;
        this.gamma = gamma;
    }

    /** The reference of a {@code cell}-metre grid learned from {@code data} with {@code learn}. */
    static ReferenceValues learn(TransitionDataset data, double cell, LearnOptions learn) {
        return of(Learner.grid(data, cell, learn), data, learn);
    }

    /**
     * The reference of a grid of {@code cells[v]} on each reward variable, learned from {@code data}
     * with {@code learn} (variables of different units and ranges).
     */
    static ReferenceValues learn(TransitionDataset data, double[] cells, LearnOptions learn) {
        return of(Learner.grid(data, data, cells, learn, io.github.qualmdp.learn.Stages.NONE), data, learn);
    }

    private static ReferenceValues of(LearnedModel ref, TransitionDataset data, LearnOptions learn) {
        FlatMdp flat = FlatMdp.fromFactored(ref.mdp());
        double[] v = ref.solution().values();
        double gamma = learn.solver().gamma();
        int actions = flat.actionCount();
        int n = data.size();
        double[][] q = new double[n][actions];
        int[] stateOf = new int[n];
        double[] mu = new double[flat.stateCount()];
        double[] state = new double[data.schema().size()];
        for (int r = 0; r < n; r++) {
            for (int k = 0; k < state.length; k++) {
                state[k] = data.valueT(k, r);
            }
            int s = ref.policy().stateOf(state);
            stateOf[r] = -1;
            if (!flat.isIncluded(s)) {
                continue;
            }
            stateOf[r] = s;
            mu[s]++;
            for (int a = 0; a < actions; a++) {
                int[] succ = flat.successors(s, a);
                double[] p = flat.probabilities(s, a);
                double sum = flat.reward(s);
                for (int i = 0; i < succ.length; i++) {
                    sum += gamma * p[i] * v[succ[i]];
                }
                q[r][a] = sum;
            }
        }
        // the start distribution is the samples' own; a sample weighs d / mu of its state, scaled to
        // a mean of 1 (the model may move some of the mass to states that no sample lies in)
        int[] policy = ref.solution().policy();
        double[] w = rowWeights(Occupancy.discounted(flat, policy, mu, gamma, OCCUPANCY_TOLERANCE), stateOf, mu);
        int[] cellOf = new int[flat.stateCount()];
        for (int st = 0; st < cellOf.length; st++) {
            cellOf[st] = ref.mdp().stateValues(st)[0];
        }
        return new ReferenceValues(ref.policy().actionNames(), q, w, flat, stateOf, mu, policy, cellOf, gamma);
    }

    /** Every row's {@code d(s) / μ(s)} of its state, scaled to a mean of 1 (1 for an excluded state). */
    private static double[] rowWeights(double[] d, int[] stateOf, double[] mu) {
        int n = stateOf.length;
        double[] w = new double[n];
        double total = 0;
        for (int r = 0; r < n; r++) {
            int s = stateOf[r];
            w[r] = s < 0 ? 1 : d[s] / mu[s];
            total += w[r];
        }
        for (int r = 0; r < n; r++) {
            w[r] *= n / total;
        }
        return w;
    }

    /**
     * The rows' weights under another policy: {@code d_π(s) / μ(s)} as in {@link #weight}, with
     * {@code d_π} the occupancy in the reference's MDP of the policy that takes, in each of its
     * states, the action most of the state's rows take in {@code actionOfRow} (indices of
     * {@link #actions}, negative for none); in a state that no row with an action lies in (a
     * combination of the other factors that the data never showed in that cell), the action most
     * rows of its cell take, and in a cell without such rows the reference's own action. By the
     * performance-difference lemma {@code π} loses {@code Σ_s d_π(s) (V(s) − Q(s, π(s)))}: a box
     * whose action keeps the robot where it loses (a trap) collects the mass that stays there.
     */
    double[] weightsUnder(int[] actionOfRow) {
        if (actionOfRow.length != stateOf.length) {
            throw new IllegalArgumentException(actionOfRow.length + " actions for " + stateOf.length + " rows");
        }
        int na = actions.size();
        int[] votes = new int[flat.stateCount() * na];
        int[] cellVotes = new int[cells * na];
        for (int r = 0; r < stateOf.length; r++) {
            int a = actionOfRow[r];
            if (stateOf[r] >= 0 && a >= 0 && a < na) {
                votes[stateOf[r] * na + a]++;
                cellVotes[cellOf[stateOf[r]] * na + a]++;
            }
        }
        int[] pi = policy.clone();
        for (int s = 0; s < pi.length; s++) {
            int best = majority(votes, s * na, na);
            if (best < 0) {
                best = majority(cellVotes, cellOf[s] * na, na);
            }
            if (best >= 0) {
                pi[s] = best;
            }
        }
        return rowWeights(Occupancy.discounted(flat, pi, mu, gamma, OCCUPANCY_TOLERANCE), stateOf, mu);
    }

    /** The most frequent of the {@code na} counts from {@code from} (the first on ties), or -1 when all are 0. */
    private static int majority(int[] counts, int from, int na) {
        int best = -1;
        for (int a = 0; a < na; a++) {
            if (counts[from + a] > 0 && (best < 0 || counts[from + a] > counts[from + best])) {
                best = a;
            }
        }
        return best;
    }

    /**
     * Row {@code r}'s weight in a policy loss: {@code d(s) / μ(s)} for its state {@code s},
     * {@code μ} the samples' distribution over the reference's states and {@code d} the discounted
     * occupancy of the reference's policy from {@code μ}, scaled so that the weights average 1
     * over the samples (a row whose state the reference excludes weighs as a state that nothing
     * enters).
     */
    double weight(int r) {
        return weight[r];
    }

    /** The names of the actions, in the order of {@link #q}. */
    List<String> actions() {
        return actions;
    }

    /** The number of samples. */
    int size() {
        return q.length;
    }

    /** The reference's {@code Q(s, a)} of row {@code r}'s state at t. */
    double q(int r, int a) {
        return q[r][a];
    }

    /** The reference's value {@code max_a Q(s, a)} of row {@code r}'s state at t. */
    double value(int r) {
        return max(q[r], null);
    }

    /**
     * The best split of q-state {@code s} of {@code round}: with {@code values} false the threshold
     * that most reduces the weighted loss of one action per side
     * ({@code Σ_s w(s) (max_a Q(s, a) − Q(s, a_side))}, {@code a_side} the action of the largest
     * weighted sum, zero unless the sides prefer different actions), with {@code values} true the
     * one that most reduces the squared error of the values; at least {@link #MIN_SAMPLES} samples and
     * {@code minSide} metres a side. Gain: the loss or error removed per sample of the log. Null when
     * none gains.
     */
    Candidate split(Round round, int s, double minSide, boolean values, Criterion kind) {
        return split(round, s, minSide, values, kind, weight);
    }

    /** {@link #split} with the rows' weights {@code w} in the policy loss instead of {@link #weight}. */
    Candidate split(Round round, int s, double minSide, boolean values, Criterion kind, double[] w) {
        int[] rows = round.rows(s);
        int n = rows.length;
        if (n < 2 * MIN_SAMPLES) {
            return null;
        }
        int na = actions.size();
        double[] all = new double[na];
        double vAllSum = 0;
        for (int r : rows) {
            if (values) {
                vAllSum += value(r);
            } else {
                addWeighted(all, r, w);
            }
        }
        double vAll = vAllSum;
        double parent = values ? vAll * vAll / n : max(all, null);
        double[] left = new double[na];
        double[] vLeft = new double[1];
        Thresholds.SideScore score = new Thresholds.SideScore() {
            @Override
            public boolean reset(int v) {
                Arrays.fill(left, 0);
                vLeft[0] = 0;
                return true;
            }

            @Override
            public void add(int r) {
                if (values) {
                    vLeft[0] += value(r);
                } else {
                    addWeighted(left, r, w);
                }
            }

            @Override
            public double gain(int k) {
                double l = vLeft[0];
                double g = values ? l * l / k + (vAll - l) * (vAll - l) / (n - k) - parent
                        : max(left, null) + max(all, left) - parent;
                // below 1e-12 is the rounding of sides that keep the same action
                return g > 1e-12 ? g : 0;
            }
        };
        Candidate c = Thresholds.sweep(s, round.box(s), minSide, rows, round.samples(), MIN_SAMPLES, kind, score);
        return c == null ? null : new Candidate(s, c.var(), c.threshold(), kind, c.gain() / q.length);
    }

    /** Adds row {@code r}'s weighted Q-values {@code w(r) Q(r, a)} to {@code sums}. */
    private void addWeighted(double[] sums, int r, double[] w) {
        double wr = w[r];
        for (int a = 0; a < sums.length; a++) {
            sums[a] += wr * q[r][a];
        }
    }

    /** The best split of every q-state of {@code round} that has one ({@link #split}). */
    List<Candidate> splits(Round round, double minSide, boolean values, Criterion kind) {
        List<Candidate> out = new ArrayList<>();
        for (int s = 0; s < round.qtree().size(); s++) {
            Candidate c = split(round, s, minSide, values, kind);
            if (c != null) {
                out.add(c);
            }
        }
        return out;
    }

    /** The largest {@code x[a]} (or {@code x[a] - minus[a]} when {@code minus} is given). */
    private static double max(double[] x, double[] minus) {
        double m = Double.NEGATIVE_INFINITY;
        for (int a = 0; a < x.length; a++) {
            m = Math.max(m, minus == null ? x[a] : x[a] - minus[a]);
        }
        return m;
    }
}
