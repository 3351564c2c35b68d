package io.github.qualmdp.eval;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Test;

class WorldSummaryTest {
    private static final Returns J = new Returns(1, 0, 1);

    private static ModelScore model(String name, int states, double solve, double score) {
        return new ModelScore(name, states, states, 0, 0, solve, J, score);
    }

    private static ScenarioResult world(String name, long seed, double grid, double refined, int refinedStates,
                                        double refinedSolve) {
        return new ScenarioResult(name, seed, 100, 10, J, J, List.of(model("grid", 400, 0.08, grid),
                model("refined", refinedStates, refinedSolve, refined)));
    }

    @Test
    void summarizesPerWorldThenAcrossWorlds() {
        List<ScenarioResult> rs = new ArrayList<>();
        rs.add(world("w1", 1, 0.90, 0.95, 100, 0.01)); // +0.05, ratio 8
        rs.add(world("w2", 2, 0.90, 0.80, 100, 0.02)); // -0.10: below the grid by more than 0.05, ratio 4
        // w3 has two seeds: it counts once with its means (grid 0.9, refined 0.88, states 200, solve 0.01)
        rs.add(world("w3", 3, 0.80, 0.86, 150, 0.005));
        rs.add(world("w3", 4, 1.00, 0.90, 250, 0.015));
        rs.add(world("w4", 5, 0.95, 0.92, 100, 0.04)); // -0.03: not below by more than 0.05, ratio 2
        WorldSummary s = WorldSummary.of("test:1-4", rs);
        assertEquals(4, s.worlds());
        WorldSummary.Row grid = s.rows().get(0);
        WorldSummary.Row refined = s.rows().get(1);
        assertEquals("grid", grid.model());
        assertEquals(4, grid.worlds());
        assertEquals((0.9 + 0.9 + 0.9 + 0.95) / 4, grid.scoreMean(), 1e-12);
        assertEquals(Double.NaN, grid.gridDiffMean());
        assertEquals(Double.NaN, grid.statesOverGrid());
        double[] r = {0.95, 0.80, 0.88, 0.92};
        double mean = (0.95 + 0.80 + 0.88 + 0.92) / 4;
        assertEquals(mean, refined.scoreMean(), 1e-12);
        double ss = 0;
        for (double v : r) {
            ss += (v - mean) * (v - mean);
        }
        assertEquals(Math.sqrt(ss / 3 / 4), refined.scoreSe(), 1e-12);
        assertEquals((0.88 + 0.92) / 2, refined.scoreMedian(), 1e-12);
        assertEquals(0.80, refined.scoreMin(), 1e-12);
        assertEquals((0.05 - 0.10 - 0.02 - 0.03) / 4, refined.gridDiffMean(), 1e-12);
        assertEquals(0.25, refined.belowGridShare(), 1e-12);
        assertEquals((100 + 100 + 200 + 100) / 4.0, refined.states(), 1e-12);
        assertEquals(125.0 / 400, refined.statesOverGrid(), 1e-12);
        // ratios 8, 4, 8 (0.08 / 0.01), 2: median 6
        assertEquals(6, refined.solveRatioMedian(), 1e-9);
        String md = s.markdown();
        assertTrue(md.startsWith("### test:1-4 (4 worlds)\n"), md);
        assertTrue(md.contains("| refined | 0.888 ± 0.032 | 0.900 | 0.800 | −0.025 ± 0.031 | 25.0% | 125 | 0.313 | 6.0× |"), md);
        assertTrue(md.contains("| grid | 0.913 ± 0.012 | 0.900 | 0.900 | – | – | 400 | – | – |"), md);
        assertTrue(s.csvRows().startsWith("test:1-4,4,grid,"), s.csvRows());
        assertTrue(WorldSummary.of("a:1,2", rs).csvRows().startsWith("\"a:1,2\",4,grid,"), "a label with a comma is quoted");
    }
}
