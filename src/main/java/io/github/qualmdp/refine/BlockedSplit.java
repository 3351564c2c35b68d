package io.github.qualmdp.refine;

import java.util.List;

/**
 * {@link Criterion#BLOCKED}: the regression-tree split of {@link ValueSplit} on the indicator "the
 * position did not change" (obstacle faces), per action; the squared error of an indicator is its
 * Gini impurity. Gain: the fraction of the remaining impurity removed; only gains above
 * {@code minGain}.
 */
final class BlockedSplit implements SplitCriterion {
    private final double minGain;

    BlockedSplit(double minGain) {
        this.minGain = minGain;
    }

    @Override
    public Criterion kind() {
        return Criterion.BLOCKED;
    }

    @Override
    public List<Candidate> propose(Round round) {
        Samples smp = round.samples();
        double[] y = new double[smp.blocked.length];
        for (int r = 0; r < y.length; r++) {
            y[r] = smp.blocked[r] ? 1 : 0;
        }
        return Lookahead.regressionSplits(round, y, kind(), minGain);
    }
}
