package io.github.qualmdp.refine;

import java.util.EnumSet;
import java.util.Locale;
import java.util.Objects;
import java.util.Set;
import java.util.stream.Collectors;

/**
 * Settings of a refinement, validated. {@code criteria}: which criteria propose splits (not
 * empty). Stopping rule: no more than {@code maxQStates} q-states; no side of a split with fewer
 * than {@code minSamples} samples (at t); a data-driven split must remove more than
 * {@code minGain} of its criterion's remaining error; at most {@code maxRounds} rounds. Each data
 * round applies the {@code splitsPerRound} best candidates (one per q-state). {@code capSteps}
 * and {@code rewardSteps}: the largest side, in steps, that {@link Criterion#SIZE_CAP} and
 * {@link Criterion#REWARD_SIZE} leave; {@code minSideSteps}: the narrowest side, in steps, that a
 * data-driven split may leave (no slivers that one move jumps over). The step is estimated from
 * the data: the median move.
 */
public record RefineOptions(Set<Criterion> criteria, int maxQStates, int minSamples, double minGain, int maxRounds,
                            int splitsPerRound, double capSteps, double rewardSteps, double minSideSteps) {
    /**
     * The criteria of the default refinement: walls, reward size and the size cap first, then
     * value-gradient halvings ({@link Criterion#GRADIENT}). Round 5 (3 seeds x 7 scenarios, 72 q-states; grid 0.951): this set
     * 0.937 (0.9373); the former default, value splits in place of the gradient, 0.935 (u-trap
     * 0.884 -> 0.895, one-goal 0.962 -> 0.961, multi-goal 0.953 -> 0.957, goals-and-pits 0.944 ->
     * 0.948; mixed, many-goals and walls-with-gaps unchanged: their geometric splits fill the
     * budget). The gradient's neighbours are boxes that samples move between (at least
     * {@code minSamples / 3} moves; 5 moves gave 0.9371, 3 gave 0.932 and 1 0.928, V jumps across a
     * wall); value and gradient together 0.936. Measured worse: geometric wall candidates also in
     * the data rounds (no change: no new wall appears), walls ranked before halvings when the
     * budget runs out in the geometric rounds 0.931, 8 q-states kept back for the data rounds 0.929,
     * a size cap of 5 steps 0.930 (with the gradient 0.932), of 6 steps with the gradient 0.937
     * (mixed 0.934 but walls-with-gaps 0.924), a budget of 80 0.931. With {@code splitsPerRound}
     * (8) q-states kept back from the geometric rounds for the gradient (so that mixed, many-goals
     * and walls-with-gaps get a data round at all): 0.939, mixed 0.920 -> 0.932, u-trap 0.901,
     * many-goals 0.943; 12 kept back 0.938, 16 0.936, geometric rounds stopped before one that
     * the budget would cut 0.938.
     * Round 6, an adaptive size cap. Tried: the geometric rounds halve only to 6 steps, then at
     * the first solution the boxes still wider than 4 steps whose gradient spread is at least a
     * fraction f of the largest are halved together, before the gradient's 8. 3 seeds x 7
     * scenarios: f = 0.5 0.938 (0.9381; this default 0.9390): mixed 0.932 -> 0.944, many-goals
     * 0.942, u-trap 0.901 -> 0.893, walls-with-gaps 0.931 -> 0.927; on seeds 4,5,6 instead 0.941
     * vs 0.939 (within the seed noise, so not taken). f = 0.7 (seed 1 only) 0.937, 0.3 0.936, 0.2
     * 0.935, 0.05 0.933; the threshold as the median spread of the wide boxes 0.938; the same
     * with wall rounds repeated after the halvings, or walled boxes always halved, 0.938 (no new
     * wall appears); 4 gradient splits a round 0.938 (this default with 4 a round: 0.934, u-trap
     * 0.859). Keeping the last halving level only for boxes that hold walled or rewarded samples
     * or touch one that does (before any solution), the freed budget to the gradient: 0.936.
     * Earlier rounds, with value splits in place of the gradient, 7 scenarios x seeds 1,2,3, 72
     * q-states (mean normalized score): that set 0.925; with blocked-move splits in place of walls (the
     * former default, at 100 q-states) 0.906; without the size cap, at 64, seed 1 only, 0.81
     * (value splits alone leave the large background boxes flat). {@link Criterion#POLICY} and
     * {@link Criterion#BLOCKED} are left out: within a box the one-step targets share V, so the
     * policy criterion finds almost nothing to split, and blocked-move splits did not help once
     * walls are placed. {@link Criterion#GRADIENT} with every face-sharing box a neighbour,
     * interleaved with the value splits, did not help on seed 1 at 72 q-states (mean 0.932 for that
     * set): in place of the size cap 0.913, with a coarser cap of 8 steps 0.910, added to that set
     * 0.926; with neighbours taken as the q-states the samples move into 0.927, weighting by sample
     * mass 0.926. It helps mixed (0.952 vs 0.935) but costs u-trap (0.65–0.83 vs 0.857) and one-goal.
     * With wall ends moved two noise-sigmas into the blocked side (see {@code Refiner.snapToEnd}),
     * 3 seeds: 0.935 (grid 0.951); u-trap 0.884 (was 0.814), walls-with-gaps 0.931, mixed 0.920.
     */
    public static final Set<Criterion> DEFAULT_CRITERIA =
            Set.copyOf(EnumSet.of(Criterion.GRADIENT, Criterion.WALL, Criterion.REWARD_SIZE, Criterion.SIZE_CAP));

    /**
     * The default budget: 96 q-states (864 factored states, under a quarter of the grid's 3,600;
     * round 7, see {@link #defaults()}: 100 solves under 5x faster than the grid on some
     * scenarios, 90 scored 0.946). Before round 7: 72 q-states (648 factored states with the 9 bound-sensor combinations,
     * under a fifth of the 50 cm grid's 3,600), which solve 7–11x faster than the grid; 80 gave the
     * same mean score (0.925) and 100 spends time for nothing. Round 5, gradient default with 8
     * q-states kept for the data round (3 seeds x 7 scenarios): 72 0.939, 76 0.938, 80 0.938.
     */
    public static final int DEFAULT_MAX_Q_STATES = 96;

    public RefineOptions {
        Objects.requireNonNull(criteria, "criteria");
        if (criteria.isEmpty()) {
            throw new IllegalArgumentException("criteria: give at least one refinement criterion");
        }
        criteria = Set.copyOf(EnumSet.copyOf(criteria));
        if (maxQStates < 1) {
            throw new IllegalArgumentException("maxQStates must be >= 1, got " + maxQStates);
        }
        if (minSamples < 1) {
            throw new IllegalArgumentException("minSamples must be >= 1, got " + minSamples);
        }
        if (!(minGain >= 0) || !Double.isFinite(minGain)) {
            throw new IllegalArgumentException("minGain must be finite and >= 0, got " + minGain);
        }
        if (maxRounds < 0) {
            throw new IllegalArgumentException("maxRounds must be >= 0, got " + maxRounds);
        }
        if (splitsPerRound < 1) {
            throw new IllegalArgumentException("splitsPerRound must be >= 1, got " + splitsPerRound);
        }
        if (!(capSteps >= 1) || !Double.isFinite(capSteps)) {
            throw new IllegalArgumentException("capSteps must be finite and >= 1, got " + capSteps);
        }
        if (!(rewardSteps >= 1) || !Double.isFinite(rewardSteps)) {
            throw new IllegalArgumentException("rewardSteps must be finite and >= 1, got " + rewardSteps);
        }
        if (!(minSideSteps >= 0) || !Double.isFinite(minSideSteps)) {
            throw new IllegalArgumentException("minSideSteps must be finite and >= 0, got " + minSideSteps);
        }
    }

    /**
     * The default refinement: 96 q-states, 40 samples a side, 4 gradient splits a round, a size
     * cap of 3 steps, goals halved to 1.5 steps, no side under a step. Round 7 (after wall faces
     * were moved into the obstacle, {@code Refiner.snapToFace}, and pits were no longer halved),
     * mean normalized score over 7 scenarios x exploration seeds 1–6 (grid 0.952): the round-6
     * default (72 q-states, cap 4, goals to 2 steps, 8 a round) 0.941; goals to 1 step at 80
     * q-states 0.946 (seeds 1–3); cap 3 and goals to 1.5 steps at 90 q-states 0.946, at 96 0.949,
     * at 100 0.950; at 96 with 4 splits a round (this default) 0.951, with the policy criterion
     * added 0.949, goals to 1.25 steps 0.949. Halving pits as well as goals: 0.947. A budget of
     * 120–133 with cap 2–4 scored lower (0.938–0.948) and solves under 5x faster than the grid.
     * Round 8, samples a side at 96 q-states, seeds 1–6: 20 0.936, 30 0.951, 40 0.955, 50 0.954,
     * 60 0.951; on seeds 7–9, held out until then (grid 0.959): 30 0.928, 40 0.938. With wall ends
     * that meet a wall across them also moved into it and the face test at 2x the next gap (was
     * 3x), 40 a side: seeds 1–6 0.955 (grid 0.952), seeds 7–9 0.947 (u-trap 0.841 -> 0.903).
     */
    public static RefineOptions defaults() {
        return new RefineOptions(DEFAULT_CRITERIA, DEFAULT_MAX_Q_STATES, 40, 1e-3, 40, 4, 3, 1.5, 1);
    }

    /** These settings with other criteria. */
    public RefineOptions withCriteria(Set<Criterion> c) {
        return new RefineOptions(c, maxQStates, minSamples, minGain, maxRounds, splitsPerRound, capSteps, rewardSteps, minSideSteps);
    }

    public RefineOptions withMaxQStates(int n) {
        return new RefineOptions(criteria, n, minSamples, minGain, maxRounds, splitsPerRound, capSteps, rewardSteps, minSideSteps);
    }

    public RefineOptions withMaxRounds(int n) {
        return new RefineOptions(criteria, maxQStates, minSamples, minGain, n, splitsPerRound, capSteps, rewardSteps, minSideSteps);
    }

    /**
     * The criteria named by {@code spec}: {@code default} (the default set) or a comma-separated
     * list of criterion labels ({@code value,size-cap}).
     */
    public static Set<Criterion> parseCriteria(String spec) {
        String s = spec == null ? "" : spec.trim().toLowerCase(Locale.ROOT);
        if (s.isEmpty() || s.equals("default")) {
            return DEFAULT_CRITERIA;
        }
        EnumSet<Criterion> c = EnumSet.noneOf(Criterion.class);
        for (String part : s.split(",")) {
            c.add(Criterion.parse(part));
        }
        return Set.copyOf(c);
    }

    /** The label of a criterion set: {@code default}, or the labels joined by {@code +}. */
    public static String label(Set<Criterion> c) {
        if (c.equals(DEFAULT_CRITERIA)) {
            return "default";
        }
        return EnumSet.copyOf(c).stream().map(Criterion::label).collect(Collectors.joining("+"));
    }
}
