package io.github.qualmdp.refine;

import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Objects;

/**
 * One split made by a refinement, and why: q-state {@code state} (its name in the Q-tree of that
 * round, before the split renumbered the q-states) was split on {@code variable} at
 * {@code threshold} ({@code <=} goes to the first half), by {@code criterion} with {@code gain}
 * (its unit is the criterion's, see {@link Criterion}), in round {@code round} (from 1).
 */
public record Split(String state, String variable, double threshold, Criterion criterion, double gain, int round) {
    public Split {
        Objects.requireNonNull(state, "state");
        Objects.requireNonNull(variable, "variable");
        Objects.requireNonNull(criterion, "criterion");
        if (!Double.isFinite(threshold)) {
            throw new IllegalArgumentException("threshold must be finite, got " + threshold);
        }
        if (!Double.isFinite(gain)) {
            throw new IllegalArgumentException("gain must be finite, got " + gain);
        }
        if (round < 1) {
            throw new IllegalArgumentException("round must be >= 1, got " + round);
        }
    }

    /** The split as an ordered map, as written in {@code model.json}'s {@code refinements}. */
    public Map<String, Object> toMap() {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("round", round);
        m.put("state", state);
        m.put("variable", variable);
        m.put("threshold", threshold);
        m.put("criterion", criterion.label());
        m.put("gain", gain);
        return m;
    }
}
