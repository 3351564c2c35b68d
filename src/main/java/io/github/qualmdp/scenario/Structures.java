package io.github.qualmdp.scenario;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import java.util.function.DoubleSupplier;

/**
 * The obstacle structures a generated world is built of ({@link WorldGenerator}): thin walls across
 * the area or from an edge, with doors; boxes and round pillars; U-shapes opening in any direction,
 * some with a goal inside; corridors of two parallel walls. Every coordinate is a multiple of
 * {@value WorldGenerator#GRID} m. Each draw takes its numbers from the world's one stream, in a
 * fixed order, so a family and a seed give the same structures.
 */
final class Structures {
    private static final double PER_METRE = 20; // 1 / GRID
    /** Least length of wall on each side of a door (m). */
    private static final double DOOR_MARGIN = 0.8;
    private static final double[] THICKNESS = {0.1, 0.15, 0.2};
    private static final String[] OPENINGS = {"up", "down", "right", "left"};

    /** The kinds of obstacle structure, weighted by {@link WorldFamily.ObstacleMix}. */
    enum Kind { WALL, BOX, U_SHAPE, CORRIDOR }

    /** An obstacle structure: its parts, its bounding box, a goal inside it (or null), its label. */
    record Structure(List<Shape> parts, double minX, double maxX, double minY, double maxY, Region goal,
                     String label) {
    }

    private final WorldFamily f;
    private final SplittableRandom rng;
    private final double side;
    private final double clear;

    /** Draws from {@code rng} for a world of {@code f}, structures {@code clear} apart. */
    Structures(WorldFamily f, SplittableRandom rng, double clear) {
        this.f = f;
        this.rng = rng;
        this.side = f.side();
        this.clear = clear;
    }

    /**
     * A structure of {@code kind}, or null when the draw fits none; a U-shape holds a goal named
     * {@code goal} (null: none) whose reward {@code reward} draws when the goal is placed.
     */
    Structure draw(Kind kind, String goal, DoubleSupplier reward) {
        return switch (kind) {
            case WALL -> wall();
            case BOX -> box();
            case U_SHAPE -> uShape(goal, reward);
            case CORRIDOR -> corridor();
        };
    }

    Kind kind() {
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
    double grid(double lo, double hi) {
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

    static double snap(double v) {
        return Math.round(v * PER_METRE) / PER_METRE;
    }

    Structure wall() {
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

    Structure box() {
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

    Structure uShape(String goalName, DoubleSupplier reward) {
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
        if (goalName != null) {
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
            goal = new Region(goalName, g, reward.getAsDouble());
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

    Structure corridor() {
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
}
