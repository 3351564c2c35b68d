package io.github.qualmdp.mdp;

import io.github.qualmdp.bn.Cpt;
import io.github.qualmdp.bn.Dbn;
import io.github.qualmdp.data.DiscreteVariable;
import org.junit.jupiter.api.Test;

import java.util.List;
import java.util.SplittableRandom;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** Indexing, factor rewards, restriction and validation of factored MDPs and of the options. */
class FactoredMdpTest {
    @Test
    void flatIndexIsMixedRadixWithTheLastFactorFastest() {
        FactoredMdp m = RandomMdps.mdp(new SplittableRandom(1), new int[] {3, 2, 4}, 2);
        assertEquals(24, m.stateCount());
        assertEquals(0, m.stateIndex(0, 0, 0));
        assertEquals(1, m.stateIndex(0, 0, 1));
        assertEquals(4, m.stateIndex(0, 1, 0));
        assertEquals(8, m.stateIndex(1, 0, 0));
        assertEquals(2 * 8 + 1 * 4 + 3, m.stateIndex(2, 1, 3));
        for (int s = 0; s < 24; s++) {
            assertEquals(s, m.stateIndex(m.stateValues(s)));
        }
    }

    @Test
    void factorRewardIsExpandedOverStates() {
        SplittableRandom rnd = new SplittableRandom(2);
        FactoredMdp base = RandomMdps.mdp(rnd, new int[] {2, 3, 2}, 2);
        FactoredMdp m = FactoredMdp.withFactorReward(base.factors(), base.dbns(), 1, new double[] {-1, 0, 5});
        for (int s = 0; s < m.stateCount(); s++) {
            assertEquals(new double[] {-1, 0, 5}[m.stateValues(s)[1]], m.reward(s));
        }
        assertThrows(IllegalArgumentException.class,
                () -> FactoredMdp.withFactorReward(base.factors(), base.dbns(), 1, new double[] {1, 2}));
    }

    /** A chain 0 → 1 → 2 → 2 (single factor, deterministic) and a 3 → 3 self loop. */
    static FactoredMdp chain() {
        DiscreteVariable x = new DiscreteVariable("x", List.of("a", "b", "c", "d"));
        double[] t = {
            0, 1, 0, 0,
            0, 0, 1, 0,
            0, 0, 1, 0,
            0, 0, 0, 1};
        Dbn d = new Dbn("go", List.of(x.renamed("x_t"), x.renamed("x_t1")), 1,
                List.of(new Cpt(1, new int[] {0}, new int[] {4}, 4, t)));
        return new FactoredMdp(List.of(x), List.of(d), new double[] {1, 2, 3, 4});
    }

    @Test
    void restrictionKeepsTheReachableClosureAndExcludesTheRest() {
        FactoredMdp m = chain().restrictedToReachable(new boolean[] {false, true, false, false});
        assertFalse(m.isIncluded(0));
        assertTrue(m.isIncluded(1));
        assertTrue(m.isIncluded(2));
        assertFalse(m.isIncluded(3));
        assertEquals(2, m.includedCount());
        ValueIterationOptions o = ValueIterationOptions.withDiscount(0.5).withEpsilon(1e-10);
        Solution s = FactoredValueIteration.solve(m, o);
        // V(2) = 3 / (1 − 0.5) = 6, V(1) = 2 + 0.5·6 = 5; excluded: 0 and NONE
        assertArrayEquals(new double[] {0, 5, 6, 0}, s.values(), 1e-9);
        assertArrayEquals(new int[] {Policy.NONE, 0, 0, Policy.NONE}, s.policy());
        Solution f = ValueIteration.solve(FlatMdp.fromFactored(m), o);
        assertArrayEquals(s.values(), f.values(), 1e-9);
        assertArrayEquals(s.policy(), f.policy());
        Policy p = f.toPolicy(m.actions());
        assertEquals("go", p.actionName(1));
        assertEquals(null, p.actionName(0));
        assertFalse(p.isDefined(3));
    }

    @Test
    void tiesGoToTheLowestActionIndex() {
        // three actions with the same dynamics: every Q ties, action 0 wins; then make action 2
        // strictly best in state 0
        FlatMdp.Builder b = FlatMdp.builder(2, List.of("a", "b", "c")).reward(0, 1);
        b.addRow(0, 0, new int[] {1}, new double[] {1});
        b.addRow(0, 1, new int[] {1}, new double[] {1});
        b.addRow(0, 2, new int[] {0}, new double[] {1});
        for (int a = 0; a < 3; a++) {
            b.addRow(1, a, new int[] {1}, new double[] {1});
        }
        FlatMdp f = b.build();
        ValueIterationOptions o = ValueIterationOptions.defaults();
        for (Solution s : new Solution[] {ValueIteration.solve(f, o), PolicyIteration.solve(f, o)}) {
            assertArrayEquals(new int[] {2, 0}, s.policy());
        }
        assertEquals(0, Greedy.select(new double[] {1.0, 1.0 + 1e-13, 0.5}, 3));
        assertEquals(1, Greedy.select(new double[] {1.0, 1.0 + 1e-11, 0.5}, 3));
    }

    @Test
    void validation() {
        FactoredMdp m = RandomMdps.mdp(new SplittableRandom(3), new int[] {2, 2}, 2);
        assertThrows(IllegalArgumentException.class, () -> new FactoredMdp(m.factors(), m.dbns(), new double[3]));
        assertThrows(IllegalArgumentException.class,
                () -> new FactoredMdp(m.factors(), List.of(m.dbn(0), m.dbn(0)), new double[4]));
        assertThrows(IllegalArgumentException.class,
                () -> new FactoredMdp(List.of(m.factors().get(0)), m.dbns(), new double[2]));
        assertThrows(IllegalArgumentException.class, () -> ValueIterationOptions.withDiscount(1.0));
        assertThrows(IllegalArgumentException.class, () -> ValueIterationOptions.withDiscount(0.0));
        assertThrows(IllegalArgumentException.class, () -> ValueIterationOptions.defaults().withEpsilon(0));
        assertThrows(IllegalArgumentException.class, () -> ValueIterationOptions.defaults().withThreads(0));
        assertThrows(IllegalArgumentException.class, () -> ValueIterationOptions.defaults().withMaxIterations(0));
        assertEquals(1e-6 * 0.1 / 1.8, ValueIterationOptions.defaults().stopThreshold(), 1e-20);
    }

    @Test
    void iterationCapStopsUnconvergedRuns() {
        FactoredMdp m = chain();
        ValueIterationOptions o = ValueIterationOptions.withDiscount(0.99).withMaxIterations(3);
        Solution s = FactoredValueIteration.solve(m, o);
        assertEquals(3, s.iterations());
        assertFalse(s.converged(o));
        Solution f = ValueIteration.solve(FlatMdp.fromFactored(m), o);
        assertEquals(3, f.iterations());
        assertArrayEquals(s.values(), f.values(), 1e-12);
    }
}
