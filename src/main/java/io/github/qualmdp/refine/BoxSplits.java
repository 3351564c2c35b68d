package io.github.qualmdp.refine;

import io.github.qualmdp.qtree.Box;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;

/**
 * The split of each box a criterion has seen, searched once: for criteria whose split of a box
 * depends only on the box and its samples, which do not change during a refinement, while the
 * refinement asks again after every split. Not thread-safe (one per criterion instance).
 */
final class BoxSplits {
    /** A box's split (as a candidate of any state), or null when it has none. */
    @FunctionalInterface
    interface Search {
        Candidate split(Box box, int[] rows, Samples samples);
    }

    private final Criterion kind;
    private final Search search;
    private final Map<Box, Optional<Candidate>> splits = new HashMap<>();

    BoxSplits(Criterion kind, Search search) {
        this.kind = kind;
        this.search = search;
    }

    /** The candidates of {@code round}: every q-state's box's split, as a candidate of that state. */
    List<Candidate> propose(Round round) {
        List<Candidate> out = new ArrayList<>();
        for (int s = 0; s < round.qtree().size(); s++) {
            int[] rows = round.rows(s);
            Optional<Candidate> k = splits.computeIfAbsent(round.box(s),
                    b -> Optional.ofNullable(search.split(b, rows, round.samples())));
            if (k.isPresent()) {
                out.add(new Candidate(s, k.get().var(), k.get().threshold(), kind, k.get().gain()));
            }
        }
        return out;
    }
}
