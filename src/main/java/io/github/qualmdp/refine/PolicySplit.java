package io.github.qualmdp.refine;

import java.util.ArrayList;
import java.util.List;

/**
 * {@link Criterion#POLICY}: on the one-step lookahead targets {@code y = r + γ V(s')}, the threshold
 * where the two sides would prefer different actions. Each side's action means are shrunk towards
 * the q-state's ({@link Lookahead#POLICY_PRIOR} pseudo-samples) so that a handful of samples cannot
 * flip an action; the gain {@code Σ_side n_side max_a mean_side(a) − max_a Σ_side n_side mean_side(a)}
 * is zero unless the sides' greedy actions differ and weighs a q-state by its samples. Gain: that
 * sum divided by the number of samples and the targets' range; only gains above {@code minGain}.
 */
final class PolicySplit implements SplitCriterion {
    private final double minGain;

    PolicySplit(double minGain) {
        this.minGain = minGain;
    }

    @Override
    public Criterion kind() {
        return Criterion.POLICY;
    }

    @Override
    public List<Candidate> propose(Round round) {
        Samples smp = round.samples();
        double[] y = Lookahead.targets(round.model(), smp);
        double lo = Double.POSITIVE_INFINITY;
        double hi = Double.NEGATIVE_INFINITY;
        for (double v : y) {
            lo = Math.min(lo, v);
            hi = Math.max(hi, v);
        }
        List<Candidate> out = new ArrayList<>();
        double norm = y.length * (hi - lo);
        if (!(norm > 1e-12)) {
            return out;
        }
        for (int s = 0; s < round.qtree().size(); s++) {
            Candidate c = Lookahead.bestPolicySplit(s, round.box(s), round.minSide(), round.rows(s), y, smp,
                    round.minSamples(), smp.actionCount, norm);
            if (c != null && c.gain() > minGain) {
                out.add(c);
            }
        }
        return out;
    }
}
