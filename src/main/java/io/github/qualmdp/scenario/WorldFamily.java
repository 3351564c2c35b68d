package io.github.qualmdp.scenario;

import java.util.List;
import java.util.Objects;

/**
 * The parameters of a family of generated worlds ({@link WorldGenerator}): square area of side
 * {@code side} metres with the step, noise, discount and exploration of docs/architecture.md §2's defaults;
 * how many goals (positive reward), pits (negative reward) and obstacle structures a world holds
 * and what rewards they carry; the size of a region (side of a rect or diameter of a circle, in
 * metres); the chance that a region lies against an edge of the area or in a corner (else in the
 * open); the weights of the obstacle kinds; the chance that a U-shape holds a goal; and the largest
 * shares of the area that regions and obstacles may cover.
 *
 * <p>Validated: a lowercase name of letters, digits and dashes; {@code side >= 4}; counts
 * {@code 0 <= min <= max}, at least one goal; goal rewards {@code > 0}, pit rewards {@code < 0};
 * {@code 0 < minRegionSize <= maxRegionSize <= side / 3}; shares in [0, 1] with
 * {@code edgeShare + cornerShare <= 1}; weights {@code >= 0}, not all zero when obstacles may be
 * drawn; fractions in (0, 1).
 */
public record WorldFamily(String name, double side, Range goals, Range pits, Range goalRewards, Range pitRewards,
                          double minRegionSize, double maxRegionSize, double edgeShare, double cornerShare,
                          Range obstacles, ObstacleMix mix, double goalInUShare, double maxRegionFraction,
                          double maxObstacleFraction) {
    /** The family used when none is named. */
    public static final String DEFAULT = "standard";

    /** An integer range {@code [min, max]}. */
    public record Range(int min, int max) {
        public Range {
            if (min > max) {
                throw new IllegalArgumentException("range [" + min + ", " + max + "]: min must be <= max");
            }
        }

        /** True when {@code v} lies in the range. */
        public boolean contains(int v) {
            return v >= min && v <= max;
        }
    }

    /**
     * Relative weights of the obstacle structures: thin walls with doors, boxes (rects and round
     * pillars), U-shapes, corridors (two parallel walls); each {@code >= 0}.
     */
    public record ObstacleMix(double walls, double boxes, double uShapes, double corridors) {
        public ObstacleMix {
            for (double w : new double[] {walls, boxes, uShapes, corridors}) {
                if (!(w >= 0) || !Double.isFinite(w)) {
                    throw new IllegalArgumentException("obstacle weight " + w + " must be a finite number >= 0");
                }
            }
        }

        /** The sum of the weights. */
        public double total() {
            return walls + boxes + uShapes + corridors;
        }
    }

    public WorldFamily {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(goals, "goals");
        Objects.requireNonNull(pits, "pits");
        Objects.requireNonNull(goalRewards, "goalRewards");
        Objects.requireNonNull(pitRewards, "pitRewards");
        Objects.requireNonNull(obstacles, "obstacles");
        Objects.requireNonNull(mix, "mix");
        if (!name.matches("[a-z][a-z0-9-]*")) {
            throw new IllegalArgumentException("name = '" + name + "' must be lowercase letters, digits and dashes, "
                    + "starting with a letter");
        }
        if (!(side >= 4) || !Double.isFinite(side)) {
            throw new IllegalArgumentException("side = " + side + " must be a finite number >= 4");
        }
        if (goals.min() < 1) {
            throw new IllegalArgumentException("goals = " + goals + ": a world needs at least one goal");
        }
        if (pits.min() < 0 || obstacles.min() < 0) {
            throw new IllegalArgumentException("pits and obstacles must not be negative counts");
        }
        if (goalRewards.min() <= 0) {
            throw new IllegalArgumentException("goalRewards = " + goalRewards + " must be > 0");
        }
        if (pitRewards.max() >= 0) {
            throw new IllegalArgumentException("pitRewards = " + pitRewards + " must be < 0");
        }
        if (!(minRegionSize > 0 && minRegionSize <= maxRegionSize && maxRegionSize <= side / 3)) {
            throw new IllegalArgumentException("region sizes [" + minRegionSize + ", " + maxRegionSize
                    + "] must satisfy 0 < min <= max <= side / 3");
        }
        share("edgeShare", edgeShare);
        share("cornerShare", cornerShare);
        share("goalInUShare", goalInUShare);
        if (edgeShare + cornerShare > 1) {
            throw new IllegalArgumentException("edgeShare + cornerShare = " + (edgeShare + cornerShare)
                    + " must be <= 1");
        }
        if (obstacles.max() > 0 && !(mix.total() > 0)) {
            throw new IllegalArgumentException("mix: all obstacle weights are 0 but obstacles = " + obstacles);
        }
        if (!(maxRegionFraction > 0 && maxRegionFraction < 1)) {
            throw new IllegalArgumentException("maxRegionFraction = " + maxRegionFraction + " must be in (0, 1)");
        }
        if (!(maxObstacleFraction > 0 && maxObstacleFraction < 1)) {
            throw new IllegalArgumentException("maxObstacleFraction = " + maxObstacleFraction + " must be in (0, 1)");
        }
    }

    private static void share(String field, double v) {
        if (!(v >= 0 && v <= 1)) {
            throw new IllegalArgumentException(field + " = " + v + " must be in [0, 1]");
        }
    }

    /**
     * The default family: 10 m x 10 m; 1-3 goals of reward +1..+10 and 0-3 pits of -10..-1, 0.5 m to
     * 3 m across, a quarter against an edge and a fifth in a corner; 0-4 obstacle structures, every
     * kind equally likely, half of the U-shapes around a goal; regions cover at most 20% of the area,
     * obstacles at most 25%.
     */
    public static WorldFamily standard() {
        return new WorldFamily("standard", 10, new Range(1, 3), new Range(0, 3), new Range(1, 10),
                new Range(-10, -1), 0.5, 3, 0.25, 0.2, new Range(0, 4), new ObstacleMix(1, 1, 1, 1), 0.5, 0.2, 0.25);
    }

    /** As {@link #standard()} without obstacles. */
    public static WorldFamily open() {
        WorldFamily s = standard();
        return new WorldFamily("open", s.side, s.goals, s.pits, s.goalRewards, s.pitRewards, s.minRegionSize,
                s.maxRegionSize, s.edgeShare, s.cornerShare, new Range(0, 0), s.mix, s.goalInUShare,
                s.maxRegionFraction, s.maxObstacleFraction);
    }

    /** As {@link #standard()} with 3-6 structures, mostly walls with doors, U-shapes and corridors. */
    public static WorldFamily walls() {
        WorldFamily s = standard();
        return new WorldFamily("walls", s.side, s.goals, s.pits, s.goalRewards, s.pitRewards, s.minRegionSize,
                s.maxRegionSize, s.edgeShare, s.cornerShare, new Range(3, 6), new ObstacleMix(2, 0.5, 1, 1), 0.6,
                s.maxRegionFraction, 0.3);
    }

    /** The declared families: standard (the default), open, walls. */
    public static List<WorldFamily> all() {
        return List.of(standard(), open(), walls());
    }

    /**
     * The declared family {@code name}.
     *
     * @throws IllegalArgumentException naming the declared families when there is none of that name
     */
    public static WorldFamily named(String name) {
        for (WorldFamily f : all()) {
            if (f.name().equals(name)) {
                return f;
            }
        }
        throw new IllegalArgumentException("no world family '" + name + "' (families: "
                + String.join(", ", all().stream().map(WorldFamily::name).toList()) + ")");
    }
}
