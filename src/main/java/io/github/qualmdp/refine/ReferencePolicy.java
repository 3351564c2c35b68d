package io.github.qualmdp.refine;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.mdp.FlatMdp;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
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
        List<Candidate> out = new ArrayList<>();
        for (int s = 0; s < round.qtree().size(); s++) {
            Candidate c = best(round, s, false);
            if (c != null) {
                out.add(c);
            }
        }
        if (out.isEmpty()) {
            // every box keeps the reference's policy: the rest of the budget follows its values
            for (int s = 0; s < round.qtree().size(); s++) {
                Candidate c = best(round, s, true);
                if (c != null) {
                    out.add(c);
                }
            }
        }
        return out;
    }


    private Candidate best(Round round, int s, boolean values) {
        int[] rows = round.rows(s);
        int n = rows.length;
        int minSamples = MIN_SAMPLES;
        if (n < 2 * minSamples) {
            return null;
        }
        Samples smp = round.samples();
        int actions = q.length == 0 ? 0 : q[0].length;
        double[] all = new double[actions];
        for (int r : rows) {
            for (int a = 0; a < actions; a++) {
                all[a] += q[r][a];
            }
        }
        double parent = max(all, null);
        double vAll = 0;
        if (values) {
            for (int r : rows) {
                vAll += v(r);
            }
            parent = vAll * vAll / n;
        }
        var box = round.box(s);
        double bestGain = 1e-12;
        int bestVar = -1;
        double bestThr = Double.NaN;
        double[] left = new double[actions];
        double[] right = new double[actions];
        Integer[] order = new Integer[n];
        for (int v = 0; v < smp.t.length; v++) {
            double[] col = smp.t[v];
            for (int i = 0; i < n; i++) {
                order[i] = rows[i];
            }
            Arrays.sort(order, Comparator.comparingDouble((Integer r) -> col[r]).thenComparingInt(r -> r));
            Arrays.fill(left, 0);
            double vLeft = 0;
            for (int i = 0; i < n - 1; i++) {
                int r = order[i];
                for (int a = 0; a < actions; a++) {
                    left[a] += q[r][a];
                }
                if (values) {
                    vLeft += v(r);
                }
                int k = i + 1;
                if (k < minSamples || n - k < minSamples) {
                    continue;
                }
                double x0 = col[r];
                double x1 = col[order[i + 1]];
                if (!(x1 > x0)) {
                    continue;
                }
                double thr = x0 + (x1 - x0) / 2;
                if (!(thr > x0 && thr < x1) || thr - box.lo(v) < minSide || box.hi(v) - thr < minSide) {
                    continue;
                }
                double gain = values
                        ? vLeft * vLeft / k + (vAll - vLeft) * (vAll - vLeft) / (n - k) - parent
                        : max(left, null) + max(all, left) - parent;
                if (gain > bestGain) {
                    bestGain = gain;
                    bestVar = v;
                    bestThr = thr;
                }
            }
        }
        return bestVar < 0 ? null : new Candidate(s, bestVar, bestThr, kind(), bestGain / q.length);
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
