package io.github.qualmdp.sim;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.scenario.Area;
import io.github.qualmdp.scenario.Circle;
import io.github.qualmdp.scenario.Rect;
import io.github.qualmdp.scenario.Region;
import io.github.qualmdp.scenario.Shape;

import java.util.List;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

class WorldTest {
    private static final int N = 100_000;
    /** Two-sided 99.9% normal quantile. */
    private static final double Z999 = 3.2905;

    private static double[] moveExact(World w, double x, double y, int action) {
        double[] out = new double[2];
        w.move(x, y, action, 0.0, 0.0, 0.0, out); // u = 0: intended direction, no noise
        return out;
    }

    @Test
    void clipsAtEachBound() {
        World w = Worlds.world(0, 0, List.of(), List.of());
        assertArrayEquals(new double[] {10, 5}, moveExact(w, 9.8, 5, World.RIGHT));
        assertArrayEquals(new double[] {0, 5}, moveExact(w, 0.2, 5, World.LEFT));
        assertArrayEquals(new double[] {5, 10}, moveExact(w, 5, 9.9, World.UP));
        assertArrayEquals(new double[] {5, 0}, moveExact(w, 5, 0.1, World.DOWN));
        assertArrayEquals(new double[] {5.5, 5}, moveExact(w, 5, 5, World.RIGHT));
        // from the bound itself, pushing outwards stays on the bound
        assertArrayEquals(new double[] {10, 10}, moveExact(w, 10, 10, World.UP));
        // with noise, every end point stays in the closed area
        World noisy = Worlds.world(0.3, 0.4, List.of(), List.of());
        SplittableRandom rng = new SplittableRandom(5);
        double[] p = new double[2];
        boolean sawBound = false;
        for (int i = 0; i < 20_000; i++) {
            double x = rng.nextDouble() * 10;
            double y = rng.nextDouble() * 10;
            noisy.move(x, y, rng.nextInt(4), rng, p);
            assertTrue(p[0] >= 0 && p[0] <= 10 && p[1] >= 0 && p[1] <= 10, p[0] + "," + p[1]);
            sawBound |= p[0] == 0 || p[0] == 10 || p[1] == 0 || p[1] == 10;
        }
        assertTrue(sawBound);
    }

    @Test
    void anObstacleBlocksAMoveEndingInsideIt() {
        World w = Worlds.world(0, 0, List.of(), List.of(new Rect(6, 7, 4, 6), new Circle(2, 2, 0.3)));
        assertArrayEquals(new double[] {5.7, 5}, moveExact(w, 5.7, 5, World.RIGHT));
        assertArrayEquals(new double[] {2, 1.6}, moveExact(w, 2, 1.6, World.UP));
        // a move that stops short of it goes through
        assertArrayEquals(new double[] {5.5, 5}, moveExact(w, 5, 5, World.RIGHT));
        assertFalse(w.isFree(6.5, 5));
        assertFalse(w.isFree(6, 4));
        assertTrue(w.isFree(5.99, 5));
        assertFalse(w.isFree(10.01, 5));
    }

    @Test
    void aThinWallBlocksAMoveAcrossIt() {
        World w = Worlds.world(0, 0, List.of(), List.of(new Rect(6, 6.05, 0, 10)));
        // 5.8 -> 6.3 would land beyond the 5 cm wall: stays
        assertArrayEquals(new double[] {5.8, 5}, moveExact(w, 5.8, 5, World.RIGHT));
        assertArrayEquals(new double[] {6.2, 5}, moveExact(w, 6.2, 5, World.LEFT));
        assertArrayEquals(new double[] {6.6, 5}, moveExact(w, 6.1, 5, World.RIGHT));
        // noisy moves never end across the wall from the left
        World noisy = Worlds.world(0.1, 0.05, List.of(), List.of(new Rect(6, 6.05, 0, 10)));
        SplittableRandom rng = new SplittableRandom(9);
        double[] p = new double[2];
        for (int i = 0; i < 10_000; i++) {
            noisy.move(5.5 + rng.nextDouble() * 0.49, 5, World.RIGHT, rng, p);
            assertTrue(p[0] < 6, "crossed to " + p[0]);
        }
        // and a thin circle wall too
        World round = Worlds.world(0, 0, List.of(), List.of(new Circle(6, 5, 0.02)));
        assertArrayEquals(new double[] {5.8, 5}, moveExact(round, 5.8, 5, World.RIGHT));
    }

    @Test
    void slipFrequenciesMatchTheirProbabilities() {
        double slip = 0.2;
        World w = Worlds.world(slip, 0.05, List.of(), List.of());
        SplittableRandom rng = new SplittableRandom(42);
        double[] p = new double[2];
        for (int a = 0; a < 4; a++) {
            int[] counts = new int[4]; // by direction actually taken
            for (int i = 0; i < N; i++) {
                w.move(5, 5, a, rng, p);
                double dx = p[0] - 5;
                double dy = p[1] - 5;
                int dir = Math.abs(dx) > Math.abs(dy) ? (dx > 0 ? World.RIGHT : World.LEFT)
                        : (dy > 0 ? World.UP : World.DOWN);
                counts[dir]++;
            }
            int[] perp = a < 2 ? new int[] {World.UP, World.DOWN} : new int[] {World.RIGHT, World.LEFT};
            assertWithin(counts[a], 1 - slip, "intended " + a);
            assertWithin(counts[perp[0]], slip / 2, "perpendicular " + perp[0] + " of " + a);
            assertWithin(counts[perp[1]], slip / 2, "perpendicular " + perp[1] + " of " + a);
            assertEquals(N, counts[a] + counts[perp[0]] + counts[perp[1]], "never backwards");
        }
    }

