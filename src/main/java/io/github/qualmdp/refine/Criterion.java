package io.github.qualmdp.refine;

import io.github.qualmdp.motion.OccupancyMap;

import java.util.Locale;

/**
 * Why a q-state is split: the names of the criteria a refinement can use, each implemented by one
 * {@link SplitCriterion}, and the {@link Phase} of the refinement each runs in. See each class for
 * what it measures and the unit of its gain.
 */
public enum Criterion {
    /** Rewarded q-states halved until "stay inside" is representable ({@link RewardSize}). */
    REWARD_SIZE("reward-size"),
    /** Obstacle faces and ends found from blocked moves ({@link WallSplit}). */
    WALL("wall"),
    /** Boxes that hold both sides of an obstacle, split at it after every split ({@link ObstacleGap}). */
    GAP("gap"),
    /** Boxes that an obstacle of the occupancy map crosses, split at it after every split ({@link MapObstacle}). */
    OBSTACLE("obstacle"),
    /** Rewarded boxes cut back to their samples' extent, after every split ({@link RewardExtent}). */
    EXTENT("extent"),
    /** A cap on a q-state's side ({@link SizeCap}). */
    SIZE_CAP("size-cap"),
    /** The policy of a finer reference model kept ({@link ReferencePolicy}). */
    REFERENCE("reference"),
    /** The values of that reference kept where they spread inside a box ({@link ReferenceSpread}). */
    SPREAD("spread"),
    /** The refined model's own policy's regret by the reference's values ({@link ReferenceRegret}). */
    REGRET("regret"),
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

    /** When a criterion runs. */
    public enum Phase {
        /**
         * First, before any solution: every q-state may be split each round (the proposal of the
         * first criterion in {@link Criterion}'s order, the order of precedence).
         */
        STRUCTURE,
        /**
         * Then single splits, one after another, on a reference learned once: the criteria in
         * turn, each split the best of its criterion (or of the next when it has none).
         */
        REFERENCE,
        /** Last, on the current model's solution, re-learned after every round of splits. */
        SOLUTION,
        /** After every application of splits in any phase, until no box proposes one. */
        CLOSURE
    }

    /** The phase the criterion runs in. */
    public Phase phase() {
        return switch (this) {
            case REWARD_SIZE, WALL, SIZE_CAP -> Phase.STRUCTURE;
            case GAP, OBSTACLE, EXTENT -> Phase.CLOSURE;
            case REFERENCE, SPREAD -> Phase.REFERENCE;
            case REGRET, VALUE, POLICY, BLOCKED, GRADIENT -> Phase.SOLUTION;
        };
    }

    /**
     * The criterion's implementation for a refinement with options {@code o} whose move is
     * {@code step} metres with a noise of {@code noise} metres, whose background reward
     * ({@link io.github.qualmdp.learn.Learner#background} of the base Q-tree) is {@code background}
     * and whose log holds {@code density} samples per unit volume; {@code reference} gives the
     * reference model that the reference criteria share (null unless one of them
     * {@link #readsReference() reads it}), {@code map} the motion prior's occupancy map (null unless
     * one {@link #readsMap() reads it}).
     */
    SplitCriterion instance(RefineOptions o, double step, double noise, double background, double density,
                            ReferenceValues reference, OccupancyMap map) {
        return switch (this) {
            case REWARD_SIZE -> new RewardSize(o.rewardSteps() * step, background);
            case WALL -> new WallSplit();
            case GAP -> new ObstacleGap(2 * noise);
            case OBSTACLE -> new MapObstacle(map);
            case EXTENT -> new RewardExtent(background, density);
            case SIZE_CAP -> new SizeCap(o.capSteps() * step);
            case REFERENCE -> new ReferencePolicy(reference, o.minSideSteps() * step / 2);
            case SPREAD -> new ReferenceSpread(reference, o.minSideSteps() * step / 2);
            case REGRET -> new ReferenceRegret(reference, o.minSideSteps() * step / 2);
            case VALUE -> new ValueSplit(o.minGain());
            case POLICY -> new PolicySplit(o.minGain());
            case BLOCKED -> new BlockedSplit(o.minGain());
            case GRADIENT -> new Gradient();
        };
    }

    /** Whether the criterion reads the motion prior's {@link OccupancyMap}. */
    public boolean readsMap() {
        return this == OBSTACLE;
    }

    /** Whether the criterion reads the reference model ({@link ReferenceValues}). */
    public boolean readsReference() {
        return this == REFERENCE || this == SPREAD || this == REGRET;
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
                + "reward-size, wall, gap, obstacle, extent, size-cap, reference, spread, regret, value, policy, blocked, gradient");
    }
}
