package io.github.qualmdp.refine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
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

    @Test
    void criteriaArePrintedInDeclarationOrderWhateverTheJvm() {
        // Set.copyOf iterates in an order salted per JVM: run.json printed the criteria differently
        // from one run to the next. Every way in must give the declaration order.
        List<Criterion> all = List.of(Criterion.values());
        RefineOptions d = RefineOptions.defaults();
        List<Set<Criterion>> sets = List.of(d.criteria(), RefineOptions.DEFAULT_CRITERIA,
                RefineOptions.parseCriteria("regret,spread,reference,extent,obstacle,gap"),
                d.withCriteria(new HashSet<>(all)).criteria());
        for (Set<Criterion> c : sets) {
            List<Criterion> expected = all.stream().filter(c::contains).toList();
            assertEquals(expected, new ArrayList<>(c));
        }
        String printed = d.withCriteria(new HashSet<>(all)).toString();
        assertTrue(printed.contains("criteria=" + all), printed);
    }
}
