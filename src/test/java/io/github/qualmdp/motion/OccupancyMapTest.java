package io.github.qualmdp.motion;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.scenario.Area;
import io.github.qualmdp.scenario.Exploration;
import io.github.qualmdp.scenario.Noise;
import io.github.qualmdp.scenario.Point;
import io.github.qualmdp.scenario.Rect;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Shape;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

/**
 * The occupancy map on a hand-made log whose cells are known (a 20 x 20 grid of 0.1 m, holes of
 * chosen sizes) and on a simulated world with a thin wall, against the world's own geometry.
 */
class OccupancyMapTest {
    static final Box WORLD = Box.domain(new double[] {0, 0}, new double[] {10, 10});
    /** A wall 0.2 m thin from y = 2 to y = 8 at x = 5. */
    static final Rect WALL = new Rect(4.9, 5.1, 2, 8);

    static Scenario scenario(List<Shape> obstacles) {
        return new Scenario("test", "", new Area(0, 10, 0, 10), 0.5, new Noise(0.1, 0.05), new Point(0.01, 0.01), 0,
                List.of(), obstacles, false, 0.9, Exploration.defaults());
    }

    static TransitionDataset explore(List<Shape> obstacles, int n) {
        return Explorer.explore(new World(scenario(obstacles)), n, 40, 1L, null);
    }

    static OccupancyMap map(TransitionDataset d, double visitsPerCell) {
        double[][] t = {d.columnT(0), d.columnT(1)};
        double[][] t1 = {d.columnT1(0), d.columnT1(1)};
        return OccupancyMap.of(WORLD, t, t1, d.actions(), visitsPerCell, MotionPrior.defaults().cellSteps());
    }

    static boolean moved(TransitionDataset d, int r) {
        return d.valueT(0, r) != d.valueT1(0, r) || d.valueT(1, r) != d.valueT1(1, r);
    }

    @Test
    void aThinWallBlocksMovesAcrossItAndTheOpenSpaceAndTheLogsMovesStayFree() {
        TransitionDataset d = explore(List.of(WALL), 20_000);
        OccupancyMap plain = map(d, 3);
        assertTrue(plain.cell() < WALL.xMax() - WALL.xMin(), "cells finer than the wall: " + plain.cell());
        for (OccupancyMap m : List.of(plain, plain.withReach(0.8))) {
            int blocked = 0;
            for (int r = 0; r < d.size(); r++) {
                double[] a = {d.valueT(0, r), d.valueT(1, r)};
                double[] b = {d.valueT1(0, r), d.valueT1(1, r)};
                assertTrue(m.isFree(a) && m.isFree(b), "a position of row " + r + " is in an obstacle cell");
                if (moved(d, r)) {
                    assertTrue(m.pathFree(a, b), "row " + r + "'s move travelled a blocked path");
                } else {
                    blocked++;
                }
            }
            assertTrue(blocked > 100, "the wall blocks moves: " + blocked);
            for (double y = 2.5; y <= 7.5; y += 0.5) {
                assertFalse(m.isFree(new double[] {5, y}), "inside the wall at y = " + y);
                assertFalse(m.pathFree(new double[] {4.6, y}, new double[] {5.4, y}), "right across at y = " + y);
                assertFalse(m.pathFree(new double[] {5.4, y}, new double[] {4.6, y}), "left across at y = " + y);
                assertTrue(m.pathFree(new double[] {1.7, y}, new double[] {2.3, y}), "open, left side, y = " + y);
                assertTrue(m.pathFree(new double[] {7.7, y}, new double[] {8.3, y}), "open, right side, y = " + y);
            }
            // past the wall's ends
            assertTrue(m.pathFree(new double[] {4.6, 9}, new double[] {5.4, 9}));
            assertTrue(m.pathFree(new double[] {4.6, 1}, new double[] {5.4, 1}));
        }
        // the obstacle is the wall (1.2 m² of 100 m²), not the cells chance left empty in the open
        double obstacle = (1 - plain.freeFraction()) * 100;
        double wallArea = (WALL.xMax() - WALL.xMin()) * (WALL.yMax() - WALL.yMin());
        assertTrue(obstacle > 0.4 * wallArea && obstacle < 1.6 * wallArea, "obstacle area " + obstacle);
    }

