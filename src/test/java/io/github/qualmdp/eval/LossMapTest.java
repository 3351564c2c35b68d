package io.github.qualmdp.eval;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.World;

import java.util.Arrays;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

class LossMapTest {
    static Scenario oneGoal;
    static World world;
    static Oracle oracle;

    @BeforeAll
    static void solve() {
        oneGoal = Scenarios.load("one-goal");
        world = new World(oneGoal);
        oracle = Oracle.solve(oneGoal, world, oneGoal.discount(), new Oracle.Options(0.1, 16, 7L));
    }

    /** The oracle except left of x = 5, where it pushes into the area's left edge. */
    static int leftOfFiveGoesLeft(double[] state) {
        return state[0] < 5 ? World.LEFT : oracle.act(state);
    }

    @Test
    void aPolicyWrongOnlyLeftOfTheMiddleLosesThereAndNothingWhereItsPathsNeverGo() {
        // one-goal: its goal at x 7.3-9.1, y 7.7-9.4; the oracle keeps the robot in it
        LossMap m = LossMap.of(world, oneGoal.area(), oneGoal.discount(), oracle, LossMapTest::leftOfFiveGoesLeft,
                10, 10, 16, 3L);
        double left = 0;
        for (int i = 0; i < 5; i++) {
            for (int j = 0; j < 10; j++) {
                left += m.loss()[i][j] / 50;
            }
        }
        assertTrue(left > 0.5 * oracle.value(2.5, 8.5), "left half loses most of the oracle's value: " + left
                + " of " + oracle.value(2.5, 8.5));
        for (int i = 8; i < 10; i++) {
            for (int j = 8; j < 10; j++) {
                assertEquals(0.0, m.loss()[i][j], "cell " + i + "," + j + " in the goal: the same decisions on every path");
            }
        }
        // x along the first index: x 1-2, y 8-9 is left of the middle, x 8-9, y 1-2 right of it
        assertTrue(m.loss()[1][8] > 1, "x 1-2, y 8-9: " + m.loss()[1][8]);
        assertEquals(0.0, m.loss()[8][1], "x 8-9, y 1-2: the way up to the goal stays right of the middle");
        double mean = Arrays.stream(m.loss()).flatMapToDouble(Arrays::stream).average().orElseThrow();
        assertEquals(mean, m.mean(), 1e-12);
        assertTrue(m.max() >= left);
        assertEquals(m.loss()[2][3], m.at(2.5, 3.5));
        assertTrue(Double.isNaN(m.at(11, 3)), "outside the area");
    }

    @Test
    void theOracleLosesNothingAgainstItselfAndACellInsideAnObstacleHasNoStart() {
        Scenario u = Scenarios.load("u-trap");
        World w = new World(u);
        Oracle o = Oracle.solve(u, w, u.discount(), new Oracle.Options(0.1, 16, 7L));
        // 0.1 m cells: x 3.3-3.4 and 3.4-3.5 lie inside the U's left arm (x 3.3-3.5, y 2.5-7)
        LossMap m = LossMap.of(w, u.area(), u.discount(), o, o, 100, 100, 1, 5L);
        assertTrue(Double.isNaN(m.loss()[33][40]), "inside the arm");
        assertTrue(Double.isNaN(m.loss()[34][60]), "inside the arm");
        int free = 0;
        for (double[] col : m.loss()) {
            for (double v : col) {
                if (!Double.isNaN(v)) {
                    assertEquals(0.0, v, "common random numbers: the same controller, the same returns");
                    free++;
                }
            }
        }
        assertTrue(free > 9_000, free + " cells with a start");
    }

    @Test
    void theSameSeedGivesTheSameMapAndAnotherSeedAnotherOne() {
        LossMap a = LossMap.of(world, oneGoal.area(), oneGoal.discount(), oracle, LossMapTest::leftOfFiveGoesLeft,
                6, 4, 3, 11L);
        LossMap b = LossMap.of(world, oneGoal.area(), oneGoal.discount(), oracle, LossMapTest::leftOfFiveGoesLeft,
                6, 4, 3, 11L);
        LossMap c = LossMap.of(world, oneGoal.area(), oneGoal.discount(), oracle, LossMapTest::leftOfFiveGoesLeft,
                6, 4, 3, 12L);
        assertEquals(6, a.nx());
        assertEquals(4, a.ny());
        assertTrue(Arrays.deepEquals(a.loss(), b.loss()));
        assertFalse(Arrays.deepEquals(a.loss(), c.loss()));
        double[][] mine = a.loss();
        mine[0][0] = 1e9;
        assertTrue(Arrays.deepEquals(a.loss(), b.loss()), "the map keeps its own copy");
        assertThrows(IllegalArgumentException.class,
                () -> new LossMap(oneGoal.area(), new double[][] {{1, 2}, {3}}, 1), "ragged cells");
    }

    @Test
    void startsMustBeFreeAndSomeAndCellsAndEpisodesPositive() {
        Scenario u = Scenarios.load("u-trap");
        World w = new World(u);
        assertThrows(IllegalArgumentException.class,
                () -> Evaluator.atStarts(w, 0.9, new double[][] {{3.4, 4.0}}, 1L), "inside the U's arm");
        assertThrows(IllegalArgumentException.class, () -> Evaluator.atStarts(w, 0.9, new double[0][], 1L));
        assertThrows(IllegalArgumentException.class,
                () -> LossMap.of(world, oneGoal.area(), 0.9, oracle, oracle, 0, 3, 1, 1L));
        assertThrows(IllegalArgumentException.class,
                () -> LossMap.of(world, oneGoal.area(), 0.9, oracle, oracle, 3, 3, 0, 1L));
        Evaluator ev = Evaluator.atStarts(world, oneGoal.discount(), new double[][] {{1, 1}, {8, 8}}, 4L);
        assertEquals(2, ev.episodes());
        double[] r = ev.returns(oracle);
        assertEquals(Returns.of(r), ev.evaluate(oracle));
        assertTrue(r[1] > r[0], "a start in the goal returns more: " + Arrays.toString(r));
    }
}
