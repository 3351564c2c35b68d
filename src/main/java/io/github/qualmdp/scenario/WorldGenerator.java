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
            Scenario s = new WorldDraft(family, rng, seed).draw();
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
}
