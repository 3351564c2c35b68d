package io.github.qualmdp.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

class WorldGeneratorTest {
    private static List<Scenario> STANDARD;

    @BeforeAll
    static void generate() {
        // not in a static initialiser: the parallel stream's workers would wait for the class to initialise
        STANDARD = GeneratedFixtures.worlds(WorldFamily.standard(), 100);
    }

    private static boolean onGrid(double v) {
        return Math.abs(v * 20 - Math.rint(v * 20)) < 1e-9;
    }

    @Test
    void generatedWorldsKeepEveryRule() {
        List<Scenario> all = new ArrayList<>(STANDARD);
        all.addAll(GeneratedFixtures.worlds(WorldFamily.walls(), 20));
        all.addAll(GeneratedFixtures.worlds(WorldFamily.open(), 20));
        for (Scenario w : all) {
            String n = w.name();
            WorldFamily f = WorldFamily.named(n.substring(0, n.lastIndexOf('-')));
            long seed = Long.parseLong(n.substring(n.lastIndexOf('-') + 1));
            assertEquals(seed, w.exploration().seed(), n + ": the exploration seed is the world's seed");
            assertEquals(new Area(0, 10, 0, 10), w.area(), n);
            assertEquals(0.5, w.step(), n);
            assertEquals(Noise.defaults(), w.noise(), n);
            assertEquals(0.9, w.discount(), n);
            assertEquals(20_000, w.exploration().transitions(), n);
            assertEquals(40, w.exploration().episodeLength(), n);
            // the start is free, checked by the shapes themselves rather than the grid
            for (Shape o : w.obstacles()) {
                assertFalse(o.contains(w.start().x(), w.start().y()), n + " start in " + o);
            }
            for (Region r : w.regions()) {
                assertFalse(r.shape().contains(w.start().x(), w.start().y()), n + " start in " + r.name());
            }
            Reachability reach = Reachability.of(w);
            assertEquals(List.of(), reach.violations(), n);
            assertTrue(reach.connected(), n);
            assertTrue(reach.obstacleFraction() <= f.maxObstacleFraction(), n);
            long goals = w.regions().stream().filter(r -> r.reward() > 0).count();
            long pits = w.regions().stream().filter(r -> r.reward() < 0).count();
            assertTrue(goals >= 1 && f.goals().contains((int) goals), n + " goals " + goals);
            assertTrue(f.pits().contains((int) pits), n + " pits " + pits);
            assertEquals(w.regions().size(), goals + pits, n + ": no region of reward 0");
            double regionArea = 0;
            for (int i = 0; i < w.regions().size(); i++) {
                Region r = w.regions().get(i);
                Shape s = r.shape();
                double size = Math.max(s.maxX() - s.minX(), s.maxY() - s.minY());
                assertTrue(size >= 0.5 - 1e-9 && size <= 3 + 1e-9, n + " " + r.name() + " size " + size);
                assertTrue(r.reward() == Math.rint(r.reward()) && Math.abs(r.reward()) >= 1
                        && Math.abs(r.reward()) <= 10, n + " " + r.name());
                assertTrue(reach.regionReachableCells(i) > 0, n + " " + r.name() + " reachable");
                assertTrue(reach.regionFreeCells(i) >= 0.75 * reach.regionCells(i), n + " " + r.name() + " free");
                for (Shape o : w.obstacles()) {
                    assertFalse(WorldGenerator.overlap(s, o), n + " " + r.name() + " meets " + o);
                }
                for (int j = 0; j < i; j++) {
                    assertFalse(WorldGenerator.overlap(s, w.regions().get(j).shape()), n + " " + r.name());
                }
                regionArea += s instanceof Circle c ? Math.PI * c.r() * c.r() : (s.maxX() - s.minX()) * (s.maxY() - s.minY());
            }
            assertTrue(regionArea <= 0.2 * 100 + 1e-9, n + " regions cover " + regionArea);
            List<Shape> shapes = new ArrayList<>(w.obstacles());
            w.regions().forEach(r -> shapes.add(r.shape()));
            for (Shape s : shapes) {
                if (s instanceof Rect r) {
                    assertTrue(onGrid(r.xMin()) && onGrid(r.xMax()) && onGrid(r.yMin()) && onGrid(r.yMax()), n + " " + r);
                } else {
                    Circle c = (Circle) s;
                    assertTrue(onGrid(c.cx()) && onGrid(c.cy()) && onGrid(c.r()), n + " " + c);
                }
            }
        }
    }

