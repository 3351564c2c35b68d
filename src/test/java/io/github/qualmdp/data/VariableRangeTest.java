package io.github.qualmdp.data;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

/** A declared range's wrapping and short-way displacement, against brute force over whole turns. */
class VariableRangeTest {
    @Test
    void foldAndDisplacementMatchABruteForceOverWholeTurns() {
        SplittableRandom rng = new SplittableRandom(3);
        for (int i = 0; i < 20_000; i++) {
            double lo = 10 * (rng.nextDouble() - 0.5);
            double p = 0.1 + 10 * rng.nextDouble();
            VariableRange r = new VariableRange(lo, lo + p, true);
            double x = lo + 60 * (rng.nextDouble() - 0.5);
            double w = r.fold(x);
            assertTrue(w >= lo && w < lo + p, x + " folded to " + w + " outside [" + lo + ", " + (lo + p) + ")");
            // the same state: x and w differ by a whole number of periods
            double turns = (x - w) / p;
            assertEquals(Math.rint(turns), turns, 1e-6, x + " -> " + w);
            double from = lo + p * rng.nextDouble();
            double to = lo + p * rng.nextDouble();
            double best = Double.POSITIVE_INFINITY;
            for (int k = -2; k <= 2; k++) {
                double d = to + k * p - from;
                if (Math.abs(d) < Math.abs(best)) {
                    best = d;
                }
            }
            assertEquals(best, r.displacement(from, to), 1e-9, from + " -> " + to);
        }
    }

    @Test
    void boundsClipAndDoNotWrap() {
        VariableRange b = new VariableRange(0, 10, false);
        assertEquals(10, b.fold(12.5));
        assertEquals(0, b.fold(-1));
        assertEquals(9.5, b.displacement(0.25, 9.75));
        assertTrue(b.contains(10));
        VariableRange angle = new VariableRange(-Math.PI, Math.PI, true);
        assertEquals(-Math.PI, angle.fold(Math.PI), "the upper end is the lower end's state");
        assertEquals(7 - 2 * Math.PI, angle.fold(7), 1e-12);
        assertEquals(-0.2, angle.displacement(-Math.PI + 0.1, Math.PI - 0.1), 1e-12, "the short way round");
        assertThrows(IllegalArgumentException.class, () -> new VariableRange(1, 1, true));
        assertThrows(IllegalArgumentException.class, () -> new VariableRange(0, Double.POSITIVE_INFINITY, false));
    }
}
