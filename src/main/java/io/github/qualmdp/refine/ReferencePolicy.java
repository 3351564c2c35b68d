package io.github.qualmdp.refine;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.mdp.FlatMdp;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * {@link Criterion#REFERENCE}: q-states that keep a finer model's policy. A reference model is
 * learned once from the same data on a uniform grid of {@code cell} metres, with the refinement's
 * learning options, and solved; every sample gets the reference's Q-values {@code Q(s, a)} of its
 * state at t. One action for a q-state loses {@code Σ_s (max_a Q(s, a) − Q(s, a_B))} over its
 * samples, {@code a_B} the action with the largest sum; the split proposed is the threshold that
 * most reduces that loss (the sides then keep actions of their own). Zero unless the sides prefer
 * different actions, so it spends the budget where one action per box would cost value: inside a
 * goal (move to the other half and stay), where the way round an obstacle turns. Gain: the loss
 * removed, in value units per sample of the log.
 *
 * <p>Once every box keeps the reference's policy, the splits follow the reference's values
 * ({@code max_a Q}): the threshold that most reduces their squared error in a box, so that the rest
 * of the budget goes where the value changes fastest (the refined model's own solution then sees
 * the dynamics there in finer boxes). On the tuning worlds this scored 0.914 against 0.909 for
 * stopping there (docs/refinement.md).
 */
final class ReferencePolicy implements SplitCriterion {
    /**
     * The fewest samples a side of a reference split keeps: the reference, not the box's own
     * samples, says what the box should do, and the motion prior (or the counts) estimate a small
     * box's moves. Larger minimums (20, the density rule's 40) kept less of the reference's policy on
     * the tuning worlds (docs/refinement.md).
     */
    static final int MIN_SAMPLES = 5;

    private final double[][] q;
    private final double minSide;

    private ReferencePolicy(double[][] q, double minSide) {
        this.q = q;
        this.minSide = minSide;
    }

    /**
     * The criterion with a reference grid of {@code cell} metres learned from {@code data} with
     * {@code learn}, whose splits leave at least {@code minSide} metres on each side.
     */
    static ReferencePolicy of(TransitionDataset data, double cell, LearnOptions learn, double minSide) {
        LearnedModel ref = Learner.grid(data, cell, learn);
        FlatMdp flat = FlatMdp.fromFactored(ref.mdp());
        double[] v = ref.solution().values();
        double gamma = learn.solver().gamma();
        int actions = flat.actionCount();
        int n = data.size();
        double[][] q = new double[n][actions];
        double[] state = new double[data.schema().size()];
        for (int r = 0; r < n; r++) {
            for (int k = 0; k < state.length; k++) {
                state[k] = data.valueT(k, r);
            }
            int s = ref.policy().stateOf(state);
            if (!flat.isIncluded(s)) {
                continue;
            }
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
        return new ReferencePolicy(q, minSide);
    }

    @Override
    public Criterion kind() {
        return Criterion.REFERENCE;
    }

    @Override
    public List<Candidate> propose(Round round) {
        List<Candidate> out = proposals(round, false);
        // every box keeps the reference's policy: the rest of the budget follows its values
        return out.isEmpty() ? proposals(round, true) : out;
    }

    /** The best split of every q-state by policy loss, or with {@code values} by the values' squared error. */
    private List<Candidate> proposals(Round round, boolean values) {
        List<Candidate> out = new ArrayList<>();
        for (int s = 0; s < round.qtree().size(); s++) {
            Candidate c = best(round, s, values);
            if (c != null) {
                out.add(c);
            }
        }
        return out;
    }

    private Candidate best(Round round, int s, boolean values) {
        int[] rows = round.rows(s);
        int n = rows.length;
        if (n < 2 * MIN_SAMPLES) {
            return null;
        }
        int actions = q.length == 0 ? 0 : q[0].length;
        double[] all = new double[actions];
        double vAllSum = 0;
        for (int r : rows) {
            for (int a = 0; a < actions; a++) {
                all[a] += q[r][a];
            }
            if (values) {
                vAllSum += v(r);
            }
        }
        double vAll = vAllSum;
        double parent = values ? vAll * vAll / n : max(all, null);
        double[] left = new double[actions];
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
                for (int a = 0; a < actions; a++) {
                    left[a] += q[r][a];
                }
                if (values) {
                    vLeft[0] += v(r);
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
        Candidate c = Thresholds.sweep(s, round.box(s), minSide, rows, round.samples(), MIN_SAMPLES, kind(), score);
        return c == null ? null : new Candidate(s, c.var(), c.threshold(), kind(), c.gain() / q.length);
    }

    /** The reference's value of row {@code r}'s state. */
    private double v(int r) {
        return max(q[r], null);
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