    @Test
    void theSameSeedGivesTheSameBytesAndOtherSeedsOtherWorlds() {
        for (long s : new long[] {1, 2, 77, 1001, 123456789L}) {
            String a = ScenarioWriter.json(WorldGenerator.generate(WorldFamily.standard(), s));
            String b = ScenarioWriter.json(WorldGenerator.generate(WorldFamily.standard(), s));
            assertEquals(a, b, "seed " + s);
        }
        Set<List<Object>> layouts = new HashSet<>();
        for (Scenario w : STANDARD) {
            assertTrue(layouts.add(List.of(w.regions(), w.obstacles(), w.start())), w.name() + " repeats a world");
        }
        // the same seed in another family is another world
        assertNotEquals(STANDARD.get(0).regions(), WorldGenerator.generate(WorldFamily.walls(), 1).regions());
        assertEquals("standard-1", STANDARD.get(0).name());
    }

    @Test
    void theStandardFamilyHasTheVarietyItPromises() {
        Set<Integer> obstacleCounts = new TreeSet<>();
        Set<Integer> goalCounts = new TreeSet<>();
        Set<Integer> pitCounts = new TreeSet<>();
        Set<Double> rewards = new TreeSet<>();
        int circles = 0;
        int rects = 0;
        int corners = 0;
        int edges = 0;
        int uAroundGoal = 0;
        int small = 0;
        int large = 0;
        Set<String> kinds = new TreeSet<>();
        for (Scenario w : STANDARD) {
            String d = w.description();
            for (String k : List.of("wall", "box", "pillar", "U opening up", "U opening down", "U opening left",
                    "U opening right", "corridor", "door")) {
                if (d.contains(k)) {
                    kinds.add(k);
                }
            }
            if (d.matches(".*U opening \\w+ around goal.*")) {
                uAroundGoal++;
            }
            obstacleCounts.add(d.contains("no obstacles") ? 0 : d.split(";").length - 1);
            goalCounts.add((int) w.regions().stream().filter(r -> r.reward() > 0).count());
            pitCounts.add((int) w.regions().stream().filter(r -> r.reward() < 0).count());
            for (Region r : w.regions()) {
                rewards.add(r.reward());
                Shape s = r.shape();
                if (s instanceof Circle) {
                    circles++;
                } else {
                    rects++;
                }
                boolean left = s.minX() == 0;
                boolean right = s.maxX() == 10;
                boolean bottom = s.minY() == 0;
                boolean top = s.maxY() == 10;
                if ((left || right) && (bottom || top)) {
                    corners++;
                } else if (left || right || bottom || top) {
                    edges++;
                }
                double size = Math.max(s.maxX() - s.minX(), s.maxY() - s.minY());
                small += size <= 1 ? 1 : 0;
                large += size >= 2.5 ? 1 : 0;
            }
        }
        assertEquals(Set.of(0, 1, 2, 3, 4), obstacleCounts);
        assertEquals(Set.of(1, 2, 3), goalCounts);
        assertEquals(Set.of(0, 1, 2, 3), pitCounts);
        assertEquals(20, rewards.size(), "every reward from -10 to -1 and 1 to 10: " + rewards);
        assertEquals(Set.of("box", "corridor", "door", "pillar", "U opening down", "U opening left",
                "U opening right", "U opening up", "wall"), kinds);
        assertTrue(uAroundGoal >= 5, "U-shapes around a goal: " + uAroundGoal);
        assertTrue(circles >= 50 && rects >= 50, circles + " circles, " + rects + " rects");
        assertTrue(corners >= 30 && edges >= 30, corners + " in corners, " + edges + " against an edge");
        assertTrue(small >= 20 && large >= 20, small + " small, " + large + " large");
    }

