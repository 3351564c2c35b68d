package io.github.qualmdp.refine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.motion.MotionPrior;
import io.github.qualmdp.motion.OccupancyMap;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.QTree;
import io.github.qualmdp.scenario.Area;
import io.github.qualmdp.scenario.Exploration;
import io.github.qualmdp.scenario.Noise;
import io.github.qualmdp.scenario.Point;
import io.github.qualmdp.scenario.Rect;
import io.github.qualmdp.scenario.Region;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

import java.util.List;
import java.util.stream.IntStream;

import org.junit.jupiter.api.Test;

/**
 * {@link MapObstacle} on boxes chosen by hand in a world with one wall, {@code x} 4.9–5.1 from the
 * bottom edge up to {@code y} = 6: only a box that the wall crosses from side to side is split, in
 * the wall.
 */
class MapObstacleTest {
    private static final TransitionDataset DATA;
    private static final Samples SAMPLES;
    private static final MapObstacle CRITERION;
    private static final double CELL;

    static {
        Scenario s = new Scenario("wall", "", new Area(0, 10, 0, 10), 0.5, new Noise(0.1, 0.05), new Point(0.25, 0.25),
                0, List.of(new Region("goal", new Rect(8, 10, 8, 10), 10)), List.of(new Rect(4.9, 5.1, 0, 6)), true, 0.9,
                new Exploration(12_000, 40, 3));
        DATA = Explorer.explore(new World(s), 12_000, 40, 3L, x -> { });
        QTree root = QTree.uniformGrid(List.of("x", "y"), new double[] {0, 0}, new double[] {10, 10}, 10);
        SAMPLES = new Samples(DATA, root);
        MotionPrior mp = MotionPrior.defaults();
        OccupancyMap map = OccupancyMap.of(Box.domain(new double[] {0, 0}, new double[] {10, 10}), SAMPLES.t,
                SAMPLES.t1, SAMPLES.action, mp.visitsPerCell(), mp.cellSteps());
        CELL = map.cell();
        CRITERION = new MapObstacle(map);
    }

    private static Candidate split(double x0, double x1, double y0, double y1) {
        Box box = Box.domain(new double[] {x0, y0}, new double[] {x1, y1});
        int[] rows = IntStream.range(0, DATA.size())
                .filter(r -> SAMPLES.t[0][r] > x0 && SAMPLES.t[0][r] <= x1 && SAMPLES.t[1][r] > y0
                        && SAMPLES.t[1][r] <= y1)
                .toArray();
        return CRITERION.split(box, rows, SAMPLES);
    }

    @Test
    void aBoxThatTheWallCrossesFromSideToSideIsSplitInTheWall() {
        Candidate c = split(4, 6, 1, 5);
        assertNotNull(c);
        assertEquals(0, c.var());
        assertTrue(c.threshold() > 4.9 - CELL && c.threshold() < 5.1 + CELL, "in the wall: " + c);
        assertTrue(c.gain() > 0);
        // a narrow box too, as long as free space lies on both sides
        Candidate narrow = split(4.7, 5.3, 2, 2.6);
        assertNotNull(narrow);
        assertTrue(narrow.threshold() > 4.9 - CELL && narrow.threshold() < 5.1 + CELL, "in the wall: " + narrow);
    }

    @Test
    void aBoxAroundTheWallsEndOrAwayFromItIsNotSplit() {
        assertNull(split(4, 6, 4, 8), "free space joins both sides above the wall's end");
        assertNull(split(0, 4, 0, 10), "no obstacle in the box");
        assertNull(split(4.9, 5.1, 1, 5), "the box is the wall: no free space on either side");
    }
}
