package io.github.qualmdp.bn;

import io.github.qualmdp.data.DiscreteDataset;
import io.github.qualmdp.data.DiscreteVariable;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.LongRange;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Scoring from the rows' sorted cells gives the double the array of counts gives, so K2 chooses
 * the same parents whichever way a table is counted.
 */
class SortedScoreTest {
    private static final Score[] SCORES = {Score.cooperHerskovits(), new Score.Dirichlet(0.5), new Score.BDeu(3)};

    @Property(tries = 300)
    void sortedCellsScoreAsTheirCounts(@ForAll @LongRange(min = 0, max = 1_000_000) long seed) {
        SplittableRandom rnd = new SplittableRandom(seed);
        int q = 1 + rnd.nextInt(40);
        int r = 1 + rnd.nextInt(40);
        int n = rnd.nextInt(300);
        int[] cells = new int[n];
        int[] counts = new int[q * r];
        int hot = rnd.nextInt(q * r);
        for (int i = 0; i < n; i++) {
            cells[i] = rnd.nextInt(3) == 0 ? hot : rnd.nextInt(q * r); // repeated cells, many empty ones
            counts[cells[i]]++;
        }
        Arrays.sort(cells);
        for (Score s : SCORES) {
            double dense = new LocalScorer(s, n).logScore(counts, q, r);
            assertEquals(dense, new LocalScorer(s, n).logScoreOfSorted(cells, n, q, r), 0.0, s.label());
            assertEquals(new LocalScorer(s, 0).logScore(counts, q, r),
                    new LocalScorer(s, 0).logScoreOfSorted(cells, n, q, r), 0.0, s.label() + " without tables");
        }
    }

    @Property(tries = 30)
    void k2OnAManyValuedVariableScoresItsParentsAsTheirCountTable(
            @ForAll @LongRange(min = 0, max = 1_000_000) long seed) {
        SplittableRandom rnd = new SplittableRandom(seed);
        int rows = 50 + rnd.nextInt(200);
        int wide = 100 + rnd.nextInt(200); // Q_t and Q_t1 of a fine grid: Q_t1 given Q_t is scored sparsely
        int[] card = {wide, 2 + rnd.nextInt(3), wide, 2 + rnd.nextInt(3)};
        List<DiscreteVariable> vars = new ArrayList<>();
        int[][] cols = new int[4][rows];
        for (int v = 0; v < 4; v++) {
            vars.add(RandomData.variable("v" + v, card[v]));
        }
        for (int k = 0; k < rows; k++) {
            cols[0][k] = rnd.nextInt(wide);
            cols[1][k] = rnd.nextInt(card[1]);
            cols[2][k] = Math.floorMod(cols[0][k] + rnd.nextInt(3) - 1, wide); // moves a step at most
            cols[3][k] = rnd.nextInt(4) == 0 ? rnd.nextInt(card[3]) : cols[1][k] % card[3];
        }
        DiscreteDataset d = new DiscreteDataset(vars, cols);
        assertTrue(wide * wide > K2.DENSE_CELLS_PER_ROW * rows + K2.DENSE_SLACK, "the sorted path is taken");
        for (Score s : SCORES) {
            Structure st = K2.search(d, K2Options.defaults().withScore(s));
            for (int v = 0; v < 4; v++) {
                // K2 makes each parent it takes the slowest digit: the table of the parents reversed
                int[] ps = st.parentsOf(v);
                int[] slowestFirst = new int[ps.length];
                for (int i = 0; i < ps.length; i++) {
                    slowestFirst[i] = ps[ps.length - 1 - i];
                }
                double expected = s.logScore(CountTable.count(d, v, slowestFirst));
                assertEquals(expected, st.nodeScore(v), 0.0, s.label() + " node " + v);
            }
        }
    }
}
