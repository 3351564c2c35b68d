package io.github.qualmdp.refine;

import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.qtree.Box;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * The split searches on per-sample targets that {@link ValueSplit}, {@link BlockedSplit} and
 * {@link PolicySplit} share: one-step lookahead targets {@code y = r + γ V(s')} under a solution,
 * the regression-tree split that most reduces the per-action squared error of a target, and the
 * split where the two sides' greedy actions disagree.
 */
final class Lookahead {
    private Lookahead() {
    }

    /** Every sample's one-step lookahead {@code r + γ V(s')} under {@code m}'s solution. */
    static double[] targets(LearnedModel m, Samples smp) {
        double gamma = m.options().solver().gamma();
        int n = smp.action.length;
        double[] y = new double[n];
        double[] next = new double[smp.schemaSize];
        for (int r = 0; r < n; r++) {
            smp.stateT1(r, next);
            y[r] = smp.reward[r] + gamma * m.solution().value(m.policy().stateOf(next));
        }
        return y;
    }

    /**
     * The best split of every q-state of {@code round} on target {@code y}, centred per (q-state,
     * action), as a fraction of the model's total remaining squared error; only gains above
     * {@code minGain}.
     */
    static List<Candidate> regressionSplits(Round round, double[] y, Criterion criterion, double minGain) {
        Samples smp = round.samples();
        int q = round.qtree().size();
        int actions = smp.actionCount;
        double[] centred = new double[y.length];
        double total = 0;
        for (int s = 0; s < q; s++) {
            double[] sum = new double[actions];
            int[] na = new int[actions];
            for (int r : round.rows(s)) {
                sum[smp.action[r]] += y[r];
                na[smp.action[r]]++;
            }
            for (int r : round.rows(s)) {
                int a = smp.action[r];
                centred[r] = y[r] - sum[a] / na[a];
                total += centred[r] * centred[r];
            }
        }
        List<Candidate> out = new ArrayList<>();
        if (!(total > 1e-12)) {
            return out;
        }
        for (int s = 0; s < q; s++) {
            Candidate c = bestSplit(s, round.box(s), round.minSide(), round.rows(s), centred, smp,
                    round.minSamples(), actions, criterion, total);
            if (c != null && c.gain() > minGain) {
                out.add(c);
            }
        }
        return out;
    }

    /**
     * The threshold that most reduces the summed per-action squared error of {@code y} (centred
     * per action) among q-state {@code s}'s rows, over every variable; null when no threshold
     * leaves {@code minSamples} rows and {@code minSide} of width on each side or none reduces the error.
     */
    static Candidate bestSplit(int s, Box box, double minSide, int[] rows, double[] y, Samples smp, int minSamples,
                               int actions, Criterion criterion, double total) {
        if (rows.length < 2 * minSamples) {
            return null;
        }
        double[] sumAll = new double[actions];
        double[] sqAll = new double[actions];
        int[] nAll = new int[actions];
        for (int r : rows) {
            int a = smp.action[r];
            sumAll[a] += y[r];
            sqAll[a] += y[r] * y[r];
            nAll[a]++;
        }
        double parentSse = 0;
        for (int a = 0; a < actions; a++) {
            parentSse += Thresholds.sse(sqAll[a], sumAll[a], nAll[a]);
        }
        double parent = parentSse;
        double[] sum = new double[actions];
        double[] sq = new double[actions];
        int[] na = new int[actions];
        return Thresholds.sweep(s, box, minSide, rows, smp, minSamples, criterion, new Thresholds.SideScore() {
            @Override
            public boolean reset(int v) {
                Arrays.fill(sum, 0);
                Arrays.fill(sq, 0);
                Arrays.fill(na, 0);
                return true;
            }

            @Override
            public void add(int r) {
                int a = smp.action[r];
                sum[a] += y[r];
                sq[a] += y[r] * y[r];
                na[a]++;
            }

            @Override
            public double gain(int left) {
                double child = 0;
                for (int b = 0; b < actions; b++) {
                    child += Thresholds.sse(sq[b], sum[b], na[b]) + Thresholds.sse(sqAll[b] - sq[b], sumAll[b] - sum[b], nAll[b] - na[b]);
                }
                return (parent - child) / total;
            }
        });
    }

    /** Pseudo-samples that shrink a side's action mean towards the q-state's ({@link Criterion#POLICY}). */
    static final double POLICY_PRIOR = 10;

    /**
     * The threshold of q-state {@code s} where the two sides' greedy actions on the targets
     * {@code y} disagree most ({@link Criterion#POLICY}): the largest
     * {@code Σ_side n_side max_a m_side(a) − max_a Σ_side n_side m_side(a)} (zero unless the sides'
     * greedy actions differ), each side's action mean {@code m_side(a)} shrunk towards the
     * q-state's by {@link #POLICY_PRIOR} pseudo-samples, divided by {@code norm}; null when no
     * threshold leaves {@code minSamples} rows and {@code minSide} of width on each side or none
     * gains.
     */
    static Candidate bestPolicySplit(int s, Box box, double minSide, int[] rows, double[] y, Samples smp,
                                     int minSamples, int actions, double norm) {
        int n = rows.length;
        if (n < 2 * minSamples) {
            return null;
        }
        double[] sumAll = new double[actions];
        int[] nAll = new int[actions];
        for (int r : rows) {
            sumAll[smp.action[r]] += y[r];
            nAll[smp.action[r]]++;
        }
        double[] mean = new double[actions];
        for (int a = 0; a < actions; a++) {
            mean[a] = nAll[a] == 0 ? 0 : sumAll[a] / nAll[a];
        }
        double[] sum = new double[actions];
        int[] na = new int[actions];
        return Thresholds.sweep(s, box, minSide, rows, smp, minSamples, Criterion.POLICY, new Thresholds.SideScore() {
            @Override
            public boolean reset(int v) {
                Arrays.fill(sum, 0);
                Arrays.fill(na, 0);
                return true;
            }

            @Override
            public void add(int r) {
                sum[smp.action[r]] += y[r];
                na[smp.action[r]]++;
            }

            @Override
            public double gain(int left) {
                double bl = Double.NEGATIVE_INFINITY;
                double br = Double.NEGATIVE_INFINITY;
                double one = Double.NEGATIVE_INFINITY;
                for (int a = 0; a < actions; a++) {
                    if (nAll[a] == 0) {
                        continue;
                    }
                    double ml = (sum[a] + POLICY_PRIOR * mean[a]) / (na[a] + POLICY_PRIOR);
                    double mr = (sumAll[a] - sum[a] + POLICY_PRIOR * mean[a]) / (nAll[a] - na[a] + POLICY_PRIOR);
                    bl = Math.max(bl, ml);
                    br = Math.max(br, mr);
                    one = Math.max(one, left * ml + (n - left) * mr);
                }
                // against the best single action on the same estimates: zero unless the sides disagree
                return (left * bl + (n - left) * br - one) / norm;
            }
        });
    }

}
