package io.github.qualmdp.sim.control;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

class DoubleIntegratorTest {
    private static final int PUSH_LEFT = 0;
    private static final int NONE = 1;
    private static final int PUSH_RIGHT = 2;

    private static DoubleIntegrator puck(double mass, double left, double right, double friction, double dt) {
        return new DoubleIntegrator(0, new DoubleIntegrator.Constants(1000, mass, left, right, friction, dt, 10,
                1.0, 0.5, 0.01, 0));
    }

    @Test
    void aConstantBrakeStopsThePuckAfterVSquaredOverTwoA() {
        double[][] cases = {{2.0, 1.0, 0.5, 0.05}, {1.3, 2.0, 1.5, 0.08}, {3.0, 0.5, 0.4, 0.1}};
        for (double[] k : cases) {
            double v0 = k[0];
            double mass = k[1];
            double a = k[2] / mass;
            double dt = k[3];
            DoubleIntegrator p = puck(mass, k[2], 1, 0, dt);
            double[] s = {0, v0};
            double[] next = new double[2];
            SplittableRandom rng = new SplittableRandom(1);
            int steps = 0;
            double furthest = 0;
            while (s[1] > 0) {
                p.step(s, PUSH_LEFT, rng, next);
                s = next.clone();
                furthest = Math.max(furthest, s[0]);
                steps++;
            }
            assertEquals(v0 * v0 / (2 * a), furthest, v0 * dt, "v0 " + v0 + ", a " + a);
            assertEquals(v0 / (a * dt), steps, 1.0);
        }
    }

    @Test
    void frictionDecaysTheVelocityExponentially() {
        double mass = 1.5;
        double friction = 0.4;
        double dt = 0.07;
        DoubleIntegrator p = puck(mass, 1, 1, friction, dt);
        double[] s = {0, 1.2};
        double[] next = new double[2];
        SplittableRandom rng = new SplittableRandom(1);
        for (int i = 1; i <= 100; i++) {
            p.step(s, NONE, rng, next);
            s = next.clone();
            double t = i * dt;
            double k = friction / mass;
            assertEquals(1.2 * Math.exp(-k * t), s[1], 1e-12);
            assertEquals(1.2 * (1 - Math.exp(-k * t)) / k, s[0], 1e-12);
        }
        // pushing, the speed tends to F / c
        for (int i = 0; i < 1500; i++) {
            p.step(s, PUSH_RIGHT, rng, next);
            s = next.clone();
        }
        assertEquals(1 / friction, s[1], 1e-9);
    }

    @Test
    void theWallsStopThePuck() {
        DoubleIntegrator p = new DoubleIntegrator(0, new DoubleIntegrator.Constants(1, 1, 1, 1, 0.3, 0.1, 3, 0, 0.5,
                0.01, 0));
        double[] next = new double[2];
        p.step(new double[] {0.99, 1.0}, PUSH_RIGHT, new SplittableRandom(1), next);
        assertArrayEquals(new double[] {1, 0}, next);
        p.step(new double[] {-0.99, -1.0}, NONE, new SplittableRandom(1), next);
        assertArrayEquals(new double[] {-1, 0}, next);
    }

    @Test
    void rewardIsTheDistanceToTheTargetTheSpeedAndTheForceOfTheStateLeft() {
        DoubleIntegrator p = puck(1, 0.5, 0.8, 0, 0.05);
        double[] next = new double[2];
        double r = p.step(new double[] {3, -2}, PUSH_RIGHT, new SplittableRandom(1), next);
        assertEquals(-(4 + 0.5 * 4 + 0.01 * 0.64), r, 1e-12);
    }

    @Test
    void theDrawnSpeedLimitIsAboveWhatThePuckReaches() {
        for (long seed = 1; seed <= 20; seed++) {
            DoubleIntegrator p = DoubleIntegrator.of(seed);
            DoubleIntegrator.Constants c = p.constants();
            DoubleIntegrator calm = new DoubleIntegrator(seed, new DoubleIntegrator.Constants(c.halfLength(),
                    c.mass(), c.pushLeft(), c.pushRight(), c.friction(), c.dt(), c.maxSpeed(), c.target(),
                    c.wVelocity(), c.wForce(), 0));
            int action = c.pushRight() >= c.pushLeft() ? PUSH_RIGHT : PUSH_LEFT;
            double[] s = {action == PUSH_RIGHT ? -c.halfLength() : c.halfLength(), 0};
            double[] next = new double[2];
            double fastest = 0;
            for (int i = 0; i < 20_000 && Math.abs(s[0]) <= c.halfLength(); i++) {
                calm.step(s, action, new SplittableRandom(1), next);
                s = next.clone();
                fastest = Math.max(fastest, Math.abs(s[1]));
            }
            assertTrue(fastest < c.maxSpeed() / 1.2, "seed " + seed + ": " + fastest + " vs " + c.maxSpeed());
        }
    }
}
