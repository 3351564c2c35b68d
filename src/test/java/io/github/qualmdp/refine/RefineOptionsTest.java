package io.github.qualmdp.refine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.EnumSet;
import java.util.Set;

import org.junit.jupiter.api.Test;

/** The settings' rules that follow the data: the reference cell and the criteria on sparse data. */
class RefineOptionsTest {
    private static final double STEP = 0.5;
    private static final double AREA = 100;

    @Test
    void theReferenceCellHoldsTwelveSamplesOnAverageAndIsAtMostAStep() {
        RefineOptions d = RefineOptions.defaults();
        // 20,000 samples over 100 m²: 200 a m², 12 in 0.06 m², a square of 0.245 m
        assertEquals(Math.sqrt(12.0 * AREA / 20_000), d.referenceCell(20_000, STEP, AREA), 1e-12);
        assertEquals(STEP, d.referenceCell(1_000, STEP, AREA), 1e-12);
        RefineOptions fixed = new RefineOptions(d.criteria(), d.maxQStates(), d.minSamples(), d.sideShare(),
                d.minGain(), d.maxRounds(), d.splitsPerRound(), d.capSteps(), d.rewardSteps(), d.minSideSteps(),
                d.minLeafSteps(), 0.5, d.structureShare(), d.solutionRounds());
        assertEquals(0.25, fixed.referenceCell(20_000, STEP, AREA), 1e-12);
    }

    @Test
    void onSparseDataTheGeometricCriteriaTakeTheReferencesPlace() {
        RefineOptions d = RefineOptions.defaults();
        assertSame(d, d.forData(20_000, STEP, AREA));
        // 10,000 samples: a cell of 0.35 m = 0.69 steps, still finer than 3/4 of a step
        assertSame(d, d.forData(10_000, STEP, AREA));
        Set<Criterion> sparse = d.forData(5_000, STEP, AREA).criteria();
        EnumSet<Criterion> expected = EnumSet.of(Criterion.WALL, Criterion.GAP, Criterion.REGRET);
        expected.addAll(RefineOptions.SPARSE_CRITERIA);
        assertEquals(expected, sparse);
        RefineOptions noReference = d.withCriteria(Set.of(Criterion.VALUE));
        assertSame(noReference, noReference.forData(5_000, STEP, AREA));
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
