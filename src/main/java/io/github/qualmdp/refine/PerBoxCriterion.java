package io.github.qualmdp.refine;

import io.github.qualmdp.qtree.Box;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;

/**
 * A criterion whose split of a box depends only on the box and its samples, which do not change
 * during a refinement, while the refinement asks again after every split: each box's split is
 * searched once ({@link #split}) and kept. Not thread-safe (one instance per refinement).
 */
abstract class PerBoxCriterion implements SplitCriterion {
    private final Criterion kind;
    private final Map<Box, Optional<Candidate>> splits = new HashMap<>();

    PerBoxCriterion(Criterion kind) {
        this.kind = kind;
    }

    @Override
    public final Criterion kind() {
        return kind;
    }

    /** The candidates of {@code round}: every q-state's box's split, as a candidate of that state. */
    @Override
    public final List<Candidate> propose(Round round) {
        List<Candidate> out = new ArrayList<>();
        for (int s = 0; s < round.qtree().size(); s++) {
            int[] rows = round.rows(s);
            Optional<Candidate> k = splits.computeIfAbsent(round.box(s),
                    b -> Optional.ofNullable(split(b, rows, round.samples())));
            if (k.isPresent()) {
                out.add(new Candidate(s, k.get().var(), k.get().threshold(), kind, k.get().gain()));
            }
        }
        return out;
    }

    /** The split of {@code box}, whose samples are {@code rows} (as a candidate of any state), or null. */
    abstract Candidate split(Box box, int[] rows, Samples samples);
}
