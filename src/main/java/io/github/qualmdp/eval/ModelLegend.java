package io.github.qualmdp.eval;

import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.refine.RefineOptions;

import java.util.Locale;

/**
 * What each row of a comparison is: the abstraction and how its transitions were estimated, so that
 * no table reads as if the three models differed only in their states. The paper's model never has
 * the motion prior; the grid and the refined model have it unless it was turned off.
 */
public final class ModelLegend {
    private ModelLegend() {
    }

    /**
     * The legend, as Markdown bullets, of models learned with {@code learn} on a grid of {@code gridCell}
     * metres, refined with {@code refine} (null: no refined row).
     */
    public static String markdown(LearnOptions learn, double gridCell, RefineOptions refine) {
        return markdown(learn, String.format(Locale.ROOT, "%s", gridCell) + " m grid over the reward variables", refine);
    }

    /**
     * The legend as {@link #markdown(LearnOptions, double, RefineOptions)}, the grid in words
     * ({@code grid}, after "a uniform"): a control system's grid has its cells per variable.
     */
    public static String markdown(LearnOptions learn, String grid, RefineOptions refine) {
        String k2 = "one K2 DBN per action (CPT prior " + learn.prior().label() + ")";
        String motion = learn.motion() == null ? ", no motion prior"
                : " with the motion prior (" + learn.motion().label() + ")";
        StringBuilder b = new StringBuilder("Models:\n\n");
        b.append("- **qualitative**: the paper's model: one q-state per leaf of J48's reward tree, ").append(k2)
                .append(", no motion prior.\n");
        b.append("- **grid**: the baseline: a uniform ").append(grid).append(", ").append(k2).append(motion).append(".\n");
        if (refine != null) {
            b.append("- **refined**: the paper's q-states split by ")
                    .append(criteria(refine.criteria()))
                    .append(", at most ").append(refine.maxQStates()).append(" q-states, ").append(k2).append(motion)
                    .append(".\n");
        }
        return b.toString();
    }

    /** The criteria by name, in their order ({@code wall+reference}), the default set included. */
    private static String criteria(java.util.Set<io.github.qualmdp.refine.Criterion> c) {
        return java.util.EnumSet.copyOf(c).stream().map(io.github.qualmdp.refine.Criterion::label)
                .collect(java.util.stream.Collectors.joining("+"));
    }
}
