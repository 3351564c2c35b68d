package io.github.qualmdp.refine;

import java.util.Locale;

/**
 * Why a q-state is split: the names of the criteria a refinement can use, each implemented by one
 * {@link SplitCriterion}. The first three need no solution ({@link #geometric()}) and run first, in
 * this order of precedence when they propose splits of the same q-state; the others rank splits on
 * the current solution. See each class for what it measures and the unit of its gain.
 */
public enum Criterion {
    /** Rewarded q-states halved until "stay inside" is representable ({@link RewardSize}). */
    REWARD_SIZE("reward-size"),
    /** Obstacle faces and ends found from blocked moves ({@link WallSplit}). */
    WALL("wall"),
    /** A cap on a q-state's side ({@link SizeCap}). */
    SIZE_CAP("size-cap"),
    /** Value disagreement of the one-step lookahead targets ({@link ValueSplit}). */
    VALUE("value"),
    /** Policy disagreement of the one-step lookahead targets ({@link PolicySplit}). */
    POLICY("policy"),
    /** Blocked-move boundaries ({@link BlockedSplit}). */
    BLOCKED("blocked"),
    /** Value-gradient halvings, an adaptive quadtree on V ({@link Gradient}). */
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

    /**
     * The criterion's implementation for a refinement with options {@code o}, on data whose move is
     * {@code step} metres and whose background reward (the base Q-tree's q-state with most
     * samples) is {@code background}.
     */
    SplitCriterion instance(RefineOptions o, double step, double background) {
        return switch (this) {
            case REWARD_SIZE -> new RewardSize(o.rewardSteps() * step, background);
            case WALL -> new WallSplit();
            case SIZE_CAP -> new SizeCap(o.capSteps() * step);
            case VALUE -> new ValueSplit(o.minGain());
            case POLICY -> new PolicySplit(o.minGain());
            case BLOCKED -> new BlockedSplit(o.minGain());
            case GRADIENT -> new Gradient();
        };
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
                + "reward-size, wall, size-cap, value, policy, blocked, gradient");
    }
}
