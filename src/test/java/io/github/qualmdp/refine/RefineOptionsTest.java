package io.github.qualmdp.refine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

/** The settings' rule that follows the data (the reference cell) and their validation. */
class RefineOptionsTest {
    private static final double STEP = 0.5;
    private static final double AREA = 100;

    @Test
    void theReferenceCellHoldsTwelveSamplesOnAverageAndIsAtMostHalfAStep() {
        RefineOptions d = RefineOptions.defaults();
        // 20,000 samples over 100 m²: 200 a m², 12 in 0.06 m², a square of 0.245 m
        assertEquals(Math.sqrt(12.0 * AREA / 20_000), d.referenceCell(20_000, STEP, AREA), 1e-12);
        // 5,000: 12 samples in 0.24 m², a square of 0.49 m, more than half a step
        assertEquals(STEP / 2, d.referenceCell(5_000, STEP, AREA), 1e-12);
        assertEquals(STEP / 2, d.referenceCell(1_000, STEP, AREA), 1e-12);
        RefineOptions fixed = new RefineOptions(d.criteria(), d.maxQStates(), d.minSamples(), d.sideShare(),
                d.minGain(), d.maxRounds(), d.splitsPerRound(), d.capSteps(), d.rewardSteps(), d.minSideSteps(),
                d.minLeafSteps(), 0.8, d.structureShare(), d.solutionRounds());
        assertEquals(0.4, fixed.referenceCell(20_000, STEP, AREA), 1e-12);
        assertEquals(0.4, fixed.referenceCell(1_000, STEP, AREA), 1e-12);
    }

    @Test
    void badSettingsAreRefusedWithTheirName() {
        RefineOptions d = RefineOptions.defaults();
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> new RefineOptions(
                d.criteria(), d.maxQStates(), d.minSamples(), d.sideShare(), d.minGain(), d.maxRounds(),
                d.splitsPerRound(), d.capSteps(), d.rewardSteps(), d.minSideSteps(), d.minLeafSteps(), -1,
                d.structureShare(), d.solutionRounds()));
        assertEquals(true, e.getMessage().startsWith("referenceSteps"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> RefineOptions.parseCriteria("reference,nonsense"));
    }
}
