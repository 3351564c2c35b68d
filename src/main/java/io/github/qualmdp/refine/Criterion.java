package io.github.qualmdp.refine;

import io.github.qualmdp.motion.OccupancyMap;

import java.util.Arrays;
import java.util.Iterator;
import java.util.List;
import java.util.Locale;
import java.util.function.Function;

/**
 * Why a q-state is split: the registry of the criteria a refinement can use. Each constant is one
 * entry, its label, the {@link Phase} it runs in, what it {@link Reads reads} and the factory of
 * its {@link SplitCriterion}, so that adding a criterion touches this one place (its class aside);
 * the labels {@link #parse} names and the {@code --refine} help lists come from here. See each class
 * for what it measures and the unit of its gain.
 */
public enum Criterion {
    /** Rewarded q-states halved until "stay inside" is representable ({@link RewardSize}). */
    REWARD_SIZE("reward-size", Phase.STRUCTURE, Reads.NOTHING, c -> new RewardSize(c.options().rewardSteps() * c.step(),
            c.background())),
    /** Obstacle faces and ends found from blocked moves ({@link WallSplit}). */
    WALL("wall", Phase.STRUCTURE, Reads.NOTHING, c -> new WallSplit()),
    /** Boxes that hold both sides of an obstacle, split at it after every split ({@link ObstacleGap}). */
    GAP("gap", Phase.CLOSURE, Reads.NOTHING, c -> new ObstacleGap(2 * c.noise())),
    /** Boxes that an obstacle of the occupancy map crosses, split at it after every split ({@link MapObstacle}). */
    OBSTACLE("obstacle", Phase.CLOSURE, Reads.MAP, c -> new MapObstacle(c.map())),
    /** Rewarded boxes cut back to their samples' extent, after every split ({@link RewardExtent}). */
    EXTENT("extent", Phase.CLOSURE, Reads.NOTHING, c -> new RewardExtent(c.background(), c.density())),
    /** A cap on a q-state's side ({@link SizeCap}). */
    SIZE_CAP("size-cap", Phase.STRUCTURE, Reads.NOTHING, c -> new SizeCap(c.options().capSteps() * c.step())),
    /** The policy of a finer reference model kept ({@link ReferencePolicy}). */
    REFERENCE("reference", Phase.REFERENCE, Reads.REFERENCE, c -> new ReferencePolicy(c.reference(), c.minSide())),
    /** The values of that reference kept where they spread inside a box ({@link ReferenceSpread}). */
    SPREAD("spread", Phase.REFERENCE, Reads.REFERENCE, c -> new ReferenceSpread(c.reference(), c.minSide())),
    /** The refined model's own policy's regret by the reference's values ({@link ReferenceRegret}). */
    REGRET("regret", Phase.SOLUTION, Reads.REFERENCE, c -> new ReferenceRegret(c.reference(), c.minSide())),
    /** Value disagreement of the one-step lookahead targets ({@link ValueSplit}). */
    VALUE("value", Phase.SOLUTION, Reads.NOTHING, c -> new ValueSplit(c.options().minGain())),
    /** Policy disagreement of the one-step lookahead targets ({@link PolicySplit}). */
    POLICY("policy", Phase.SOLUTION, Reads.NOTHING, c -> new PolicySplit(c.options().minGain())),
    /** Blocked-move boundaries ({@link BlockedSplit}). */
    BLOCKED("blocked", Phase.SOLUTION, Reads.NOTHING, c -> new BlockedSplit(c.options().minGain())),
    /** Value-gradient halvings, an adaptive quadtree on V ({@link Gradient}). */
    GRADIENT("gradient", Phase.SOLUTION, Reads.NOTHING, c -> new Gradient());

    private final String label;
    private final Phase phase;
    private final Reads reads;
    private final Function<Context, SplitCriterion> factory;

    Criterion(String label, Phase phase, Reads reads, Function<Context, SplitCriterion> factory) {
        this.label = label;
        this.phase = phase;
        this.reads = reads;
        this.factory = factory;
    }

    /** The name used on the command line, in files and tables. */
    public String label() {
        return label;
    }

    /** The labels of every criterion, in declaration order: the values {@code --refine} accepts. */
    public static List<String> labels() {
        return Arrays.stream(values()).map(Criterion::label).toList();
    }

    /** {@link #labels()} for picocli's {@code ${COMPLETION-CANDIDATES}} in the {@code --refine} help. */
    public static final class Labels implements Iterable<String> {
        @Override
        public Iterator<String> iterator() {
            return labels().iterator();
        }
    }

    /** What a criterion reads besides the samples and the current partition. */
    public enum Reads {
        /** Nothing more. */
        NOTHING,
        /** The reference model ({@link ReferenceValues}) that the reference criteria share. */
        REFERENCE,
        /** The motion prior's {@link OccupancyMap}. */
        MAP
    }

    /**
     * What a criterion is built from: the refinement's options, its move of {@code step} metres with
     * a noise of {@code noise} metres, the background reward ({@link io.github.qualmdp.learn.Learner#background}
     * of the base Q-tree), the log's samples per unit volume, and the reference and the occupancy
     * map (each null unless a chosen criterion reads it).
     */
    public record Context(RefineOptions options, double step, double noise, double background, double density,
                          ReferenceValues reference, OccupancyMap map) {
        /** The narrowest side a reference split leaves: half of the options' least side. */
        double minSide() {
            return options.minSideSteps() * step / 2;
        }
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
        return phase;
    }

    /** The criterion's implementation for a refinement of context {@code c}. */
    SplitCriterion instance(Context c) {
        return factory.apply(c);
    }

    /** Whether the criterion reads the motion prior's {@link OccupancyMap}. */
    public boolean readsMap() {
        return reads == Reads.MAP;
    }

    /** Whether the criterion reads the reference model ({@link ReferenceValues}). */
    public boolean readsReference() {
        return reads == Reads.REFERENCE;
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
                + String.join(", ", labels()));
    }
}
