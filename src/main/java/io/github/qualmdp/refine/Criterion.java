package io.github.qualmdp.refine;

import java.util.Locale;

/**
 * Why a q-state is split. Two criteria search thresholds among the samples and rank the
 * candidates by gain ({@link #VALUE}, {@link #BLOCKED}); two are geometric and halve boxes
 * ({@link #REWARD_SIZE}, {@link #SIZE_CAP}).
 */
public enum Criterion {
    /**
     * Value disagreement: a regression-tree split on the one-step lookahead targets
     * {@code y = r + γ V(s')} of the q-state's samples under the current solution, the within-side
     * squared error summed over the actions (each action's samples about their own mean). Gain:
     * the fraction of the model's remaining within-(q-state, action) squared error removed.
     */
    VALUE("value"),
    /**
     * Blocked-move boundaries: the same split search on the indicator "the position did not
     * change" (obstacle faces), per action; the squared error of an indicator is its Gini
     * impurity. Gain: the fraction of the remaining impurity removed.
     */
    BLOCKED("blocked"),
    /**
     * Rewarded q-states (reward different from the background's, the reward of the q-state with
     * most samples) are halved along their longer side until both sides are at most
     * {@link RefineOptions#rewardSteps()} steps, so that "stay inside" is representable. Gain: the
     * length of the halved side (m).
     */
    REWARD_SIZE("reward-size"),
    /**
     * A cap on a q-state's size: a box wider than {@link RefineOptions#capSteps()} steps on a
     * variable is halved there (longest side first). Gain: the length of the halved side (m).
     */
    SIZE_CAP("size-cap");

    private final String label;

    Criterion(String label) {
        this.label = label;
    }

    /** The name used on the command line, in files and tables. */
    public String label() {
        return label;
    }

    /** Whether the criterion halves boxes rather than searching thresholds in the data. */
    public boolean geometric() {
        return this == REWARD_SIZE || this == SIZE_CAP;
    }

    /** The criterion of {@code label} (case-insensitive; {@code _} accepted for {@code -}). */
    public static Criterion parse(String label) {
        String l = label.trim().toLowerCase(Locale.ROOT).replace('_', '-');
        for (Criterion c : values()) {
            if (c.label.equals(l)) {
                return c;
            }
        }
        throw new IllegalArgumentException("unknown refinement criterion '" + label + "', expected one of "
                + "value, blocked, reward-size, size-cap");
    }
}
