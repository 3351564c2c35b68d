package io.github.qualmdp.mdp;

import io.github.qualmdp.bn.Cpt;
import io.github.qualmdp.bn.Dbn;
import io.github.qualmdp.data.DiscreteVariable;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The flat CSR form: from a factored model, through the builder, and its memory guard. */
class FlatMdpTest {
    /** P(s'|s,a) as the product of CPT entries over a full (t, t+1) assignment, by Cpt.rowOf. */
    static double product(FactoredMdp m, int s, int a, int t) {
        int n = m.factorCount();
        int[] assignment = new int[2 * n];
        System.arraycopy(m.stateValues(s), 0, assignment, 0, n);
        System.arraycopy(m.stateValues(t), 0, assignment, n, n);
        Dbn d = m.dbn(a);
        double p = 1;
        for (int i = 0; i < n; i++) {
            Cpt c = d.cptOf(i);
            p *= c.p(c.rowOf(assignment), assignment[n + i]);
        }
        return p;
    }

    @Test
    void rowsAreProductsOfCptEntriesWithoutZeros() {
        SplittableRandom root = new SplittableRandom(123);
        for (int i = 0; i < 40; i++) {
            FactoredMdp m = RandomMdps.mdp(root.split());
            FlatMdp f = FlatMdp.fromFactored(m);
            int s = m.stateCount();
            int a = m.actions().size();
            long nnz = 0;
            for (int st = 0; st < s; st++) {
                assertEquals(m.reward(st), f.reward(st));
                for (int ac = 0; ac < a; ac++) {
                    int[] succ = f.successors(st, ac);
                    double[] pr = f.probabilities(st, ac);
                    double sum = 0;
                    for (int k = 0; k < succ.length; k++) {
                        assertTrue(pr[k] > 0, "stored zero");
                        if (k > 0) {
                            assertTrue(succ[k] > succ[k - 1], "successors increasing");
                        }
                        sum += pr[k];
                    }
                    assertEquals(1.0, sum, 1e-12);
                    int stored = 0;
                    for (int t = 0; t < s; t++) {
                        double expected = product(m, st, ac, t);
                        assertEquals(expected, f.probability(st, ac, t), 1e-15, "P(" + t + "|" + st + "," + ac + ")");
                        if (expected > 0) {
                            stored++;
                        }
                    }
                    assertEquals(stored, succ.length);
                    nnz += stored;
                }
            }
            assertEquals(nnz, f.nonZeros());
        }
    }

    @Test
    void builderMergesDuplicatesDropsZerosAndSorts() {
        FlatMdp f = FlatMdp.builder(3, List.of("a", "b"))
                .reward(1, 2.5)
                .addRow(0, 0, new int[] {2, 0, 2}, new double[] {0.25, 0.5, 0.25})
                .addRow(0, 1, new int[] {1, 2}, new double[] {1.0, 0.0})
                .addRow(1, 0, new int[] {1}, new double[] {1.0})
                .addRow(1, 1, new int[] {0}, new double[] {1.0})
                .addRow(2, 0, new int[] {2}, new double[] {1.0})
                .addRow(2, 1, new int[] {2, 1}, new double[] {0.5, 0.5})
                .build();
        assertArrayEquals(new int[] {0, 2}, f.successors(0, 0));
        assertArrayEquals(new double[] {0.5, 0.5}, f.probabilities(0, 0));
        assertArrayEquals(new int[] {1}, f.successors(0, 1));
        assertArrayEquals(new int[] {1, 2}, f.successors(2, 1));
        assertEquals(8, f.nonZeros());
        assertArrayEquals(new double[] {0, 2.5, 0}, f.rewards());
    }

