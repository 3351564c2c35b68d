package io.github.qualmdp.sim.control;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

class MountainCarTest {
    private static final int LEFT = 0;
    private static final int NONE = 1;
    private static final int RIGHT = 2;
    /** Steps within which pushing with the velocity reaches the goal from any start tried. */
    private static final int PUMP_STEPS = 300;

    @Test
    void terminalAtAndPastTheGoalOnlyAndNeverAtAStart() {
        for (long seed = 1; seed <= 20; seed++) {
            MountainCar car = MountainCar.of(seed);
            double goal = car.constants().goal();
            assertTrue(car.hasTerminalStates());
            assertTrue(car.terminal(new double[] {goal, 0}));
            assertTrue(car.terminal(new double[] {MountainCar.MAX_POSITION, -0.01}));
            assertFalse(car.terminal(new double[] {Math.nextDown(goal), 0.05}));
            assertFalse(car.terminal(new double[] {-0.5, 0}));
            SplittableRandom rng = new SplittableRandom(seed);
            double[] s = new double[2];
            for (int i = 0; i < 200; i++) {
                car.start(rng, s);
                assertFalse(car.terminal(s), "start " + s[0]);
            }
        }
    }

    @Test
    void theGoalIsAbsorbingWithoutRewardAndEveryOtherStepCostsOne() {
        MountainCar car = MountainCar.of(5);
        double[] goal = {car.constants().goal() + 0.01, 0.02};
        double[] next = new double[2];
        assertEquals(0, car.step(goal, RIGHT, new SplittableRandom(1), next));
        assertArrayEquals(goal, next);
        assertEquals(-1, car.step(new double[] {-0.5, 0}, NONE, new SplittableRandom(1), next));
    }

    @Test
    void pushingWithTheVelocityReachesTheGoalForEverySeed() {
        for (long seed = 1; seed <= 20; seed++) {
            MountainCar car = MountainCar.of(seed);
            SplittableRandom rng = new SplittableRandom(seed);
            double[][] starts = {{-0.5, 0}, {-0.52, 0}, {-1.2, 0}, {-0.3, 0}};
            for (double[] start : starts) {
                double[] s = start.clone();
                double[] next = new double[2];
                int steps = 0;
                while (!car.terminal(s) && steps < PUMP_STEPS) {
                    car.step(s, s[1] >= 0 ? RIGHT : LEFT, rng, next);
                    s = next.clone();
                    steps++;
                }
                assertTrue(car.terminal(s), "seed " + seed + " from " + start[0] + ": at " + s[0]
                        + " after " + steps + " steps; " + car.parameters());
                assertTrue(steps < car.episodeLength());
            }
        }
    }

    @Test
    void withoutPumpingTheCarCannotClimbOutOfTheValley() {
        for (long seed = 1; seed <= 20; seed++) {
            MountainCar car = MountainCar.of(seed);
            SplittableRandom rng = new SplittableRandom(seed);
            double[] s = {-0.52, 0};
            double[] next = new double[2];
            for (int i = 0; i < 1000; i++) {
                car.step(s, RIGHT, rng, next);
                s = next.clone();
                assertFalse(car.terminal(s), "seed " + seed + " drove straight up");
            }
        }
    }

    @Test
    void theLeftWallStopsTheCar() {
        MountainCar car = new MountainCar(0, new MountainCar.Constants(0.001, 0.0025, 0.07, 0.5, 0));
        double[] next = new double[2];
        car.step(new double[] {-1.19, -0.05}, LEFT, new SplittableRandom(1), next);
        assertArrayEquals(new double[] {MountainCar.MIN_POSITION, 0}, next);
        car.step(new double[] {-1.0, 0.01}, NONE, new SplittableRandom(1), next);
        double v = 0.01 - 0.0025 * Math.cos(-3.0);
        assertArrayEquals(new double[] {-1.0 + v, v}, next, 1e-15);
    }
}