    @Test
    void familiesAreValidatedAndNamed() {
        assertEquals("standard", WorldFamily.DEFAULT);
        assertEquals(WorldFamily.standard(), WorldFamily.named("standard"));
        assertEquals(List.of("standard", "open", "walls"), WorldFamily.all().stream().map(WorldFamily::name).toList());
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> WorldFamily.named("forest"));
        assertTrue(e.getMessage().contains("standard, open, walls"), e.getMessage());
        WorldFamily s = WorldFamily.standard();
        assertThrows(IllegalArgumentException.class, () -> new WorldFamily("Bad Name", 10, s.goals(), s.pits(),
                s.goalRewards(), s.pitRewards(), 0.5, 3, 0.25, 0.2, s.obstacles(), s.mix(), 0.5, 0.2, 0.25));
        assertThrows(IllegalArgumentException.class, () -> new WorldFamily("x", 10, new WorldFamily.Range(0, 2),
                s.pits(), s.goalRewards(), s.pitRewards(), 0.5, 3, 0.25, 0.2, s.obstacles(), s.mix(), 0.5, 0.2, 0.25));
        assertThrows(IllegalArgumentException.class, () -> new WorldFamily("x", 10, s.goals(), s.pits(),
                new WorldFamily.Range(0, 5), s.pitRewards(), 0.5, 3, 0.25, 0.2, s.obstacles(), s.mix(), 0.5, 0.2, 0.25));
        assertThrows(IllegalArgumentException.class, () -> new WorldFamily("x", 10, s.goals(), s.pits(),
                s.goalRewards(), s.pitRewards(), 0.5, 3, 0.6, 0.6, s.obstacles(), s.mix(), 0.5, 0.2, 0.25));
        assertThrows(IllegalArgumentException.class, () -> new WorldFamily("x", 10, s.goals(), s.pits(),
                s.goalRewards(), s.pitRewards(), 2, 1, 0.25, 0.2, s.obstacles(), s.mix(), 0.5, 0.2, 0.25));
        assertThrows(IllegalArgumentException.class, () -> new WorldFamily("x", 10, s.goals(), s.pits(),
                s.goalRewards(), s.pitRewards(), 0.5, 3, 0.25, 0.2, s.obstacles(),
                new WorldFamily.ObstacleMix(0, 0, 0, 0), 0.5, 0.2, 0.25));
        assertThrows(IllegalArgumentException.class, () -> new WorldFamily.Range(3, 2));
        // a family whose rules cannot be met says so instead of looping
        WorldFamily crowded = new WorldFamily("crowded", 10, new WorldFamily.Range(3, 3), new WorldFamily.Range(3, 3),
                s.goalRewards(), s.pitRewards(), 3, 3, 0, 0, s.obstacles(), s.mix(), 0.5, 0.05, 0.25);
        IllegalStateException x = assertThrows(IllegalStateException.class, () -> WorldGenerator.generate(crowded, 1));
        assertTrue(x.getMessage().startsWith("family crowded, seed 1: no valid world"), x.getMessage());
    }

    @Test
    void theOpenFamilyHasNoObstaclesAndTheWallsFamilyMany() {
        for (Scenario w : GeneratedFixtures.worlds(WorldFamily.open(), 20)) {
            assertTrue(w.obstacles().isEmpty(), w.name());
        }
        for (Scenario w : GeneratedFixtures.worlds(WorldFamily.walls(), 20)) {
            int structures = w.description().split(";").length - 1;
            assertTrue(structures >= 3 && structures <= 6, w.description());
        }
    }
}
