package io.github.qualmdp.scenario;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;

/**
 * One draw of a generated world from its family's stream ({@link WorldGenerator}): its obstacle
 * structures ({@link Structures}), then goals and pits (rects and circles in the open, against an
 * edge or in a corner; they meet neither each other nor an obstacle, touching apart), then a start
 * on the centre of a free step cell outside every region.
 */
final class WorldDraft {
    private static final int PLACEMENT_TRIES = 30;

    private final WorldFamily f;
    private final SplittableRandom rng;
    private final long seed;
    private final double side;
    private final double clear;
    private final Structures shapes;
    private final List<Structures.Structure> structures = new ArrayList<>();
    private final List<Region> regions = new ArrayList<>();
    private int goalCount;
    private int pitCount;

    WorldDraft(WorldFamily f, SplittableRandom rng, long seed) {
        this.f = f;
        this.rng = rng;
        this.seed = seed;
        this.side = f.side();
        this.clear = 1.2 * Scenario.DEFAULT_STEP;
        this.shapes = new Structures(f, rng, clear);
    }

    /** The drawn world, or null when a structure, region or the start found no place. */
    Scenario draw() {
        int nObstacles = count(f.obstacles());
        int nGoals = count(f.goals());
        int nPits = count(f.pits());
        for (int i = 0; i < nObstacles; i++) {
            boolean placed = false;
            Structures.Kind kind = shapes.kind();
            boolean withGoal = kind == Structures.Kind.U_SHAPE && goalCount < nGoals && rng.nextDouble() < f.goalInUShare();
            for (int t = 0; t < PLACEMENT_TRIES && !placed; t++) {
                Structures.Structure s = shapes.draw(kind, withGoal ? "goal-" + (goalCount + 1) : null, () -> reward(true));
                if (s != null && fits(s)) {
                    structures.add(s);
                    if (s.goal() != null) {
                        regions.add(s.goal());
                        goalCount++;
                    }
                    placed = true;
                }
            }
            if (!placed) {
                return null;
            }
        }
        while (goalCount < nGoals) {
            if (!placeRegion(true)) {
                return null;
            }
        }
        while (pitCount < nPits) {
            if (!placeRegion(false)) {
                return null;
            }
        }
        List<Shape> obstacles = new ArrayList<>();
        structures.forEach(s -> obstacles.addAll(s.parts()));
        Point start = start(obstacles);
        if (start == null) {
            return null;
        }
        String name = WorldGenerator.name(f, seed);
        return new Scenario(name, description(), new Area(0, side, 0, side), Scenario.DEFAULT_STEP,
                Noise.defaults(), start, 0, regions, obstacles, true, Scenario.DEFAULT_DISCOUNT,
                new Exploration(Exploration.DEFAULT_TRANSITIONS, Exploration.DEFAULT_EPISODE_LENGTH, seed));
    }

    private String description() {
        StringBuilder b = new StringBuilder("generated world (family ").append(f.name()).append(", seed ")
                .append(seed).append("): ").append(plural(goalCount, "goal")).append(", ")
                .append(plural(pitCount, "pit"));
        if (structures.isEmpty()) {
            b.append(", no obstacles");
        }
        for (Structures.Structure s : structures) {
            b.append("; ").append(s.label());
        }
        return b.toString();
    }

    private static String plural(int n, String word) {
        return n + " " + word + (n == 1 ? "" : "s");
    }

    private int count(WorldFamily.Range r) {
        return rng.nextInt(r.min(), r.max() + 1);
    }

    /** Inside the area, touching or clear of each edge, clear of every other structure. */
    private boolean fits(Structures.Structure s) {
        double[] gaps = {s.minX(), side - s.maxX(), s.minY(), side - s.maxY()};
        for (double g : gaps) {
            if (g < -1e-9 || (g > 1e-9 && g < clear - 1e-9)) {
                return false;
            }
        }
        for (Structures.Structure o : structures) {
            double gx = Math.max(o.minX() - s.maxX(), s.minX() - o.maxX());
            double gy = Math.max(o.minY() - s.maxY(), s.minY() - o.maxY());
            if (Math.max(gx, gy) < clear - 1e-9) {
                return false;
            }
        }
        return true;
    }

