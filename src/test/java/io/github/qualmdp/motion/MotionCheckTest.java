package io.github.qualmdp.motion;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.TestPendulum;
import io.github.qualmdp.sim.World;

import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

class MotionCheckTest {
    @ParameterizedTest
    @ValueSource(strings = {"one-goal", "walls-with-gaps", "u-trap", "mixed"})
    void holdsOnRobotLogs(String name) {
        Scenario s = Scenarios.load(name);
        for (int n : new int[] {2000, 20000}) {
            TransitionDataset d = Explorer.explore(new World(s), n, s.exploration().episodeLength(), 3, null);
            MotionCheck c = MotionCheck.test(d, List.of("x", "y"));
            assertTrue(c.holds(), name + " " + n + ": " + c.summary());
            assertTrue(c.effect() < 0.1, c.summary());
        }
    }

    @Test
    void failsOnAPendulumLog() {
        TransitionDataset d = Explorer.explore(new TestPendulum(), 5000, 100, 1, null);
        MotionCheck c = MotionCheck.test(d, List.of("theta", "theta_dot"));
        assertFalse(c.holds(), c.summary());
        assertEquals("theta_dot", c.variable(), "gravity makes the velocity's change follow the angle");
        assertTrue(c.summary().startsWith("motion prior off"), c.summary());
    }

    @Test
    void theEffectIsTheShareOfRankVarianceTheGroupsExplainLessChance() {
        // two groups, perfectly separated: all of the rank variance, less chance (1/(n-1))
        double[] v = {1, 2, 3, 10, 11, 12};
        int[] g = {0, 0, 0, 1, 1, 1};
        double raw = (3 * 1.5 * 1.5 * 2) / 17.5; // mean rank 3.5; group means 2 and 5; total SS of 1..6 = 17.5
        double chance = 1.0 / 5;
        assertEquals((raw - chance) / (1 - chance), MotionCheck.effect(v, g, 2), 1e-12);
        // interleaved groups explain nothing beyond chance
        assertEquals(0, MotionCheck.effect(new double[] {1, 2, 3, 4, 5, 6}, new int[] {0, 1, 0, 1, 1, 0}, 2), 1e-12);
    }
}
