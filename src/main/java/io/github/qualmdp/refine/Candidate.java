package io.github.qualmdp.refine;

import java.util.Comparator;

/**
 * A proposed split of q-state {@code state} (its id in the current Q-tree) on variable {@code var}
 * at {@code threshold} ({@code <=} to the first half), by {@code criterion}, with the evidence
 * {@code gain} in that criterion's unit ({@link Criterion}).
 */
record Candidate(int state, int var, double threshold, Criterion criterion, double gain) {
    /** Gain descending, then state id, variable and threshold ascending: a total, deterministic order. */
    static final Comparator<Candidate> BY_GAIN = Comparator.comparingDouble((Candidate c) -> -c.gain())
            .thenComparingInt(Candidate::state).thenComparingInt(Candidate::var)
            .thenComparingDouble(Candidate::threshold);
}
