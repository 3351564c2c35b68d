package io.github.qualmdp.bn;

import io.github.qualmdp.data.DiscreteDataset;
import io.github.qualmdp.data.DiscreteVariable;
import org.junit.jupiter.api.Test;

import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;

/** The BD scores of a fixed parent set against the closed form on hand-counted tiny data. */
class ScoreTest {
    // X (2 values) -> Y (3 values); rows (x, y): (0,0) (0,0) (0,1) (1,2) (1,2) (1,2) (1,0)
    // hand counts: x=0: N = [2, 1, 0], N_0 = 3; x=1: N = [1, 0, 3], N_1 = 4
    private static final DiscreteDataset DATA = new DiscreteDataset(
            List.of(RandomData.variable("X", 2), RandomData.variable("Y", 3)),
            new int[][] {{0, 0, 0, 1, 1, 1, 1}, {0, 0, 1, 2, 2, 2, 0}});

    /** log of Γ for integers and half-integers, from factorials and Γ(1/2) = √π. */
    private static double lnGamma(double x) {
        double v = 1;
        double y = x;
        while (y > 1.25) {
            y -= 1;
            v *= y;
        }
        double base = Math.abs(y - 1) < 1e-12 ? 1.0 : Math.sqrt(Math.PI); // y is 1 or 1/2
        return Math.log(v * base);
    }

    @Test
    void cooperHerskovitsMatchesTheFactorialFormula() {
        // K2 metric: Π_j (r-1)! / (N_ij + r - 1)! Π_k N_ijk!
        double expected = Math.log(2.0 * 2 * 1 / (5 * 4 * 3 * 2)) // x=0: 2! / 5! * 2! 1! 0!
                + Math.log(2.0 * 1 * 6 / (6 * 5 * 4 * 3 * 2)); // x=1: 2! / 6! * 1! 0! 3!
        double got = Score.cooperHerskovits().logScore(CountTable.count(DATA, 1, 0));
        assertEquals(expected, got, 1e-12);
    }

    @Test
    void dirichletHalfMatchesTheGammaFormula() {
        double a = 0.5;
        double expected = (lnGamma(1.5) - lnGamma(3 + 1.5) + lnGamma(2.5) - lnGamma(a) + lnGamma(1.5) - lnGamma(a))
                + (lnGamma(1.5) - lnGamma(4 + 1.5) + lnGamma(1.5) - lnGamma(a) + lnGamma(3.5) - lnGamma(a));
        double got = new Score.Dirichlet(a).logScore(CountTable.count(DATA, 1, 0));
        assertEquals(expected, got, 1e-12);
    }

    @Test
    void bdeuSpreadsTheSampleSizeOverCells() {
        // ess 6, q 2, r 3: alpha = 1 per cell, so BDeu(6) here equals Cooper-Herskovits
        CountTable t = CountTable.count(DATA, 1, 0);
        assertEquals(Score.cooperHerskovits().logScore(t), new Score.BDeu(6).logScore(t), 1e-12);
        // without parents: q 1, alpha = 2 per cell; counts [3, 1, 3]
        double expected = lnGamma(6) - lnGamma(7 + 6) + lnGamma(5) - lnGamma(2) + lnGamma(3) - lnGamma(2)
                + lnGamma(5) - lnGamma(2);
        assertEquals(expected, new Score.BDeu(6).logScore(CountTable.count(DATA, 1)), 1e-12);
    }

    @Test
    void searchScoresEqualDirectScoresOnLargerCounts() {
        // above the lnGamma table cap the search evaluates lnGamma directly: same numbers
        var rnd = new java.util.SplittableRandom(3);
        DiscreteDataset d = RandomData.draw(rnd, 4, 4, 30_000);
        for (Score s : List.of(Score.cooperHerskovits(), new Score.Dirichlet(0.3), new Score.BDeu(4))) {
            Structure st = K2.search(d, new K2Options(null, 2, s));
            for (int v = 0; v < 4; v++) {
                // K2 numbers configurations with the first-added parent fastest; the table uses the
                // last fastest: same cells, summed in another order
                int[] p = st.parentsOf(v);
                int[] reversed = new int[p.length];
                for (int i = 0; i < p.length; i++) {
                    reversed[i] = p[p.length - 1 - i];
                }
                assertEquals(s.logScore(CountTable.count(d, v, reversed)), st.nodeScore(v), 1e-9 * Math.abs(st.nodeScore(v)));
            }
        }
    }

    @Test
    void parsesAndRejects() {
        assertInstanceOf(Score.CooperHerskovits.class, Score.parse("CH"));
        assertEquals(new Score.Dirichlet(0.5), Score.parse("dirichlet:0.5"));
        assertEquals(new Score.BDeu(10), Score.parse("bdeu:10"));
        for (Score s : List.of(Score.cooperHerskovits(), new Score.Dirichlet(0.25), new Score.BDeu(3))) {
            assertEquals(s, Score.parse(s.label()));
        }
        assertThrows(IllegalArgumentException.class, () -> Score.parse("bdeu"));
        assertThrows(IllegalArgumentException.class, () -> Score.parse("dirichlet:x"));
        assertThrows(IllegalArgumentException.class, () -> Score.parse("dirichlet:0"));
        assertThrows(IllegalArgumentException.class, () -> Score.parse("mdl"));
        assertThrows(IllegalArgumentException.class, () -> new Score.BDeu(Double.NaN));
    }

    @Test
    void optionsValidate() {
        assertThrows(IllegalArgumentException.class, () -> new K2Options(new int[] {0, 0}, 1, Score.cooperHerskovits()));
        assertThrows(IllegalArgumentException.class, () -> new K2Options(null, -1, Score.cooperHerskovits()));
        assertThrows(NullPointerException.class, () -> new K2Options(null, 1, null));
        assertEquals(null, K2Options.parseOrdering("natural"));
        assertEquals(List.of(2, 0, 1), java.util.Arrays.stream(K2Options.parseOrdering("2, 0,1")).boxed().toList());
        assertThrows(IllegalArgumentException.class, () -> K2Options.parseOrdering("0,2"));
        assertThrows(IllegalArgumentException.class,
                () -> K2.search(DATA, new K2Options(new int[] {0, 1, 2}, 1, Score.cooperHerskovits())));
        DiscreteVariable unused = DATA.variable(0);
        assertEquals("X", unused.name());
    }
}