    /**
     * From 5,000 transitions, 3 visits a cell make cells wider than a 0.1 m wall: the paths beside
     * the wall visit its cells and moves cross it. Cells bounded to a sixth of a step keep it shut.
     */
    @Test
    void cellsNoWiderThanASixthOfAStepKeepAThinWallShutFromFewTransitions() {
        Rect thin = new Rect(4.95, 5.05, 2, 8);
        TransitionDataset d = explore(List.of(thin), 5_000);
        double[][] t = {d.columnT(0), d.columnT(1)};
        double[][] t1 = {d.columnT1(0), d.columnT1(1)};
        OccupancyMap wide = OccupancyMap.of(WORLD, t, t1, d.actions(), 3, Double.POSITIVE_INFINITY);
        OccupancyMap bounded = OccupancyMap.of(WORLD, t, t1, d.actions(), 3, 1.0 / 6);
        assertTrue(wide.cell() > thin.xMax() - thin.xMin(), "3 visits a cell: " + wide.cell());
        assertTrue(bounded.cell() <= 0.5 / 6 + 0.01, "a sixth of a step: " + bounded.cell());
        int lines = 0;
        int shutWide = 0;
        int shutBounded = 0;
        for (double y = 2.3; y <= 7.7; y += 0.05) {
            lines++;
            double[] a = {4.6, y};
            double[] b = {5.4, y};
            shutWide += wide.pathFree(a, b) ? 0 : 1;
            shutBounded += bounded.pathFree(a, b) ? 0 : 1;
        }
        assertTrue(shutBounded >= 0.95 * lines, "bounded cells: " + shutBounded + " of " + lines + " lines shut");
        assertTrue(shutWide < shutBounded, "3 visits a cell: " + shutWide + " of " + lines + " lines shut");
    }

    @Test
    void inTheOpenNothingIsAnObstacle() {
        TransitionDataset d = explore(List.of(), 5_000);
        for (int r = 0; r < d.size(); r++) {
            if (!moved(d, r)) { // only a move clipped in a corner stays put
                double x = d.valueT(0, r);
                double y = d.valueT(1, r);
                assertTrue((x == 0 || x == 10) && (y == 0 || y == 10), "row " + r + " stays put away from the corners");
            }
        }
        // about exp(-3) of the cells are empty by chance, but no blocked move runs into them
        OccupancyMap m = map(d, 3);
        assertEquals(1.0, m.freeFraction());
        assertTrue(m.pathFree(new double[] {0, 0}, new double[] {10, 10}));
    }

    /** Cell (i, j) of the hand-made grid: column i along x, row j along y. */
    static double[] centre(int i, int j) {
        return new double[] {(i + 0.5) * 0.1, (j + 0.5) * 0.1};
    }

