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

    /** A walk on [0, 10] by ±1 a step, −1 a step, the goal x ≥ 9 terminal: the log of every episode ends there. */
    private static TransitionDataset goalWalk(int rows) {
        io.github.qualmdp.data.TransitionSchema schema = new io.github.qualmdp.data.TransitionSchema(
                java.util.List.of(io.github.qualmdp.data.StateVariable.numeric("x")), java.util.List.of("left", "right"));
        TransitionDataset.Builder b = new TransitionDataset.Builder(schema, rows);
        java.util.SplittableRandom rng = new java.util.SplittableRandom(4);
        double x = 9 * rng.nextDouble();
        for (int i = 0; i < rows; i++) {
            int a = rng.nextInt(2);
            double next = Math.max(0, Math.min(10, x + (a == 0 ? -1 : 1) + 0.2 * (rng.nextDouble() - 0.5)));
            boolean end = next >= 9;
            b.add(new double[] {x}, a, new double[] {next}, -1, end);
            x = end ? 9 * rng.nextDouble() : next;
        }
        return b.build();
    }

    @Test
    void aTerminalStateIsAbsorbingWithNoRewardAfterItAndTheConstantRewardIsThenAccepted() {
        TransitionDataset walk = goalWalk(4000);
        assertTrue(walk.hasTerminals());
        LearnOptions o = LearnOptions.defaults(0.9).withDomain(io.github.qualmdp.qtree.Box.domain(
                new double[] {0}, new double[] {10}));
        LearnedModel q = Learner.qualitative(walk, o);
        // the reward tree learns the goal from the ending states, taken as samples of reward 0
        int goal = q.abstraction().qtree().lookup(new double[] {9.5});
        assertEquals(0, q.mdp().reward(goal), 1e-12, "no reward after a terminal state");
        for (int a = 0; a < 2; a++) {
            io.github.qualmdp.bn.Cpt cpt = q.dbns().get(a).dbn().cptOf(0);
            assertEquals(1, cpt.p(goal, goal), 1e-12, "absorbing under " + a);
        }
        LearnedModel g = Learner.grid(walk, walk, new double[] {0.5}, o, Stages.NONE);
        for (double x = 0.25; x < 8.5; x += 0.5) {
            assertEquals(1, g.act(new double[] {x}), "right, towards the goal, at " + x);
        }
        assertEquals(0, g.mdp().reward(g.abstraction().qtree().lookup(new double[] {9.75})), 1e-12);
    }
}
