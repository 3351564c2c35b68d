package io.github.qualmdp.refine;

import java.util.List;

/**
 * A reason to split q-states. Given one {@link Round} (the current Q-tree, its solved model when
 * the criterion needs one, the samples), it proposes at most one {@link Candidate} per q-state,
 * each with its evidence. A criterion knows no other; the {@link Refiner} decides which
 * candidates are applied.
 */
interface SplitCriterion {
    /** Which criterion this is. */
    Criterion kind();

    /** The candidates of this round, at most one per q-state, every one admissible in {@code round}. */
    List<Candidate> propose(Round round);
}