    /**
     * A 2 m x 2 m domain whose cells are 0.1 m (the visits per cell chosen for it): every cell is
     * visited by moves right and left between the centres of neighbouring cells, a step of one
     * cell, except three holes in rows of their own: A ({@code MIN_OBSTACLE_CELLS - 1} cells) and B
     * ({@code MIN_OBSTACLE_CELLS}) each with a blocked move into it, C ({@code MIN_OBSTACLE_CELLS})
     * with none. Only B is an obstacle, and of B only the cells within a step of where the blocked
     * move met it: its first two.
     */
    @Test
    void onlyLargeEnoughUnvisitedRegionsThatBlockedMovesRunIntoAreObstaclesWithinAStep() {
        int n = 20;
        int min = OccupancyMap.MIN_OBSTACLE_CELLS;
        assertTrue(min >= 2 && min <= 12, "the holes below fit in a row of 20 cells");
        boolean[][] hole = new boolean[n][n];
        boolean[][] obstacle = new boolean[n][n];
        for (int c = 0; c < min - 1; c++) {
            hole[5][8 + c] = true; // A: row 5
        }
        for (int c = 0; c < min; c++) {
            hole[14][6 + c] = true; // B: row 14
            obstacle[14][6 + c] = c < 2;
            hole[2][3 + c] = true; // C: row 2
        }
        List<double[]> from = new ArrayList<>();
        List<double[]> to = new ArrayList<>();
        List<Integer> act = new ArrayList<>();
        for (int j = 0; j < n; j++) {
            for (int i = 0; i + 1 < n; i++) {
                if (!hole[j][i] && !hole[j][i + 1]) {
                    from.add(centre(i, j));
                    to.add(centre(i + 1, j));
                    act.add(World.RIGHT);
                    from.add(centre(i + 1, j));
                    to.add(centre(i, j));
                    act.add(World.LEFT);
                }
            }
        }
        double length = 0;
        for (int r = 0; r < from.size(); r++) {
            length += Math.hypot(to.get(r)[0] - from.get(r)[0], to.get(r)[1] - from.get(r)[1]);
        }
        // blocked moves right from the cell just left of A and of B
        for (double[] p : List.of(centre(7, 5), centre(5, 14))) {
            from.add(p);
            to.add(p.clone());
            act.add(World.RIGHT);
        }
        int rows = from.size();
        double[][] t = new double[2][rows];
        double[][] t1 = new double[2][rows];
        int[] action = new int[rows];
        for (int r = 0; r < rows; r++) {
            for (int v = 0; v < 2; v++) {
                t[v][r] = from.get(r)[v];
                t1[v][r] = to.get(r)[v];
            }
            action[r] = act.get(r);
        }
        Box dom = Box.domain(new double[] {0, 0}, new double[] {2, 2});
        // a path of length L visits L / h cells of side h: h = 0.1 when visits per cell = 0.1 L / 4 m²
        OccupancyMap m = OccupancyMap.of(dom, t, t1, action, 0.1 * length / 4, Double.POSITIVE_INFINITY);
        assertEquals(0.1, m.cell(), 1e-12);
        for (int j = 0; j < n; j++) {
            for (int i = 0; i < n; i++) {
                assertEquals(!obstacle[j][i], m.isFree(centre(i, j)), "cell (" + i + ", " + j + ")");
            }
        }
        assertEquals(1 - 2.0 / (n * n), m.freeFraction(), 1e-12);
        assertFalse(m.pathFree(centre(5, 14), centre(6 + min, 14)), "across B");
        assertTrue(m.pathFree(centre(8, 14), centre(5 + min, 14)), "in B, past a step from where the move met it");
        assertTrue(m.pathFree(centre(7, 5), centre(8 + min, 5)), "across A");
        assertTrue(m.pathFree(centre(2, 2), centre(3 + min, 2)), "across C");
        assertTrue(m.pathFree(centre(5, 13), centre(6 + min, 13)), "along B, in the row below it");
    }

    /** {@link OccupancyMap#withReach}'s shortcut answers as the walk does, for segments up to the reach. */
    @Test
    void theReachShortcutAgreesWithTheWalk() {
        TransitionDataset d = explore(List.of(WALL), 10_000);
        OccupancyMap walk = map(d, 3);
        double reach = 0.7;
        OccupancyMap fast = walk.withReach(reach);
        SplittableRandom rng = new SplittableRandom(5);
        int blocked = 0;
        for (int i = 0; i < 20_000; i++) {
            // starts anywhere in the wall's band, so both near and far starts occur
            double[] a = {3 + 4 * rng.nextDouble(), 10 * rng.nextDouble()};
            double len = reach * rng.nextDouble();
            double ang = 2 * Math.PI * rng.nextDouble();
            double[] b = {a[0] + len * Math.cos(ang), a[1] + len * Math.sin(ang)};
            boolean free = walk.pathFree(a, b);
            assertEquals(free, fast.pathFree(a, b), "segment " + i);
            blocked += free ? 0 : 1;
        }
        assertTrue(blocked > 500, "some segments meet the wall: " + blocked);
    }

