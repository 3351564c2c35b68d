package io.github.qualmdp.bn;

import io.github.qualmdp.data.DiscreteDataset;
import org.junit.jupiter.api.Test;

import java.util.Arrays;
import java.util.SplittableRandom;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Our K2 against Weka's (BayesNet + K2 -N -P u, BAYES score with α = 0.5) on seeded random data
 * sets: same parents in the same order, and node scores equal to 1e-9 relative.
 *
 * <p>One documented difference: when a candidate parent does not split any row group of the
 * current parents (its value is constant within every observed parent configuration, common in
 * small data), the exact score gain is 0 (the new configurations are empty and contribute 0).
 * Our score adds exactly 0 for them, so K2 does not add the parent; Weka's accumulated sum
 * carries a rounding error of a few ulps that adds it about half the time. The test accepts
 * exactly this: Weka's parents are ours followed by such non-splitting parents.
 */
class K2WekaComparisonTest {
    @Test
    void sameStructuresAndScoresAsWekaOnRandomDataSets() throws Exception {
        compareWithWeka(new SplittableRandom(20240611L), false);
    }

    /**
     * Required parents (what {@link DbnLearner} uses to keep {@code Q_t} a parent of {@code Q_t1})
     * against Weka's K2 started from the naive Bayes network: the first node of the ordering
     * (Weka's class) required as a parent of every other node.
     */
    @Test
    void requiredParentsMatchWekasNaiveBayesStart() throws Exception {
        compareWithWeka(new SplittableRandom(20261224L), true);
    }

    private static void compareWithWeka(SplittableRandom rnd, boolean naiveBayes) throws Exception {
        int cases = 80;
        int nonSplitting = 0;
        int withParents = 0;
        int requiredOnly = 0;
        for (int c = 0; c < cases; c++) {
            int width = 3 + rnd.nextInt(4);
            int rows = (int) Math.round(Math.exp(Math.log(20) + rnd.nextDouble() * (Math.log(2000) - Math.log(20))));
            DiscreteDataset data = RandomData.draw(rnd.split(), width, 5, rows);
            int[] order = RandomData.permutation(rnd, width);
            int u = 1 + rnd.nextInt(3);
            K2Options opt = new K2Options(order, u, new Score.Dirichlet(0.5));
            int first = order[0];
            Structure ours = naiveBayes
                    ? K2.search(data, opt, ParentFilter.ANY, (child, parent) -> parent == first)
                    : K2.search(data, opt);
            Structure free = K2.search(data, opt);
            WekaK2 weka = WekaK2.run(data, order, u, naiveBayes);
            String where = "case " + c + " (width " + width + ", rows " + rows + ", u " + u + ", order "
                    + Arrays.toString(order) + ")";
            for (int v = 0; v < width; v++) {
                int[] o = ours.parentsOf(v);
                int[] w = weka.parents[v];
                withParents += o.length > 0 ? 1 : 0;
                if (naiveBayes && v != first) {
                    assertEquals(first, o[0], where + ": the required parent comes first for node " + v);
                    requiredOnly += Arrays.stream(free.parentsOf(v)).noneMatch(p -> p == first) ? 1 : 0;
                }
                assertTrue(w.length >= o.length, where + ": Weka found fewer parents for node " + v);
                assertArrayEquals(Arrays.copyOf(w, o.length), o, where + ": parents of node " + v);
                if (w.length > o.length) {
                    nonSplitting++;
                    assertEquals(observedConfigurations(data, o), observedConfigurations(data, w),
                            where + ": Weka's extra parents of node " + v + " split the data");
                }
                double ws = weka.nodeScores[v];
                assertEquals(ws, ours.nodeScore(v), 1e-9 * Math.abs(ws), where + ": score of node " + v);
            }
        }
        assertTrue(withParents > cases, "the data sets should give K2 parents to find: " + withParents);
        assertTrue(nonSplitting < cases / 5, "non-splitting differences should be rare: " + nonSplitting);
        if (naiveBayes) {
            // the comparison says something only where the score alone would not take the parent
            assertTrue(requiredOnly > cases / 4, "nodes whose required parent the score would not take: "
                    + requiredOnly);
        }
    }

    /** How many distinct parent configurations occur in the data. */
    private static int observedConfigurations(DiscreteDataset data, int[] parents) {
        java.util.Set<String> seen = new java.util.HashSet<>();
        for (int row = 0; row < data.rows(); row++) {
            StringBuilder b = new StringBuilder();
            for (int p : parents) {
                b.append(data.column(p)[row]).append(',');
            }
            seen.add(b.toString());
        }
        return seen.size();
    }
}