    private double reward(boolean goal) {
        WorldFamily.Range r = goal ? f.goalRewards() : f.pitRewards();
        return rng.nextInt(r.min(), r.max() + 1);
    }

    /** Places one goal or pit; false when no place was found. */
    private boolean placeRegion(boolean goal) {
        double reward = reward(goal);
        String name = goal ? "goal-" + (goalCount + 1) : "pit-" + (pitCount + 1);
        for (int t = 0; t < PLACEMENT_TRIES; t++) {
            Shape s = regionShape();
            if (s != null && placeable(s)) {
                regions.add(new Region(name, s, reward));
                if (goal) {
                    goalCount++;
                } else {
                    pitCount++;
                }
                return true;
            }
        }
        return false;
    }

    private Shape regionShape() {
        double u = rng.nextDouble();
        int where = u < f.cornerShare() ? 2 : u < f.cornerShare() + f.edgeShare() ? 1 : 0;
        boolean circle = rng.nextDouble() < 0.4;
        double w;
        double h;
        double r = 0;
        if (circle) {
            r = shapes.grid(f.minRegionSize() / 2, f.maxRegionSize() / 2);
            w = 2 * r;
            h = 2 * r;
        } else {
            w = shapes.grid(f.minRegionSize(), f.maxRegionSize());
            h = shapes.grid(f.minRegionSize(), f.maxRegionSize());
        }
        if (Double.isNaN(w) || Double.isNaN(h) || (circle && !(r > 0))) {
            return null;
        }
        double x;
        double y;
        if (where == 2) {
            int c = rng.nextInt(4);
            x = (c & 1) == 0 ? 0 : side - w;
            y = (c & 2) == 0 ? 0 : side - h;
        } else if (where == 1) {
            int e = rng.nextInt(4);
            double along = e < 2 ? shapes.grid(0, side - h) : shapes.grid(0, side - w);
            x = e == 0 ? 0 : e == 1 ? side - w : along;
            y = e == 2 ? 0 : e == 3 ? side - h : along;
        } else {
            x = shapes.grid(0.5, side - 0.5 - w);
            y = shapes.grid(0.5, side - 0.5 - h);
        }
        if (Double.isNaN(x) || Double.isNaN(y)) {
            return null;
        }
        return circle ? new Circle(Structures.snap(x + r), Structures.snap(y + r), r)
                : new Rect(Structures.snap(x), Structures.snap(x + w), Structures.snap(y), Structures.snap(y + h));
    }

    /** Its interior meets no other region and no obstacle (touching is allowed). */
    private boolean placeable(Shape s) {
        for (Region o : regions) {
            if (WorldGenerator.overlap(s, o.shape())) {
                return false;
            }
        }
        for (Structures.Structure st : structures) {
            for (Shape o : st.parts()) {
                if (WorldGenerator.overlap(s, o)) {
                    return false;
                }
            }
        }
        return true;
    }

    /** A free step-cell centre outside every region, or null. */
    private Point start(List<Shape> obstacles) {
        double step = Scenario.DEFAULT_STEP;
        int cells = (int) Math.floor(side / step + 1e-9);
        for (int t = 0; t < 200; t++) {
            double x = (rng.nextInt(cells) + 0.5) * step;
            double y = (rng.nextInt(cells) + 0.5) * step;
            boolean ok = true;
            for (Shape o : obstacles) {
                ok &= !o.contains(x, y);
            }
            for (Region r : regions) {
                ok &= !r.shape().contains(x, y);
            }
            if (ok) {
                return new Point(x, y);
            }
        }
        return null;
    }
}
