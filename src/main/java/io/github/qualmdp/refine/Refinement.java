package io.github.qualmdp.refine;

import io.github.qualmdp.learn.LearnedModel;

import java.util.List;
import java.util.Map;
import java.util.Objects;

/**
 * The result of a refinement: the refined model (the base model itself when nothing changed),
 * the q-states of the base Q-tree merged before refining ({@code merged}: slivers undone, see
 * {@link RefineOptions#minLeafSteps()}), every split in the order made, the rounds run, why it
 * stopped, and the time the refinement took (ns; the model's own learning time includes the base
 * learning and the refinement).
 */
public record Refinement(LearnedModel model, int merged, List<Split> splits, int rounds, String stopReason,
                         long nanos, RefineOptions options) {
    public Refinement {
        Objects.requireNonNull(model, "model");
        if (merged < 0) {
            throw new IllegalArgumentException("merged must be >= 0, got " + merged);
        }
        splits = List.copyOf(splits);
        Objects.requireNonNull(stopReason, "stopReason");
        Objects.requireNonNull(options, "options");
    }

    /** The splits as {@code model.json}'s {@code refinements} entries. */
    public List<Map<String, Object>> json() {
        return splits.stream().map(Split::toMap).toList();
    }
}
