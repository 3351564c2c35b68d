package io.github.qualmdp.refine;

import java.util.Collections;
import java.util.EnumSet;
import java.util.Locale;
import java.util.Objects;
import java.util.Set;
import java.util.stream.Collectors;

/**
 * Settings of a refinement, validated. Lengths are in steps (the step is estimated from the data:
 * the median move).
 *
 * <ul>
 * <li>{@code criteria}: which criteria propose splits (not empty; held and printed in
 * {@link Criterion}'s declaration order, so a run's record is the same from one JVM to the next);</li>
 * <li>{@code maxQStates}: the q-state budget;</li>
 * <li>{@code minSamples}: the fewest samples (at t) a side of a split keeps; 0 derives it from the
 *     data: {@code sideShare} times the samples an average step-by-step square of the domain holds,
 *     at least {@value #MIN_DERIVED_SAMPLES}, so that a log four times smaller still splits small
 *     goals;</li>
 * <li>{@code minGain}: the least gain of a {@link Criterion#VALUE}, {@link Criterion#POLICY} or
 *     {@link Criterion#BLOCKED} split (a fraction of its criterion's remaining error);</li>
 * <li>{@code maxRounds}: the most rounds; {@code splitsPerRound}: the splits of a round after the
 *     first solution (one per q-state), and the q-states the rounds before it leave for them;</li>
 * <li>{@code capSteps} and {@code rewardSteps}: the largest side that {@link Criterion#SIZE_CAP} and
 *     {@link Criterion#REWARD_SIZE} leave; {@code minSideSteps}: the narrowest side a split after the
 *     first solution may leave (no sliver that one move jumps over);</li>
 * <li>{@code minLeafSteps}: before refining, the base Q-tree's splits that leave a side narrower
 *     than this are undone (J48 fits a round region's edge with slivers of a few centimetres that
 *     no move can stay in and that would spend the budget); 0 keeps the base tree as it is;</li>
 * <li>{@code referenceSteps}: the cell of {@link Criterion#REFERENCE}'s reference grid; 0 derives it
 *     from the data: the side of a square that holds {@value #REFERENCE_SAMPLES} samples on average,
 *     at most half a step (a quarter of a step at 20,000 transitions over 100 m², half a step at
 *     5,000), and the refinement coarsens it to the q-state limit's cells where it would pass them
 *     (from about 50,000 transitions over 100 m² with the default limit);</li>
 * <li>{@code structureShare}: the share of the budget that the {@link Criterion.Phase#STRUCTURE}
 *     rounds may fill when {@link Criterion#REFERENCE} follows them;</li>
 * <li>{@code solutionRounds}: the rounds of {@link Criterion.Phase#SOLUTION} splits
 *     ({@code splitsPerRound} each) that the earlier phases leave budget for.</li>
 * </ul>
 *
 * <p>The defaults ({@link #defaults()}) were chosen on generated worlds {@code standard:1-100}
 * and {@code standard:2001-2100} alone; {@code docs/history.md} gives what every variant
 * measured there and on the held-out worlds.
 */
