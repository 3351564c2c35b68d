package io.github.qualmdp.eval;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class ReturnsTest {
    @Test
    void meanAndStandardErrorMatchTheClosedForm() {
        Returns r = Returns.of(new double[] {1, 2, 3, 4});
        assertEquals(2.5, r.mean(), 1e-15);
        // sample variance 5/3, se = sqrt(5/3 / 4)
        assertEquals(Math.sqrt(5.0 / 3 / 4), r.standardError(), 1e-15);
        assertEquals(4, r.episodes());
    }

    @Test
    void normalizedScoreIsOneAtTheOracleAndZeroAtRandom() {
        assertEquals(1, Returns.normalizedScore(7, 2, 7), 1e-15);
        assertEquals(0, Returns.normalizedScore(2, 2, 7), 1e-15);
        assertEquals(0.5, Returns.normalizedScore(4.5, 2, 7), 1e-15);
        assertTrue(Double.isNaN(Returns.normalizedScore(1, 2, 2)));
    }

    @Test
    void horizonIsTheFirstWithDiscountPowerBelowOneThousandth() {
        for (double g : new double[] {0.5, 0.9, 0.95, 0.99}) {
            int h = Evaluator.horizon(g);
            assertTrue(Math.pow(g, h) < 1e-3, "gamma^H < 1e-3 for " + g);
            assertTrue(Math.pow(g, h - 1) >= 1e-3, "H is the first such for " + g);
        }
    }

    @Test
    void noEpisodesIsRefused() {
        assertThrows(IllegalArgumentException.class, () -> new Evaluator.Options(0, 1));
    }
}
