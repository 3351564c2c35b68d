package io.github.qualmdp.scenario;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.SplittableRandom;

/**
 * Draws worlds of a {@link WorldFamily} from a seed: obstacle structures (thin walls across the
 * area or from an edge, with doors; boxes and round pillars; U-shapes opening in any direction,
 * some with a goal inside; corridors of two parallel walls), then goals and pits (rects and
 * circles in the open, against an edge or in a corner; they meet neither each other nor an
 * obstacle, touching apart), then a start on the centre of a free
 * step cell outside every region. Every coordinate is a multiple of {@value #GRID} m, so the
 * occupancy grid of {@link Reachability} sees the obstacles' faces exactly. Distinct structures
 * keep {@code 1.2 * step} apart, and from each edge of the area they keep that distance or touch it.
 *
 * <p>A drawn world that breaks a rule ({@link #violations}) is drawn again from the same random
 * stream, so a family and a seed always give the same world, named {@code <family>-<seed>},
 * whose exploration seed is the world's seed.
 */
public final class WorldGenerator {
    /** Every coordinate and size is a multiple of this (m). */
    public static final double GRID = 0.05;
    /** Draws of a whole world before giving up. */
    static final int MAX_ATTEMPTS = 1000;
    /** Least share of a region's cells that must be free of obstacles. */
    static final double MIN_REGION_FREE = 0.75;

    private static final double PER_METRE = 20; // 1 / GRID
    private static final int PLACEMENT_TRIES = 30;
    /** Least length of wall on each side of a door (m). */
    private static final double DOOR_MARGIN = 0.8;
    private static final double[] THICKNESS = {0.1, 0.15, 0.2};
    private static final String[] OPENINGS = {"up", "down", "right", "left"};

    private WorldGenerator() {
    }

    /**
     * The world of {@code family} for {@code seed}.
     *
     * @throws IllegalStateException when no valid world comes out of {@value #MAX_ATTEMPTS} draws
     *                               (a family whose parameters cannot be met)
     */
    public static Scenario generate(WorldFamily family, long seed) {
        SplittableRandom rng = new SplittableRandom(seed ^ (0x9E3779B97F4A7C15L * family.name().hashCode()));
        List<String> last = List.of("no draw placed every structure, region and the start");
        for (int attempt = 0; attempt < MAX_ATTEMPTS; attempt++) {
            Scenario s = new Draft(family, rng, seed).draw();
            if (s == null) {
                continue;
            }
            List<String> v = violations(s, family);
            if (v.isEmpty()) {
                return s;
            }
            last = v;
        }
        throw new IllegalStateException("family " + family.name() + ", seed " + seed + ": no valid world in "
                + MAX_ATTEMPTS + " draws; last: " + String.join("; ", last));
    }

    /** The world's name for {@code family} and {@code seed}. */
    public static String name(WorldFamily family, long seed) {
        return family.name() + "-" + seed;
    }

    /**
     * What keeps {@code s} out of {@code family}: the rules of {@link Reachability#violations()}
     * (start free, free space connected, every region reachable, a goal), a region with less than
     * {@value #MIN_REGION_FREE} of its cells free, goal and pit counts outside the family's ranges, regions covering more
     * than {@code maxRegionFraction} of the area, obstacles more than {@code maxObstacleFraction}.
     * Empty when the world is valid. The counts and the region area come first: when one of them
     * fails, only they are reported.
     */
    public static List<String> violations(Scenario s, WorldFamily family) {
        List<String> v = new ArrayList<>();
        double regionArea = 0;
        int goals = 0;
        int pits = 0;
        for (Region g : s.regions()) {
            regionArea += area(g.shape());
            if (g.reward() > 0) {
                goals++;
            } else if (g.reward() < 0) {
                pits++;
            }
        }
        if (!family.goals().contains(goals)) {
            v.add(goals + " goals, the family asks for " + family.goals().min() + " to " + family.goals().max());
        }
        if (!family.pits().contains(pits)) {
            v.add(pits + " pits, the family asks for " + family.pits().min() + " to " + family.pits().max());
        }
        double total = s.area().width() * s.area().height();
        if (regionArea > family.maxRegionFraction() * total) {
            v.add(String.format(Locale.ROOT, "regions cover %.1f%% of the area, at most %.1f%% allowed",
                    100 * regionArea / total, 100 * family.maxRegionFraction()));
        }
        if (!v.isEmpty()) {
            return v; // the counts and areas are cheap; the grid is built only for a world that passes them
        }
        Reachability r = Reachability.of(s);
        v.addAll(r.violations());
        for (int i = 0; i < s.regions().size(); i++) {
            int cells = r.regionCells(i);
            int free = r.regionFreeCells(i);
            if (cells > 0 && free < MIN_REGION_FREE * cells) {
                v.add(String.format(Locale.ROOT, "regions[%d] (%s): only %d of its %d cells are free", i,
                        s.regions().get(i).name(), free, cells));
            }
        }
        if (r.obstacleFraction() > family.maxObstacleFraction()) {
            v.add(String.format(Locale.ROOT, "obstacles cover %.1f%% of the area, at most %.1f%% allowed",
                    100 * r.obstacleFraction(), 100 * family.maxObstacleFraction()));
        }
        return v;
    }

