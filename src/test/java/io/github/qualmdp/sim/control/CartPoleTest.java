package io.github.qualmdp.sim.control;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

class CartPoleTest {
    private static final int LEFT = 0;
    private static final int RIGHT = 1;

    /** No force, friction or noise: both actions push with 0. */
    private static CartPole free(double cart, double pole, double half, double dt) {
        return new CartPole(0, new CartPole.Constants(cart, pole, half, 0, 0, 0, dt, 0, 0));
    }

    /** Total energy, from the cart's and the pole's velocities, not from the class's equations. */
    private static double energy(CartPole.Constants c, double[] s) {
        double m = c.poleMass();
        double l = c.halfLength();
        double vx = s[1] + l * s[3] * Math.cos(s[2]);
        double vy = -l * s[3] * Math.sin(s[2]);
        double pole = 0.5 * m * (vx * vx + vy * vy) + 0.5 * (m * l * l / 3) * s[3] * s[3];
        return 0.5 * c.cartMass() * s[1] * s[1] + pole + m * CartPole.GRAVITY * l * Math.cos(s[2]);
    }

    @Test
    void withoutForceFrictionAndNoiseEnergyAndMomentumAreKept() {
        CartPole cp = free(1.0, 0.1, 0.5, 0.02);
        CartPole.Constants c = cp.constants();
        double[] s = {0, 0.1, 0.3, -0.2};
        double e0 = energy(c, s);
        double p0 = momentum(c, s);
        double[] next = new double[4];
        SplittableRandom rng = new SplittableRandom(1);
        double scale = c.poleMass() * CartPole.GRAVITY * c.halfLength();
        boolean passedBottom = false;
        for (int i = 0; i < 1000; i++) {
            cp.step(s, i % 2 == 0 ? LEFT : RIGHT, rng, next);
            s = next.clone();
            passedBottom |= Math.abs(s[2]) > 3;
            assertEquals(e0, energy(c, s), 1e-3 * scale, "step " + i);
            assertEquals(p0, momentum(c, s), 1e-4, "step " + i);
        }
        assertTrue(passedBottom, "the pole swings through the bottom");
    }

    private static double momentum(CartPole.Constants c, double[] s) {
        return (c.cartMass() + c.poleMass()) * s[1] + c.poleMass() * c.halfLength() * s[3] * Math.cos(s[2]);
    }

    @Test
    void accelerationsSolveTheEulerLagrangeEquations() {
        CartPole cp = new CartPole(0, new CartPole.Constants(0.9, 0.15, 0.45, 11, 0.07, 0.0015, 0.03, 0, 0));
        CartPole.Constants c = cp.constants();
        SplittableRandom rng = new SplittableRandom(7);
        for (int i = 0; i < 100; i++) {
            double[] s = {rng.nextDouble(-2, 2), rng.nextDouble(-3, 3), rng.nextDouble(-Math.PI, Math.PI),
                    rng.nextDouble(-10, 10)};
            double f = rng.nextBoolean() ? 11 : -11;
            double[] d = cp.derivative(s, f);
            // mass matrix [[M + m, m l cos], [m l cos, 4/3 m l²]] times (ẍ, θ̈) = generalised forces
            double ml = c.poleMass() * c.halfLength();
            double a11 = c.cartMass() + c.poleMass();
            double a12 = ml * Math.cos(s[2]);
            double a22 = 4.0 / 3.0 * ml * c.halfLength();
            double b1 = f - c.cartFriction() * s[1] + ml * s[3] * s[3] * Math.sin(s[2]);
            double b2 = ml * CartPole.GRAVITY * Math.sin(s[2]) - c.poleFriction() * s[3];
            double det = a11 * a22 - a12 * a12;
            assertEquals(s[1], d[0]);
            assertEquals((b1 * a22 - a12 * b2) / det, d[1], 1e-9);
            assertEquals(s[3], d[2]);
            assertEquals((a11 * b2 - a12 * b1) / det, d[3], 1e-9);
        }
    }

    @Test
    void thePoleFallsFromASmallTiltAndTheCartRecoils() {
        CartPole cp = free(1.0, 0.1, 0.5, 0.02);
        double[] s = {0, 0, 0.05, 0};
        double[] next = new double[4];
        SplittableRandom rng = new SplittableRandom(1);
        int steps = 0;
        while (s[2] < Math.PI / 2) {
            cp.step(s, LEFT, rng, next);
            assertTrue(next[2] > s[2], "the tilt grows");
            s = next.clone();
            steps++;
        }
        assertTrue(steps * 0.02 < 2.0, "fell in " + steps + " steps");
        // no horizontal force: (M + m) x + m l sin θ, the centre of mass times the total mass, stays put
        double recoil = -0.1 * 0.5 * (Math.sin(s[2]) - Math.sin(0.05)) / 1.1;
        assertTrue(s[0] < -0.04, "the cart moves away from the fall: x " + s[0]);
        assertEquals(recoil, s[0], 1e-6);
    }

    @Test
    void aTrackEndStopsTheCartAndThePoleKeepsItsAngularMomentum() {
        CartPole cp = new CartPole(0, new CartPole.Constants(1, 0.1, 0.5, 10, 0, 0, 0.02, 0, 0));
        double[] atEnd = {CartPole.TRACK - 0.01, 2.0, 0.1, 0.3};
        double[] inMiddle = {0, 2.0, 0.1, 0.3};
        double[] stopped = new double[4];
        double[] free = new double[4];
        cp.step(atEnd, RIGHT, new SplittableRandom(1), stopped);
        cp.step(inMiddle, RIGHT, new SplittableRandom(1), free);
        assertEquals(CartPole.TRACK, stopped[0]);
        assertEquals(0, stopped[1]);
        assertEquals(free[2], stopped[2], 1e-15);
        assertEquals(free[3] + 3 * free[1] * Math.cos(free[2]) / (4 * 0.5), stopped[3], 1e-12);
    }

    @Test
    void rewardIsOneWhileThePoleIsUpAndTheCartOnTheTrack() {
        CartPole cp = CartPole.of(3);
        double[] next = new double[4];
        SplittableRandom rng = new SplittableRandom(1);
        assertEquals(1, cp.step(new double[] {1.9, 0, 0.2, 0}, LEFT, rng, next));
        assertEquals(1, cp.step(new double[] {-1.9, 0, -0.2, 0}, RIGHT, rng, next));
        assertEquals(0, cp.step(new double[] {1.93, 0, 0, 0}, LEFT, rng, next));
        assertEquals(0, cp.step(new double[] {0, 0, 0.22, 0}, LEFT, rng, next));
        assertEquals(0, cp.step(new double[] {0, 0, -Math.PI, 0}, LEFT, rng, next));
    }

    @Test
    void startsAreNearUpright() {
        CartPole cp = CartPole.of(4);
        SplittableRandom rng = new SplittableRandom(4);
        double[] s = new double[4];
        for (int i = 0; i < 1000; i++) {
            cp.start(rng, s);
            assertTrue(Math.abs(s[2]) < 0.15 && Math.abs(s[0]) < 1.2 && Math.abs(s[1]) < 0.5 && Math.abs(s[3]) < 0.5);
        }
    }
}
