package io.github.qualmdp.sim.control;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

class PendulumTest {
    private static final int LEFT = 0;
    private static final int NONE = 1;
    private static final int RIGHT = 2;

    /** A pendulum without friction and noise. */
    private static Pendulum ideal(double m, double l, double g, double dt, double u) {
        return new Pendulum(0, new Pendulum.Constants(m, l, g, 0, dt, u, 0.1, 0.001, 0));
    }

    private static double energy(Pendulum.Constants c, double[] s) {
        return 0.5 * c.mass() * c.length() * c.length() * s[1] * s[1]
                + c.mass() * c.gravity() * c.length() * Math.cos(s[0]);
    }

    @Test
    void energyIsKeptWithoutFrictionNoiseAndTorque() {
        Pendulum p = ideal(1.2, 0.9, 9.81, 0.05, 3);
        double mgl = 1.2 * 9.81 * 0.9;
        double[] s = {2.0, 1.5};
        double e0 = energy(p.constants(), s);
        double[] next = new double[2];
        SplittableRandom rng = new SplittableRandom(1);
        double worst = 0;
        for (int i = 0; i < 1000; i++) {
            p.step(s, NONE, rng, next);
            s = next.clone();
            worst = Math.max(worst, Math.abs(energy(p.constants(), s) - e0));
        }
        assertTrue(worst < 1e-3 * mgl, "energy drifted by " + worst + " J of m g l = " + mgl);
    }

    @Test
    void smallSwingsAroundHangingHaveThePeriodOfTheFormula() {
        double[][] lg = {{1.0, 9.81}, {0.8, 10.5}, {1.2, 9.0}};
        for (double[] c : lg) {
            Pendulum p = ideal(1, c[0], c[1], 0.05, 0);
            double expected = 2 * Math.PI * Math.sqrt(c[0] / c[1]);
            double[] s = {Math.PI - 0.01, 0};
            double[] next = new double[2];
            SplittableRandom rng = new SplittableRandom(2);
            List<Double> upTurns = new ArrayList<>();
            for (int i = 0; i < 1000; i++) {
                p.step(s, NONE, rng, next);
                if (s[1] < 0 && next[1] >= 0) {
                    upTurns.add((i + s[1] / (s[1] - next[1])) * 0.05);
                }
                s = next.clone();
            }
            assertTrue(upTurns.size() >= 10, "swings seen: " + upTurns.size());
            double period = (upTurns.get(upTurns.size() - 1) - upTurns.get(0)) / (upTurns.size() - 1);
            assertEquals(expected, period, 0.01 * expected, "l = " + c[0] + ", g = " + c[1]);
        }
    }

    @Test
    void theMotorIsWeakerThanGravitySoFullTorqueFromHangingNeverReachesTheTop() {
        for (long seed = 1; seed <= 50; seed++) {
            Pendulum.Constants c = Pendulum.of(seed).constants();
            assertTrue(c.torque() < c.mass() * c.gravity() * c.length(), "seed " + seed);
            Pendulum p = new Pendulum(seed, new Pendulum.Constants(c.mass(), c.length(), c.gravity(), 0, c.dt(),
                    c.torque(), c.wThetaDot(), c.wTorque(), 0));
            double[] s = {-Math.PI, 0};
            double[] next = new double[2];
            SplittableRandom rng = new SplittableRandom(seed);
            for (int i = 0; i < 2000; i++) {
                p.step(s, RIGHT, rng, next);
                s = next.clone();
                assertTrue(Math.abs(s[0]) > Math.PI / 4, "seed " + seed + " reached theta " + s[0] + " at step " + i);
            }
        }
    }

    @Test
    void pumpingWithTheSpeedSwingsUpWithinAnEpisode() {
        for (long seed = 1; seed <= 20; seed++) {
            Pendulum p = Pendulum.of(seed);
            double[] s = {Math.PI - 0.05, 0};
            double[] next = new double[2];
            SplittableRandom rng = new SplittableRandom(seed);
            int steps = 0;
            while (Math.abs(s[0]) > 0.3 && steps < p.episodeLength()) {
                p.step(s, s[1] >= 0 ? RIGHT : LEFT, rng, next);
                s = next.clone();
                steps++;
            }
            assertTrue(Math.abs(s[0]) <= 0.3, "seed " + seed + " " + p.parameters() + " not up after " + steps);
        }
    }

    @Test
    void rewardPenalisesAngleSpeedAndTorqueOfTheStateLeft() {
        Pendulum p = ideal(1, 1, 9.81, 0.05, 2);
        double[] s = {0.5, -1.0};
        double[] next = new double[2];
        double r = p.step(s, LEFT, new SplittableRandom(3), next);
        assertEquals(-(0.25 + 0.1 * 1.0 + 0.001 * 4), r, 1e-12);
        assertEquals(-(0.25 + 0.1 * 1.0), p.step(s, NONE, new SplittableRandom(3), next), 1e-12);
    }
}