    @Test
    void builderRejectsBadRows() {
        List<String> acts = List.of("a");
        assertThrows(IllegalArgumentException.class,
                () -> FlatMdp.builder(2, acts).addRow(0, 0, new int[] {0, 1}, new double[] {0.5, 0.49}));
        assertThrows(IllegalArgumentException.class,
                () -> FlatMdp.builder(2, acts).addRow(1, 0, new int[] {0}, new double[] {1}));
        assertThrows(IllegalArgumentException.class,
                () -> FlatMdp.builder(2, acts).addRow(0, 0, new int[] {2}, new double[] {1}));
        assertThrows(IllegalArgumentException.class,
                () -> FlatMdp.builder(2, acts).addRow(0, 0, new int[] {0, 1}, new double[] {1.5, -0.5}));
        assertThrows(IllegalArgumentException.class, () -> FlatMdp.builder(2, acts).reward(0, Double.NaN));
        assertThrows(IllegalStateException.class,
                () -> FlatMdp.builder(2, acts).addRow(0, 0, new int[] {0}, new double[] {1}).build());
        // within 1e-9 is accepted
        FlatMdp.builder(1, acts).addRow(0, 0, new int[] {0, 0}, new double[] {0.5, 0.5 + 5e-10}).build();
    }

    @Test
    void builderGrowsBeyondItsEstimate() {
        int n = 50;
        FlatMdp.Builder b = FlatMdp.builder(n, List.of("x"), 1);
        for (int s = 0; s < n; s++) {
            int[] succ = new int[n];
            double[] p = new double[n];
            for (int t = 0; t < n; t++) {
                succ[t] = t;
                p[t] = 1.0 / n;
            }
            b.addRow(s, 0, succ, p);
        }
        assertEquals(n * n, b.build().nonZeros());
    }

    @Test
    void modelTooLargeForTheHeapIsRejectedBeforeAllocating() {
        // 400M states x 4 actions: the row pointers alone (6.4 GB) would not fit a 4 GB heap, so an
        // allocation before the check would end in OutOfMemoryError, not this exception
        long max = Runtime.getRuntime().maxMemory();
        int states = (int) Math.min(Integer.MAX_VALUE / 5, Math.max(400_000_000L, max / 16 + 1));
        ModelTooLargeException e = assertThrows(ModelTooLargeException.class,
                () -> FlatMdp.builder(states, List.of("up", "down", "left", "right")));
        assertTrue(e.getMessage().contains(Long.toString(e.estimatedBytes())), e.getMessage());
        assertTrue(e.getMessage().contains(Long.toString(max)), e.getMessage());
        assertTrue(e.estimatedBytes() > max);
    }

    @Test
    void factoredModelTooLargeToFlattenIsRejectedBeforeEnumerating() {
        // two factors of c values, CPTs without parents (tiny tables); at least one non-zero per
        // row gives about 92 bytes per state, more than the heap holds
        long max = Runtime.getRuntime().maxMemory();
        int c = (int) Math.ceil(Math.sqrt(max / 92.0 * 1.3));
        List<String> values = new ArrayList<>();
        for (int v = 0; v < c; v++) {
            values.add("v" + v);
        }
        DiscreteVariable x = new DiscreteVariable("x", values);
        DiscreteVariable y = new DiscreteVariable("y", values);
        double[] delta = new double[c];
        delta[0] = 1;
        List<Dbn> dbns = new ArrayList<>();
        for (String a : List.of("up", "down", "left", "right")) {
            dbns.add(new Dbn(a, List.of(x.renamed("x_t"), y.renamed("y_t"), x.renamed("x_t1"), y.renamed("y_t1")), 2,
                    List.of(new Cpt(2, new int[0], new int[0], c, delta), new Cpt(3, new int[0], new int[0], c, delta))));
        }
        FactoredMdp m = FactoredMdp.withFactorReward(List.of(x, y), dbns, 0, new double[c]);
        ModelTooLargeException e = assertThrows(ModelTooLargeException.class, () -> FlatMdp.fromFactored(m));
        assertTrue(e.estimatedBytes() > max, e.getMessage());
    }

    @Test
    void estimateCountsCsrAndSolverArrays() {
        assertEquals(4 * (10 * 4 + 1) + 12 * 100 + 28 * 10 + 256, FlatMdp.estimateBytes(10, 4, 100));
    }
}