    @Test
    void rejectsBadArguments() {
        double[][] t = {{1}, {1}};
        double[][] t1 = {{2}, {1}};
        int[] a = {0};
        double none = Double.POSITIVE_INFINITY;
        assertThrows(IllegalArgumentException.class, () -> OccupancyMap.of(WORLD, new double[][] {{1}}, t1, a, 3, none));
        for (double v : new double[] {0, -1, Double.NaN, Double.POSITIVE_INFINITY}) {
            assertThrows(IllegalArgumentException.class, () -> OccupancyMap.of(WORLD, t, t1, a, v, none));
        }
        for (double c : new double[] {0, -1, Double.NaN}) {
            assertThrows(IllegalArgumentException.class, () -> OccupancyMap.of(WORLD, t, t1, a, 3, c));
        }
        OccupancyMap m = OccupancyMap.of(WORLD, t, t1, a, 3, none);
        for (double r : new double[] {-1, Double.NaN, Double.POSITIVE_INFINITY}) {
            assertThrows(IllegalArgumentException.class, () -> m.withReach(r));
        }
    }

    /**
     * A log that never moves along y (a rail, or a variable the log holds constant, up to a
     * jitter of 1e-9): the cells come from x alone. Before, the flat dimension shrank the volume
     * to 1e-11 and the cells to under a micrometre, and a 500-row log took 25 s to map.
     */
    @Test
    void aDimensionTheLogDoesNotSpanGetsOneCellAndNoSayInTheCellsSide() {
        SplittableRandom rnd = new SplittableRandom(4);
        int n = 500;
        double[][] t = new double[2][n];
        double[][] t1 = new double[2][n];
        int[] action = new int[n];
        for (int r = 0; r < n; r++) {
            action[r] = rnd.nextInt(2);
            t[0][r] = rnd.nextDouble() * 9 + 0.5;
            t1[0][r] = t[0][r] + (action[r] == 0 ? 0.5 : -0.5);
            t[1][r] = 3 + 1e-9 * rnd.nextDouble();
            t1[1][r] = 3 + 1e-9 * rnd.nextDouble();
        }
        Box rail = Box.domain(new double[] {0, 3}, new double[] {10, 3 + 1e-9});
        OccupancyMap m = OccupancyMap.of(rail, t, t1, action, 3, MotionPrior.defaults().cellSteps());
        // 500 rows over 10 m, 3 visits a cell: 6 cm, as the same log on x alone gives
        OccupancyMap line = OccupancyMap.of(Box.domain(new double[] {0}, new double[] {10}), new double[][] {t[0]},
                new double[][] {t1[0]}, action, 3, MotionPrior.defaults().cellSteps());
        assertEquals(line.cell(), m.cell(), 1e-12);
        assertEquals(0.06, m.cell(), 1e-9);
        assertTrue(m.isFree(new double[] {5, 3}), "the rail is free");
        assertTrue(m.pathFree(new double[] {2, 3}, new double[] {2.5, 3}));
        // a log without any extent still maps: one cell
        Box point = Box.domain(new double[] {1, 1}, new double[] {1, 1});
        double[][] still = {new double[] {1, 1}, new double[] {1, 1}};
        OccupancyMap p = OccupancyMap.of(point, still, still, new int[] {0, 1}, 3, MotionPrior.defaults().cellSteps());
        assertTrue(p.isFree(new double[] {1, 1}));
    }
}