    /** True when the interiors of {@code a} and {@code b} meet (shapes that only touch do not). */
    static boolean overlap(Shape a, Shape b) {
        if (a instanceof Circle c && b instanceof Circle d) {
            double dx = c.cx() - d.cx();
            double dy = c.cy() - d.cy();
            double r = c.r() + d.r();
            return dx * dx + dy * dy < r * r;
        }
        if (a instanceof Circle c) {
            return circleMeetsRect(c, (Rect) b);
        }
        if (b instanceof Circle c) {
            return circleMeetsRect(c, (Rect) a);
        }
        return a.minX() < b.maxX() && b.minX() < a.maxX() && a.minY() < b.maxY() && b.minY() < a.maxY();
    }

    private static boolean circleMeetsRect(Circle c, Rect r) {
        double dx = c.cx() - Math.max(r.xMin(), Math.min(c.cx(), r.xMax()));
        double dy = c.cy() - Math.max(r.yMin(), Math.min(c.cy(), r.yMax()));
        return dx * dx + dy * dy < c.r() * c.r();
    }

    private static double area(Shape s) {
        if (s instanceof Circle c) {
            return Math.PI * c.r() * c.r();
        }
        return (s.maxX() - s.minX()) * (s.maxY() - s.minY());
    }

    /** The kinds of obstacle structure, weighted by {@link WorldFamily.ObstacleMix}. */
    private enum Kind { WALL, BOX, U_SHAPE, CORRIDOR }

    /** An obstacle structure: its parts, its bounding box, a goal inside it (or null), its label. */
    private record Structure(List<Shape> parts, double minX, double maxX, double minY, double maxY, Region goal,
                             String label) {
    }

    /** One draw of a world from the family's stream. */
    private static final class Draft {
        private final WorldFamily f;
        private final SplittableRandom rng;
        private final long seed;
        private final double side;
        private final double clear;
        private final List<Structure> structures = new ArrayList<>();
        private final List<Region> regions = new ArrayList<>();
        private int goalCount;
        private int pitCount;

        Draft(WorldFamily f, SplittableRandom rng, long seed) {
            this.f = f;
            this.rng = rng;
            this.seed = seed;
            this.side = f.side();
            this.clear = 1.2 * Scenario.DEFAULT_STEP;
        }