public record RefineOptions(Set<Criterion> criteria, int maxQStates, int minSamples, double sideShare,
                            double minGain, int maxRounds, int splitsPerRound, double capSteps, double rewardSteps,
                            double minSideSteps, double minLeafSteps, double referenceSteps, double structureShare,
                            int solutionRounds) {
    /** The mean samples of a reference cell when {@code referenceSteps} is derived from the data. */
    public static final int REFERENCE_SAMPLES = 12;

    /** The fewest samples a side keeps when {@code minSamples} is derived from the data. */
    public static final int MIN_DERIVED_SAMPLES = 5;

    /**
     * The criteria of the default refinement: splits that keep most of a finer reference model's
     * policy in turn with splits where its values spread most inside a box, then rounds on the
     * refined model's own solution that split where its policy loses most by the reference's
     * values; after every split, boxes that hold both sides of an obstacle (by their samples' gap,
     * else by the motion prior's map) are split at it, and rewarded boxes that reach far past their
     * samples into background are cut back to them. Of the combinations measured on the tuning
     * worlds ({@code docs/history.md}) it scored highest; {@link Criterion#WALL} before them
     * spent q-states that the reference phase uses better, {@link Criterion#OBSTACLE} finds the
     * boxes of a few samples that {@link Criterion#GAP}'s test cannot, and {@link Criterion#EXTENT}
     * undoes the reward J48 extrapolates from a few samples (sparse logs).
     */
    public static final Set<Criterion> DEFAULT_CRITERIA = Collections.unmodifiableSet(EnumSet.of(Criterion.GAP,
            Criterion.OBSTACLE, Criterion.EXTENT, Criterion.REFERENCE, Criterion.SPREAD, Criterion.REGRET));

    /**
     * The default budget: 96 q-states, 864 factored states with the 9 bound-sensor combinations,
     * under a quarter of the 50 cm grid's 3,600.
     */
    public static final int DEFAULT_MAX_Q_STATES = 96;

    /**
     * The default rounds left for the solution phase: 4 rounds of 4 splits, one re-learned and solved
     * model each. With {@link Criterion#REGRET}, 4 scored higher than 2 and 8 on the tuning worlds
     * (docs/history.md).
     */
    public static final int DEFAULT_SOLUTION_ROUNDS = 4;

    public RefineOptions {
        Objects.requireNonNull(criteria, "criteria");
        if (criteria.isEmpty()) {
            throw new IllegalArgumentException("criteria: give at least one refinement criterion");
        }
        // in declaration order: Set.copyOf's order changes from one JVM to the next, and run.json prints it
        criteria = Collections.unmodifiableSet(EnumSet.copyOf(criteria));
        if (maxQStates < 1) {
            throw new IllegalArgumentException("maxQStates must be >= 1, got " + maxQStates);
        }
        if (minSamples < 0) {
            throw new IllegalArgumentException("minSamples must be >= 0 (0: from the data), got " + minSamples);
        }
        requireFinite("sideShare", sideShare, 0, false);
        requireFinite("minGain", minGain, 0, true);
        if (maxRounds < 0) {
            throw new IllegalArgumentException("maxRounds must be >= 0, got " + maxRounds);
        }
        if (splitsPerRound < 1) {
            throw new IllegalArgumentException("splitsPerRound must be >= 1, got " + splitsPerRound);
        }
        requireFinite("capSteps", capSteps, 1, true);
        requireFinite("rewardSteps", rewardSteps, 1, true);
        requireFinite("minSideSteps", minSideSteps, 0, true);
        requireFinite("minLeafSteps", minLeafSteps, 0, true);
        requireFinite("referenceSteps", referenceSteps, 0, true);
        if (!(structureShare > 0 && structureShare <= 1)) {
            throw new IllegalArgumentException("structureShare must be in (0, 1], got " + structureShare);
        }
        if (solutionRounds < 1) {
            throw new IllegalArgumentException("solutionRounds must be >= 1, got " + solutionRounds);
        }
    }

    private static void requireFinite(String name, double v, double min, boolean inclusive) {
        if (!Double.isFinite(v) || (inclusive ? v < min : v <= min)) {
            throw new IllegalArgumentException(name + " must be finite and " + (inclusive ? ">= " : "> ") + min
                    + ", got " + v);
        }
    }

    /**
     * The default refinement: {@link #DEFAULT_CRITERIA}, {@value #DEFAULT_MAX_Q_STATES} q-states, the
     * fewest samples a side from the data (0.8 of a step square's), 4 splits a round after the
     * first solution, a size cap of 3 steps, goals halved to 1.5 steps, no side under a step, the
     * base tree's slivers under a step undone, the reference cell from the data's density, and half
     * the budget for the structure criteria when any is chosen (and for the gap splits of the base
     * tree).
     */
    public static RefineOptions defaults() {
        return new RefineOptions(DEFAULT_CRITERIA, DEFAULT_MAX_Q_STATES, 0, 0.8, 1e-3, 40, 4, 3, 1.5, 1, 1, 0, 0.5,
                DEFAULT_SOLUTION_ROUNDS);
    }

    /** These settings with other criteria. */
    public RefineOptions withCriteria(Set<Criterion> c) {
        return new RefineOptions(c, maxQStates, minSamples, sideShare, minGain, maxRounds, splitsPerRound, capSteps,
                rewardSteps, minSideSteps, minLeafSteps, referenceSteps, structureShare, solutionRounds);
    }

    public RefineOptions withMaxQStates(int n) {
        return new RefineOptions(criteria, n, minSamples, sideShare, minGain, maxRounds, splitsPerRound, capSteps,
                rewardSteps, minSideSteps, minLeafSteps, referenceSteps, structureShare, solutionRounds);
    }

    public RefineOptions withMaxRounds(int n) {
        return new RefineOptions(criteria, maxQStates, minSamples, sideShare, minGain, n, splitsPerRound, capSteps,
                rewardSteps, minSideSteps, minLeafSteps, referenceSteps, structureShare, solutionRounds);
    }

    public RefineOptions withMinSamples(int n) {
        return new RefineOptions(criteria, maxQStates, n, sideShare, minGain, maxRounds, splitsPerRound, capSteps,
                rewardSteps, minSideSteps, minLeafSteps, referenceSteps, structureShare, solutionRounds);
    }

    /**
     * The fewest samples a side keeps for {@code rows} samples whose domain has volume
     * {@code volume} (in the units of the Q-tree variables) and whose move is {@code step}: the
     * fixed {@code minSamples}, or when it is 0 {@code sideShare} times the samples of an average
     * step-sided cube of the domain, at least {@value #MIN_DERIVED_SAMPLES}.
     */
    public int minSamplesFor(int rows, double volume, double step, int dimensions) {
        if (minSamples > 0) {
            return minSamples;
        }
        double cube = Math.pow(step, dimensions);
        double perCube = volume > 0 ? rows * cube / volume : rows;
        return Math.max(MIN_DERIVED_SAMPLES, (int) Math.round(sideShare * perCube));
    }

    /**
     * The reference grid's cell (m) for {@code rows} samples over a domain of {@code volume} (0:
     * unknown, taken as the data's) and a move of {@code step}: {@code referenceSteps} steps, or
     * when that is 0 the side of a square holding {@value #REFERENCE_SAMPLES} samples on average,
     * at most half a step. Half a step because the motion prior, not a cell's few counts, carries a
     * fine cell's moves (the robot's displacements are known from every sample, and a cell that no
     * sample lies in takes points over its box), while a cell of a whole step is as coarse as the
     * grid it is to beat (measured at 5,000 transitions: {@code docs/history.md}).
     */
    public double referenceCell(int rows, double step, double volume) {
        if (referenceSteps > 0) {
            return referenceSteps * step;
        }
        double v = volume > 0 ? volume : 100 * step * step;
        return Math.min(step / 2, Math.sqrt(REFERENCE_SAMPLES * v / Math.max(1, rows)));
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
        return Collections.unmodifiableSet(c);
    }

    /** The label of a criterion set: {@code default}, or the labels joined by {@code +}. */
    public static String label(Set<Criterion> c) {
        if (c.equals(DEFAULT_CRITERIA)) {
            return "default";
        }
        return EnumSet.copyOf(c).stream().map(Criterion::label).collect(Collectors.joining("+"));
    }
}
