package io.github.qualmdp.refine;

import java.util.ArrayList;
import java.util.List;

/**
 * {@link Criterion#REFERENCE}: q-states that keep a finer model's policy ({@link ReferenceValues}:
 * a grid learned from the same data and solved; every sample gets its Q-values {@code Q(s, a)}).
 * One action for a q-state loses {@code Σ_s (max_a Q(s, a) − Q(s, a_B))} over its samples,
 * {@code a_B} the action with the largest sum; the split proposed is the threshold that most
 * reduces that loss (the sides then keep actions of their own). Zero unless the sides prefer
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
        List<Candidate> out = proposals(round, false);
        // every box keeps the reference's policy: the rest of the budget follows its values
        return out.isEmpty() ? proposals(round, true) : out;
    }

    /** The best split of every q-state by policy loss, or with {@code values} by the values' squared error. */
    private List<Candidate> proposals(Round round, boolean values) {
        List<Candidate> out = new ArrayList<>();
        for (int s = 0; s < round.qtree().size(); s++) {
            Candidate c = ref.split(round, s, minSide, values, kind());
            if (c != null) {
                out.add(c);
            }
        }
        return out;
    }
}
