package io.github.qualmdp.scenario;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Test;

class ReachabilityTest {
    /** A goal at (6..7, 6..7) inside a closed box of 0.1 m walls from 5 to 8, with a door of {@code door} m (0: none). */
    static Scenario boxedGoal(double door) {
        List<Shape> walls = new ArrayList<>();
        walls.add(new Rect(5, 8, 5, 5.1)); // bottom
        walls.add(new Rect(5, 5.1, 5, 8)); // left
        walls.add(new Rect(7.9, 8, 5, 8)); // right
        if (door > 0) { // top, with a door in the middle
            walls.add(new Rect(5, 6.5 - door / 2, 7.9, 8));
            walls.add(new Rect(6.5 + door / 2, 8, 7.9, 8));
        } else {
            walls.add(new Rect(5, 8, 7.9, 8));
        }
        return new Scenario("boxed", "", new Area(0, 10, 0, 10), 0.5, Noise.defaults(), new Point(0.25, 0.25), 0,
                List.of(new Region("goal", new Rect(6, 7, 6, 7), 10)), walls, true, 0.9, Exploration.defaults());
    }

    @Test
    void aWalledOffGoalIsFoundAndADoorOpensIt() {
        Reachability closed = Reachability.of(boxedGoal(0));
        assertTrue(closed.startFree());
        assertFalse(closed.connected());
        assertFalse(closed.reachable(6.5, 6.5));
        assertTrue(closed.reachable(2, 2));
        assertEquals(0, closed.regionReachableCells(0));
        assertEquals(400, closed.regionCells(0), "a 1 m x 1 m goal holds 20 x 20 cells of 5 cm");
        assertEquals(400, closed.regionFreeCells(0));
        List<String> v = closed.violations();
        assertTrue(v.stream().anyMatch(m -> m.startsWith("regions[0] (goal)")), v.toString());
        assertTrue(v.stream().anyMatch(m -> m.contains("not reachable from the start")), v.toString());
        // the inside of the box: 2.8 m x 2.8 m of free cells nobody reaches
        int inside = 56 * 56;
        assertEquals(closed.freeCells() - inside, closed.reachableCells());

        Reachability open = Reachability.of(boxedGoal(0.8));
        assertTrue(open.connected(), open.violations().toString());
        assertTrue(open.violations().isEmpty(), open.violations().toString());
        assertTrue(open.reachable(6.5, 6.5));
        assertEquals(400, open.regionReachableCells(0));
    }

    @Test
    void aDoorNarrowerThanAStepLetsTheRobotThroughAndAFullWallCutsTheArea() {
        assertTrue(Reachability.of(boxedGoal(0.3)).connected());
        // a wall across the whole area cuts the free space in two
        Scenario cut = new Scenario("cut", "", new Area(0, 10, 0, 10), 0.5, Noise.defaults(), new Point(0.25, 0.25),
                0, List.of(new Region("goal", new Rect(4, 6, 8, 9), 1)), List.of(new Rect(0, 10, 5, 5.1)), true, 0.9,
                Exploration.defaults());
        Reachability r = Reachability.of(cut);
        assertFalse(r.connected());
        assertFalse(r.reachable(5, 8.5));
        assertTrue(r.violations().stream().anyMatch(m -> m.startsWith("regions[0]")));
    }

    @Test
    void aWallThinnerThanACellStillBlocks() {
        // a 1 cm wall covers no cell centre: every cell is free, but no move may cross it
        Scenario thin = new Scenario("thin", "", new Area(0, 10, 0, 10), 0.5, Noise.defaults(), new Point(0.25, 0.25),
                0, List.of(new Region("goal", new Rect(4, 6, 8, 9), 1)), List.of(new Rect(0, 10, 5.01, 5.02)), true,
                0.9, Exploration.defaults());
        Reachability r = Reachability.of(thin);
        assertEquals(r.cells(), r.freeCells());
        assertFalse(r.reachable(5, 8.5));
        assertFalse(r.connected());
    }

    @Test
    void aGoalUnderAnObstacleOrHiddenUnderAnEarlierRegionIsReported() {
        Scenario s = new Scenario("hidden", "", new Area(0, 10, 0, 10), 0.5, Noise.defaults(), new Point(0.25, 0.25),
                0, List.of(new Region("big", new Rect(2, 6, 2, 6), 1), new Region("inner", new Rect(3, 4, 3, 4), 5),
                        new Region("buried", new Rect(8, 9, 8, 9), 5)),
                List.of(new Rect(7.5, 9.5, 7.5, 9.5)), true, 0.9, Exploration.defaults());
        List<String> v = Reachability.of(s).violations();
        assertEquals(List.of("regions[1] (inner) decides the reward of no free cell that is reachable from the start",
                "regions[2] (buried) decides the reward of no free cell that is reachable from the start"), v);
    }

    @Test
    void noGoalAndABlockedStartAreReported() {
        Scenario pitsOnly = new Scenario("pits", "", new Area(0, 10, 0, 10), 0.5, Noise.defaults(),
                new Point(0.25, 0.25), 0, List.of(new Region("pit", new Rect(2, 3, 2, 3), -1)), List.of(), true, 0.9,
                Exploration.defaults());
        assertEquals(List.of("no region has a positive reward (no goal)"), Reachability.of(pitsOnly).violations());
        // the start is free, but the centre of its 5 cm cell lies in an obstacle 1 cm away
        Scenario nearWall = new Scenario("near", "", new Area(0, 10, 0, 10), 0.5, Noise.defaults(),
                new Point(0.01, 0.01), 0, List.of(new Region("goal", new Rect(2, 3, 2, 3), 1)),
                List.of(new Rect(0.02, 1, 0, 1)), true, 0.9, Exploration.defaults());
        Reachability r = Reachability.of(nearWall);
        assertFalse(r.startFree());
        assertEquals(1, r.violations().size());
        assertTrue(r.violations().get(0).startsWith("start (0.01, 0.01)"));
    }

    @Test
    void theLatticeShortcutGivesTheMovesOfTheGeometricTest() {
        List<Scenario> worlds = new ArrayList<>(GeneratedFixtures.worlds(WorldFamily.walls(), 6));
        worlds.add(Scenarios.load("u-trap"));
        worlds.add(boxedGoal(0));
        for (Scenario w : worlds) {
            Reachability fast = Reachability.of(w);
            Reachability slow = Reachability.geometric(w, w.step() / 10);
            int shortcut = 0;
            for (int c = 0; c < fast.cells(); c++) {
                assertArrayEquals(slow.successors(c), fast.successors(c), w.name() + " cell " + c);
                shortcut += fast.successors(c).length == 36 ? 1 : 0;
            }
            assertTrue(shortcut > fast.cells() / 4, w.name() + ": most cells have all 36 moves");
            assertEquals(slow.reachableCells(), fast.reachableCells(), w.name());
            assertEquals(slow.returningCells(), fast.returningCells(), w.name());
        }
    }

    @Test
    void everyBundledScenarioIsFit() {
        for (String name : Scenarios.bundledNames()) {
            Reachability r = Reachability.of(Scenarios.load(name));
            assertEquals(List.of(), r.violations(), name);
            assertTrue(r.connected(), name);
        }
    }
}
