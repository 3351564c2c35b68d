package io.github.qualmdp.refine;

import java.util.List;

/**
 * {@link Criterion#SPREAD}: q-states whose reference values spread ({@link ReferenceValues}: a
 * finer grid learned from the same data; every sample's value {@code max_a Q(s, a)}). The split
 * proposed is the threshold that most reduces the squared error of the values of a box's samples
 * about each side's mean. A box that keeps one action throughout may still join states of very
 * different value (a long strip from the goal's doorstep to the far side of the area); every box
 * that moves into it then sees their mean, and may take the way round it where the reference goes
 * through. The policy criterion ({@link ReferencePolicy}) does not see such boxes. Gain: the
 * squared error removed, in squared value units per sample of the log.
 */
final class ReferenceSpread implements SplitCriterion {
    private final ReferenceValues ref;
    private final double minSide;

    /** The criterion on {@code ref}, whose splits leave at least {@code minSide} metres on each side. */
    ReferenceSpread(ReferenceValues ref, double minSide) {
        this.ref = ref;
        this.minSide = minSide;
    }

    @Override
    public Criterion kind() {
        return Criterion.SPREAD;
    }

    @Override
    public List<Candidate> propose(Round round) {
        return ref.splits(round, minSide, true, kind());
    }
}
