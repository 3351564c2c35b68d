package io.github.qualmdp.refine;

import java.util.List;

/**
 * {@link Criterion#VALUE}: a regression-tree split on the one-step lookahead targets
 * {@code y = r + γ V(s')} of a q-state's samples under the current solution, the within-side
 * squared error summed over the actions (each action's samples about their own mean). Gain: the
 * fraction of the model's remaining within-(q-state, action) squared error removed; only gains
 * above {@code minGain}.
 */
final class ValueSplit implements SplitCriterion {
    private final double minGain;

    ValueSplit(double minGain) {
        this.minGain = minGain;
    }

    @Override
    public Criterion kind() {
        return Criterion.VALUE;
    }

    @Override
    public List<Candidate> propose(Round round) {
        return Lookahead.regressionSplits(round, Lookahead.targets(round.model(), round.samples()), kind(), minGain);
    }
}