        /** The drawn world, or null when a structure, region or the start found no place. */
        Scenario draw() {
            int nObstacles = count(f.obstacles());
            int nGoals = count(f.goals());
            int nPits = count(f.pits());
            for (int i = 0; i < nObstacles; i++) {
                boolean placed = false;
                Kind kind = kind();
                boolean withGoal = kind == Kind.U_SHAPE && goalCount < nGoals && rng.nextDouble() < f.goalInUShare();
                for (int t = 0; t < PLACEMENT_TRIES && !placed; t++) {
                    Structure s = switch (kind) {
                        case WALL -> wall();
                        case BOX -> box();
                        case U_SHAPE -> uShape(withGoal);
                        case CORRIDOR -> corridor();
                    };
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
            String name = name(f, seed);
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
            for (Structure s : structures) {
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

        private Kind kind() {
            WorldFamily.ObstacleMix m = f.mix();
            double u = rng.nextDouble() * m.total();
            if (u < m.walls()) {
                return Kind.WALL;
            }
            u -= m.walls();
            if (u < m.boxes()) {
                return Kind.BOX;
            }
            u -= m.boxes();
            return u < m.uShapes() ? Kind.U_SHAPE : Kind.CORRIDOR;
        }

        /** A uniform multiple of GRID in [lo, hi], or NaN when there is none. */
        private double grid(double lo, double hi) {
            long a = (long) Math.ceil(lo * PER_METRE - 1e-9);
            long b = (long) Math.floor(hi * PER_METRE + 1e-9);
            if (a > b) {
                return Double.NaN;
            }
            return rng.nextLong(a, b + 1) / PER_METRE;
        }

        private double thickness() {
            return THICKNESS[rng.nextInt(THICKNESS.length)];
        }

        /** A rect given its extent along and across a wall's direction (vertical: along = y). */
        private static Rect rect(boolean vertical, double aLo, double aHi, double cLo, double cHi) {
            return vertical ? new Rect(snap(cLo), snap(cHi), snap(aLo), snap(aHi))
                    : new Rect(snap(aLo), snap(aHi), snap(cLo), snap(cHi));
        }

        private static double snap(double v) {
            return Math.round(v * PER_METRE) / PER_METRE;
        }

        private Structure wall() {
            double t = thickness();
            boolean vertical = rng.nextBoolean();
            double p = grid(1.5, side - 1.5 - t);
            double mode = rng.nextDouble();
            double a;
            double b;
            int doors;
            if (mode < 0.4) {
                a = 0;
                b = side;
                doors = 1 + rng.nextInt(2);
            } else if (mode < 0.75) {
                double len = grid(3, side - clear - 1);
                boolean low = rng.nextBoolean();
                a = low ? 0 : side - len;
                b = low ? len : side;
                doors = len >= 4 && rng.nextDouble() < 0.3 ? 1 : 0;
            } else {
                double len = grid(2.5, 6);
                a = grid(clear, side - clear - len);
                b = a + len;
                doors = len >= 4 && rng.nextDouble() < 0.3 ? 1 : 0;
            }
            if (Double.isNaN(p) || Double.isNaN(a) || Double.isNaN(b)) {
                return null;
            }
            List<Shape> parts = new ArrayList<>();
            double seg = (b - a) / Math.max(1, doors);
            double from = a;
            int made = 0;
            for (int j = 0; j < doors; j++) {
                double w = grid(0.8, 1.6);
                double s = grid(a + j * seg + DOOR_MARGIN, a + (j + 1) * seg - DOOR_MARGIN - w);
                if (Double.isNaN(s)) {
                    continue;
                }
                parts.add(rect(vertical, from, s, p, p + t));
                from = s + w;
                made++;
            }
            parts.add(rect(vertical, from, b, p, p + t));
            String label = (vertical ? "a vertical" : "a horizontal") + " wall"
                    + (a == 0 && b == side ? " across the area" : a == 0 || b == side ? " from an edge" : "")
                    + (made == 0 ? "" : made == 1 ? " with a door" : " with " + made + " doors");
            return structure(parts, null, label);
        }

        private Structure box() {
            if (rng.nextDouble() < 0.35) {
                double r = grid(0.3, 1.2);
                double cx = grid(clear + r, side - clear - r);
                double cy = grid(clear + r, side - clear - r);
                return structure(List.of(new Circle(cx, cy, r)), null, "a round pillar");
            }
            double w = grid(0.5, 2.5);
            double h = grid(0.5, 2.5);
            double x = grid(clear, side - clear - w);
            double y = grid(clear, side - clear - h);
            String label = "a box";
            if (rng.nextDouble() < 0.25) {
                switch (rng.nextInt(4)) {
                    case 0 -> x = 0;
                    case 1 -> x = side - w;
                    case 2 -> y = 0;
                    default -> y = side - h;
                }
                label = "a box against an edge";
            }
            return structure(List.of(new Rect(snap(x), snap(x + w), snap(y), snap(y + h))), null, label);
        }

        private Structure uShape(boolean withGoal) {
            double w = grid(1.5, 3.5);
            double d = grid(1.5, 3.5);
            double t = thickness();
            int open = rng.nextInt(4);
            double outerU = w + 2 * t;
            double outerV = d + t;
            boolean alongX = open < 2; // the U's width runs along x when it opens up or down
            double bw = alongX ? outerU : outerV;
            double bh = alongX ? outerV : outerU;
            double ox = grid(clear, side - clear - bw);
            double oy = grid(clear, side - clear - bh);
            if (Double.isNaN(ox) || Double.isNaN(oy)) {
                return null;
            }
            UFrame fr = new UFrame(open, ox, oy, outerV);
            List<Shape> parts = List.of(fr.rect(0, outerU, 0, t), fr.rect(0, t, 0, outerV),
                    fr.rect(w + t, outerU, 0, outerV));
            Region goal = null;
            String label = "a U opening " + OPENINGS[open];
            if (withGoal) {
                double m = 0.1;
                double room = Math.min(f.maxRegionSize(), Math.min(w, d) - 2 * m);
                if (room < f.minRegionSize()) {
                    return null;
                }
                Shape g;
                if (rng.nextDouble() < 0.35) {
                    double r = grid(f.minRegionSize() / 2, room / 2);
                    double cu = grid(t + m + r, t + w - m - r);
                    double cv = grid(t + m + r, t + d - m - r);
                    if (Double.isNaN(r) || Double.isNaN(cu) || Double.isNaN(cv)) {
                        return null;
                    }
                    g = fr.circle(cu, cv, r);
                } else {
                    double gw = grid(f.minRegionSize(), Math.min(f.maxRegionSize(), w - 2 * m));
                    double gh = grid(f.minRegionSize(), Math.min(f.maxRegionSize(), d - 2 * m));
                    if (Double.isNaN(gw) || Double.isNaN(gh)) {
                        return null;
                    }
                    double u0 = grid(t + m, t + w - m - gw);
                    double v0 = grid(t + m, t + d - m - gh);
                    if (Double.isNaN(u0) || Double.isNaN(v0)) {
                        return null;
                    }
                    g = fr.rect(u0, u0 + gw, v0, v0 + gh);
                }
                goal = new Region("goal-" + (goalCount + 1), g, reward(true));
                label += " around " + goal.name();
            }
            return structure(parts, goal, label);
        }

        /** Local U coordinates (u across the opening, v from the base towards it) mapped into the area. */
        private record UFrame(int open, double ox, double oy, double outerV) {
            double x(double u, double v) {
                return switch (open) {
                    case 0, 1 -> ox + u;
                    case 2 -> ox + v;
                    default -> ox + outerV - v;
                };
            }

            double y(double u, double v) {
                return switch (open) {
                    case 0 -> oy + v;
                    case 1 -> oy + outerV - v;
                    default -> oy + u;
                };
            }

            Rect rect(double u0, double u1, double v0, double v1) {
                double xa = x(u0, v0);
                double xb = x(u1, v1);
                double ya = y(u0, v0);
                double yb = y(u1, v1);
                return new Rect(snap(Math.min(xa, xb)), snap(Math.max(xa, xb)), snap(Math.min(ya, yb)),
                        snap(Math.max(ya, yb)));
            }

            Circle circle(double cu, double cv, double r) {
                return new Circle(snap(x(cu, cv)), snap(y(cu, cv)), snap(r));
            }
        }

        private Structure corridor() {
            double len = grid(3, 7);
            double g = grid(1.0, 2.0);
            double t = thickness();
            boolean vertical = rng.nextBoolean();
            double a;
            if (rng.nextDouble() < 0.4) {
                a = rng.nextBoolean() ? 0 : side - len;
            } else {
                a = grid(clear, side - clear - len);
            }
            double p = grid(clear, side - clear - 2 * t - g);
            if (Double.isNaN(a) || Double.isNaN(p)) {
                return null;
            }
            List<Shape> parts = List.of(rect(vertical, a, a + len, p, p + t),
                    rect(vertical, a, a + len, p + t + g, p + 2 * t + g));
            return structure(parts, null, (vertical ? "a vertical" : "a horizontal") + " corridor"
                    + (a == 0 || a + len == side ? " from an edge" : ""));
        }

        private Structure structure(List<Shape> parts, Region goal, String label) {
            double minX = Double.POSITIVE_INFINITY;
            double maxX = Double.NEGATIVE_INFINITY;
            double minY = Double.POSITIVE_INFINITY;
            double maxY = Double.NEGATIVE_INFINITY;
            for (Shape s : parts) {
                minX = Math.min(minX, s.minX());
                maxX = Math.max(maxX, s.maxX());
                minY = Math.min(minY, s.minY());
                maxY = Math.max(maxY, s.maxY());
            }
            return new Structure(List.copyOf(parts), minX, maxX, minY, maxY, goal, label);
        }

        /** Inside the area, touching or clear of each edge, clear of every other structure. */
        private boolean fits(Structure s) {
            double[] gaps = {s.minX(), side - s.maxX(), s.minY(), side - s.maxY()};
            for (double g : gaps) {
                if (g < -1e-9 || (g > 1e-9 && g < clear - 1e-9)) {
                    return false;
                }
            }
            for (Structure o : structures) {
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
                r = grid(f.minRegionSize() / 2, f.maxRegionSize() / 2);
                w = 2 * r;
                h = 2 * r;
            } else {
                w = grid(f.minRegionSize(), f.maxRegionSize());
                h = grid(f.minRegionSize(), f.maxRegionSize());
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
                double along = e < 2 ? grid(0, side - h) : grid(0, side - w);
                x = e == 0 ? 0 : e == 1 ? side - w : along;
                y = e == 2 ? 0 : e == 3 ? side - h : along;
            } else {
                x = grid(0.5, side - 0.5 - w);
                y = grid(0.5, side - 0.5 - h);
            }
            if (Double.isNaN(x) || Double.isNaN(y)) {
                return null;
            }
            return circle ? new Circle(snap(x + r), snap(y + r), r)
                    : new Rect(snap(x), snap(x + w), snap(y), snap(y + h));
        }

        /** Its interior meets no other region and no obstacle (touching is allowed). */
        private boolean placeable(Shape s) {
            for (Region o : regions) {
                if (overlap(s, o.shape())) {
                    return false;
                }
            }
            for (Structure st : structures) {
                for (Shape o : st.parts()) {
                    if (overlap(s, o)) {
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
}
