package io.github.qualmdp.eval;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.World;

import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class OracleTest {
    static Scenario scenario;
    static World world;
    static Oracle oracle;
    static Oracle.Options options;

    @BeforeAll
    static void solve() {
        scenario = Scenarios.load("one-goal");
        world = new World(scenario);
        options = new Oracle.Options(0.1, 16, 7L);
        oracle = Oracle.solve(scenario, world, scenario.discount(), options);
    }

    @Test
    void theOracleHeadsForTheGoal() {
        // goal: x in [7.3, 9.1], y in [7.7, 9.4]
        double[] left = {4.0, 8.5, 1, 1};
        double[] below = {8.2, 3.0, 1, 1};
        double[] right = {9.8, 8.5, 2, 1};
        double[] above = {8.2, 9.8, 1, 2};
        assertEquals(World.RIGHT, oracle.act(left));
        assertEquals(World.UP, oracle.act(below));
        assertEquals(World.LEFT, oracle.act(right));
        assertEquals(World.DOWN, oracle.act(above));
        assertTrue(oracle.value(8.2, 8.5) > oracle.value(1, 1), "value is highest in the goal");
    }

    @Test
    void theOracleBeatsARandomWalkAndEvaluationIsRepeatable() {
        Evaluator ev = new Evaluator(world, scenario.discount(), new Evaluator.Options(200, 3));
        Returns jo = ev.evaluate(oracle);
        Returns jr = ev.evaluateRandom();
        assertTrue(jo.mean() > jr.mean() + 5 * (jo.standardError() + jr.standardError()),
                "oracle " + jo + " vs random " + jr);
        assertEquals(jo, ev.evaluate(oracle), "common random numbers: the same controller gets the same returns");
        assertEquals(jr, ev.evaluateRandom());
    }

    @Test
    void aCachedOracleIsTheSameOracle(@TempDir Path dir) {
        Path cache = dir.resolve("oracle.bin");
        Oracle first = OracleCache.solve(scenario, world, scenario.discount(), options, cache, true);
        assertTrue(Files.isRegularFile(cache));
        Oracle second = OracleCache.solve(scenario, world, scenario.discount(), options, cache, true);
        for (double x = 0.05; x < 10; x += 0.37) {
            for (double y = 0.05; y < 10; y += 0.41) {
                double[] s = {x, y, 1, 1};
                assertEquals(oracle.act(s), first.act(s));
                assertEquals(first.act(s), second.act(s));
                assertEquals(first.value(x, y), second.value(x, y), 0.0);
            }
        }
        Oracle other = OracleCache.solve(scenario, world, scenario.discount(), new Oracle.Options(0.2, 8, 7L), cache, true);
        assertEquals(50 * 50, other.states(), "a cache for other settings is not reused");
    }
}
