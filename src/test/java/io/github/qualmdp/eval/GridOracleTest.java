package io.github.qualmdp.eval;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

class GridOracleTest {
    private static final double GAMMA = 0.9;

    /** The value of a start k deterministic steps from the goal: −(1 − γ^k)/(1 − γ). */
    private static double closedForm(int k) {
        return -(1 - Math.pow(GAMMA, k)) / (1 - GAMMA);
    }

    @Test
    void aLineWalksToItsGoalWithTheClosedFormValue() {
        LineWalk line = new LineWalk(false, 9, 10.5, 0);
        // cells of 0.5: a cell's samples all land in the cell one unit on, so the grid is exact
        GridOracle o = GridOracle.solve(line, new int[] {20}, GAMMA, GridOracle.Options.defaults());
        for (double x = 0.25; x < 9; x += 0.5) {
            assertEquals(1, o.act(new double[] {x}), "right at " + x);
            int k = (int) Math.ceil(9 - x);
            assertEquals(closedForm(k), o.value(new double[] {x}), 0.02 * k, "value at " + x);
        }
        assertEquals(0, o.value(new double[] {9.5}), 1e-12, "a terminal cell is absorbing, no reward after it");
    }

    @Test
    void aRingWrapsSoTheShortWayRoundIsTaken() {
        LineWalk ring = new LineWalk(true, 0, 1, 0);
        GridOracle o = GridOracle.solve(ring, new int[] {20}, GAMMA, GridOracle.Options.defaults());
        assertEquals(1, o.act(new double[] {8.25}), "right, across the wrap at 10, is 2 steps; left is 8");
        assertEquals(0, o.act(new double[] {2.25}), "left is 2 steps");
        assertEquals(closedForm(2), o.value(new double[] {8.25}), 0.05);
        assertEquals(o.act(new double[] {8.25}), o.act(new double[] {-1.75}), "a state is folded onto the ring");
    }

    @Test
    void theOracleBeatsTheRandomPolicyInTheSimulatorAndIsDeterministic() {
        LineWalk line = new LineWalk(false, 9, 10.5, 0.3);
        GridOracle a = GridOracle.solve(line, new int[] {100}, GAMMA, new GridOracle.Options(16, 3));
        GridOracle b = GridOracle.solve(line, new int[] {100}, GAMMA, new GridOracle.Options(16, 3));
        double[] va = new double[100];
        double[] vb = new double[100];
        for (int i = 0; i < 100; i++) {
            va[i] = a.value(new double[] {0.05 + 0.1 * i});
            vb[i] = b.value(new double[] {0.05 + 0.1 * i});
        }
        assertArrayEquals(va, vb, 0.0);
        Evaluator ev = new Evaluator(line, GAMMA, new Evaluator.Options(300, 5));
        Returns oracle = ev.evaluate(a);
        Returns random = ev.evaluateRandom();
        double expected = 0;
        for (int k = 1; k <= 9; k++) {
            expected += 0.1 * closedForm(k); // x in [9 - k, 10 - k): k steps; x in [9, 10): already there
        }
        assertEquals(expected, oracle.mean(), 0.3, "the noise-free optimum, within the noise's effect");
        assertEquals(true, oracle.mean() > random.mean() + 2, oracle.mean() + " vs random " + random.mean());
    }

    @Test
    void refusesCellsThatDoNotFitTheVariables() {
        LineWalk line = new LineWalk(false, 9, 10, 0);
        assertThrows(IllegalArgumentException.class,
                () -> GridOracle.solve(line, new int[] {10, 10}, GAMMA, GridOracle.Options.defaults()));
        assertThrows(IllegalArgumentException.class,
                () -> GridOracle.solve(line, new int[] {0}, GAMMA, GridOracle.Options.defaults()));
    }
}
