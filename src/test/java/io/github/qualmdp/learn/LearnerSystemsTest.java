package io.github.qualmdp.learn;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.motion.MotionPrior;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.TestPendulum;
import io.github.qualmdp.sim.World;

import org.junit.jupiter.api.Test;

/** Learning from logs of systems other than the robot world. */
class LearnerSystemsTest {
    private static final TransitionDataset PENDULUM = Explorer.explore(new TestPendulum(), 4000, 100, 2, null);

    @Test
    void theMotionPriorIsDroppedWhereTheLogShowsItDoesNotHoldAndKeptWhereItDoes() {
        LearnOptions o = LearnOptions.defaults(0.99).withMotion(MotionPrior.defaults());
        LearnedModel pend = Learner.grid(PENDULUM, PENDULUM, new double[] {2 * Math.PI / 10, 1.6}, o,
                Stages.NONE);
        assertNotNull(pend.motionCheck());
        assertFalse(pend.motionCheck().holds(), pend.motionCheck().summary());
        assertNull(pend.options().motion(), "the model records that it was learned without the prior");

        Scenario s = Scenarios.load("one-goal");
        TransitionDataset robot = Explorer.explore(new World(s), 3000, s.exploration().episodeLength(), 2, null);
        LearnedModel r = Learner.grid(robot, 0.5, o.withDomain(io.github.qualmdp.qtree.Box.domain(
                new double[] {0, 0}, new double[] {10, 10})));
        assertTrue(r.motionCheck().holds(), r.motionCheck().summary());
        assertEquals(MotionPrior.defaults(), r.options().motion());
        assertNull(Learner.grid(robot, 0.5, LearnOptions.defaults(0.9)).motionCheck(), "no prior asked, no test");
    }

    @Test
    void aGridHasACellSizeOfItsOwnOnEveryVariable() {
        LearnOptions o = LearnOptions.defaults(0.99).withDomain(io.github.qualmdp.qtree.Box.domain(
                new double[] {-Math.PI, -8}, new double[] {Math.PI, 8}));
        LearnedModel g = Learner.grid(PENDULUM, PENDULUM, new double[] {2 * Math.PI / 5, 16.0 / 4}, o, Stages.NONE);
        // cuts sit at the multiples of each size: theta's at k·2π/5 for k = -2..2 (6 cells), theta_dot's at -4, 0, 4
        assertEquals(24, g.qStates(), "6 cells of theta times 4 of theta_dot");
        assertThrows(IllegalArgumentException.class,
                () -> Learner.grid(PENDULUM, PENDULUM, new double[] {1}, o, Stages.NONE));
    }

    @Test
    void aConstantRewardIsRefused() {
        TransitionDataset.Builder b = new TransitionDataset.Builder(PENDULUM.schema(), 50);
        for (int i = 0; i < 50; i++) {
            b.add(new double[] {0.01 * i, 0.1}, i % 3, new double[] {0.01 * i + 0.005, 0.1}, -1);
        }
        TransitionDataset flat = b.build();
        InvalidInputException e = assertThrows(InvalidInputException.class,
                () -> Learner.qualitative(flat, LearnOptions.defaults(0.99)));
        assertTrue(e.getMessage().contains("the reward is constant over the log")
                && e.getMessage().contains("every policy has the same value"), e.getMessage());
        assertThrows(InvalidInputException.class, () -> Learner.grid(flat, 0.5, LearnOptions.defaults(0.99)));
    }
}
