package io.github.qualmdp.refine;

import java.util.Locale;

/**
 * Why a q-state is split. Three criteria search thresholds among the samples and rank the
 * candidates by gain ({@link #VALUE}, {@link #POLICY}, {@link #BLOCKED}); {@link #WALL} places thresholds on obstacle faces before
 * any solution; two are geometric and halve boxes ({@link #REWARD_SIZE}, {@link #SIZE_CAP}).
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
     * Policy disagreement: on the same one-step targets {@code y = r + γ V(s')}, the threshold
     * where the two sides would prefer different actions. Each side's action means are shrunk
     * towards the q-state's (a few pseudo-samples) so that a handful of samples cannot flip an
     * action; the gain {@code Σ_side n_side max_a mean_side(a) − max_a Σ_side n_side mean_side(a)} is zero unless
     * the sides' greedy actions differ and weighs a q-state by its samples (its visit mass).
     * Gain: that sum over all samples, divided by the number of samples and the targets' range.
     */
    POLICY("policy"),
    /**
     * Blocked-move boundaries: the same split search on the indicator "the position did not
     * change" (obstacle faces), per action; the squared error of an indicator is its Gini
     * impurity. Gain: the fraction of the remaining impurity removed.
     */
    BLOCKED("blocked"),
    /**
     * Walls: a threshold where moves towards it are blocked rather than cross it. For every
     * action whose moves (estimated from the data: the mean displacement of the moves that
     * changed the position) go along a variable, the samples within one step of a candidate
     * threshold that move towards it either cross it ({@code C}) or stay put ({@code B}); the
     * threshold with the largest {@code B²/(B+C)} is a wall face, or the middle of a thin wall
     * (the sample-free gap). Needs no solution, so it runs with the geometric criteria. Gain:
     * {@code B²/(B+C)} over the number of samples.
     */
    WALL("wall"),
    /**
     * Rewarded q-states (reward above the background's, the reward of the q-state with most
     * samples) are halved along their longer side until both sides are at most
     * {@link RefineOptions#rewardSteps()} steps, so that "stay inside" is representable; a
     * penalised q-state (a pit) is only to be left, so it is not halved (measured: 6 seeds x 7
     * scenarios at 96 q-states, 0.949 against 0.947 when pits were halved too). Gain: the length
     * of the halved side (m).
     */
    REWARD_SIZE("reward-size"),
    /**
     * A cap on a q-state's size: a box wider than {@link RefineOptions#capSteps()} steps on a
     * variable is halved there (longest side first). Gain: the length of the halved side (m).
     */
    SIZE_CAP("size-cap"),
    /**
     * Value gradient (an adaptive quadtree on V): each q-state's value is the mean of the current
     * solution's V over its samples at t; a q-state whose value differs most from its neighbours'
     * (boxes sharing a face of positive length that at least a third of
     * {@link RefineOptions#minSamples()} samples move between, so not across a wall), times its
     * longer side, is halved at the midpoint of that side. Spends resolution where V changes. Gain: that largest value
     * difference times the side's length (value x m).
     */
    GRADIENT("gradient");

    private final String label;

    Criterion(String label) {
        this.label = label;
    }

    /** The name used on the command line, in files and tables. */
    public String label() {
        return label;
    }

    /** Whether the criterion needs no solution (it halves boxes or finds walls), so it runs first. */
    public boolean geometric() {
        return this == REWARD_SIZE || this == SIZE_CAP || this == WALL;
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
                + "value, policy, blocked, wall, reward-size, size-cap, gradient");
    }
}