    private static void assertWithin(int count, double prob, String what) {
        double half = Z999 * Math.sqrt(prob * (1 - prob) / N);
        double f = (double) count / N;
        assertTrue(Math.abs(f - prob) <= half, what + ": frequency " + f + ", expected " + prob + " +- " + half);
    }

    @Test
    void noiseHasTheRightMeanAndVariance() {
        double sigma = 0.07;
        World w = Worlds.world(0, sigma, List.of(), List.of());
        SplittableRandom rng = new SplittableRandom(3);
        double[] p = new double[2];
        double sx = 0;
        double sy = 0;
        double sxx = 0;
        double syy = 0;
        double sxy = 0;
        for (int i = 0; i < N; i++) {
            w.move(5, 5, World.UP, rng, p);
            double ex = p[0] - 5;
            double ey = p[1] - 5.5;
            sx += ex;
            sy += ey;
            sxx += ex * ex;
            syy += ey * ey;
            sxy += ex * ey;
        }
        double mx = sx / N;
        double my = sy / N;
        double se = sigma / Math.sqrt(N);
        assertTrue(Math.abs(mx) < 4 * se, "mean x " + mx);
        assertTrue(Math.abs(my) < 4 * se, "mean y " + my);
        double vx = (sxx - N * mx * mx) / (N - 1);
        double vy = (syy - N * my * my) / (N - 1);
        double seVar = sigma * sigma * Math.sqrt(2.0 / (N - 1));
        assertTrue(Math.abs(vx - sigma * sigma) < 4 * seVar, "var x " + vx);
        assertTrue(Math.abs(vy - sigma * sigma) < 4 * seVar, "var y " + vy);
        double cov = sxy / N - mx * my;
        assertTrue(Math.abs(cov) < 4 * sigma * sigma / Math.sqrt(N), "x and y noise independent: cov " + cov);
    }

    @Test
    void overlappingRegionsGiveTheFirstOnesReward() {
        Region a = new Region("a", new Rect(2, 6, 2, 6), 5);
        Region b = new Region("b", new Circle(6, 6, 2), -3);
        World ab = Worlds.world(0, 0, List.of(a, b), List.of());
        World ba = Worlds.world(0, 0, List.of(b, a), List.of());
        assertEquals(5, ab.reward(5, 5));
        assertEquals(-3, ba.reward(5, 5));
        assertEquals(-3, ab.reward(7, 7));
        assertEquals(5, ba.reward(2, 2));
        assertEquals(0, ab.reward(1, 9));
        assertEquals(5, ab.reward(6, 2)); // closed box corner
        assertEquals(-3, ab.reward(8, 6)); // on the circle
        assertEquals(0, ab.reward(Math.nextUp(8.0), 6));
    }

    @Test
    void boundSensorsAtAndNearEachEdge() {
        // a non-square, offset area so that x and y cannot be confused
        Area area = new Area(-2, 4, 1, 11);
        World w = new World(Worlds.scenario(area, 0, 0, List.of(), List.of(), true));
        assertEquals(World.LOW, w.boundX(-2));
        assertEquals(World.LOW, w.boundX(Math.nextDown(-1.5)));
        assertEquals(World.NONE, w.boundX(-1.5));
        assertEquals(World.NONE, w.boundX(1));
        assertEquals(World.NONE, w.boundX(3.5));
        assertEquals(World.HIGH, w.boundX(Math.nextUp(3.5)));
        assertEquals(World.HIGH, w.boundX(4));
        assertEquals(World.LOW, w.boundY(1));
        assertEquals(World.LOW, w.boundY(Math.nextDown(1.5)));
        assertEquals(World.NONE, w.boundY(1.5));
        assertEquals(World.NONE, w.boundY(10.5));
        assertEquals(World.HIGH, w.boundY(Math.nextUp(10.5)));
        assertEquals(World.HIGH, w.boundY(11));
        assertEquals(World.NONE, w.boundY(4)); // would be high on the x axis
    }

    @Test
    void schemaFollowsTheBoundSensorsFlag() {
        TransitionSchema with = Worlds.world(0, 0, List.of(), List.of()).schema();
        assertEquals(List.of("x_t", "y_t", "boundX_t", "boundY_t", "action", "x_t1", "y_t1", "boundX_t1",
                "boundY_t1", "reward"), with.attributeNames());
        assertEquals(List.of("low", "none", "high"), with.variable(2).values());
        assertEquals(List.of("right", "left", "up", "down"), with.actions());
        TransitionSchema without = new World(Worlds.scenario(Worlds.AREA, 0, 0, List.of(), List.<Shape>of(), false))
                .schema();
        assertEquals(List.of("x_t", "y_t", "action", "x_t1", "y_t1", "reward"), without.attributeNames());
    }

    @Test
    void pureDynamicsAgreeWithTheRandomMove() {
        World w = Worlds.world(0.3, 0.1, List.of(), List.of(new Rect(6, 6.05, 0, 10)));
        SplittableRandom a = new SplittableRandom(11);
        SplittableRandom b = new SplittableRandom(11);
        double[] p = new double[2];
        double[] q = new double[2];
        for (int i = 0; i < 1000; i++) {
            int act = i % 4;
            double x = 5 + i * 0.001;
            w.move(x, 5, act, a, p);
            double u = b.nextDouble();
            double zx = b.nextGaussian();
            double zy = b.nextGaussian();
            w.displace(x, 5, World.direction(act, w.outcome(u)), zx, zy, q);
            assertArrayEquals(p, q);
        }
        assertEquals(1.0, w.outcomeProbability(0) + w.outcomeProbability(1) + w.outcomeProbability(2), 1e-15);
        assertEquals(World.UP, World.direction(World.RIGHT, 1));
        assertEquals(World.LEFT, World.direction(World.DOWN, 2));
    }
}
