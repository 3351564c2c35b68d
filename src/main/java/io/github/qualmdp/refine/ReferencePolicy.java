package io.github.qualmdp.refine;

import java.util.List;

/**
 * {@link Criterion#REFERENCE}: q-states that keep a finer model's policy ({@link ReferenceValues}:
 * a grid learned from the same data and solved; every sample gets its Q-values {@code Q(s, a)}).
 * One action for a q-state loses {@code Σ_s w(s) (max_a Q(s, a) − Q(s, a_B))} over its samples,
 * {@code w} how much the reference's policy visits the sample's state
 * ({@link ReferenceValues#weight}) and {@code a_B} the action with the largest weighted sum; the
 * split proposed is the threshold that most reduces that loss (the sides then keep actions of
 * their own). Zero unless the sides prefer different actions, so it spends the budget where one
 * action per box would cost value: inside a goal (move to the other half and stay), where the way
 * round an obstacle turns. Gain: the loss removed, in value units per sample of the log.
 */
final class ReferencePolicy implements SplitCriterion {
    private final ReferenceValues ref;
    private final double minSide;

    /** The criterion on {@code ref}, whose splits leave at least {@code minSide} metres on each side. */
    ReferencePolicy(ReferenceValues ref, double minSide) {
        this.ref = ref;
        this.minSide = minSide;
    }

    @Override
    public Criterion kind() {
        return Criterion.REFERENCE;
    }

    @Override
    public List<Candidate> propose(Round round) {
        return ref.splits(round, minSide, false, kind());
    }
}
