package io.github.qualmdp.bn;

import io.github.qualmdp.data.DiscreteDataset;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import net.jqwik.api.constraints.LongRange;

import java.util.SplittableRandom;

import static org.junit.jupiter.api.Assertions.assertEquals;

/** Counting is additive over rows, and the row numbering is the CPT's (last parent fastest). */
class CountTableTest {
    @Property(tries = 200)
    void mergingTheCountsOfTwoPartsEqualsCountingTheWhole(@ForAll @LongRange(min = 0, max = 1_000_000) long seed,
            @ForAll @IntRange(min = 0, max = 300) int rows, @ForAll @IntRange(min = 0, max = 300) int split0) {
        SplittableRandom rnd = new SplittableRandom(seed);
        DiscreteDataset d = RandomData.draw(rnd, 4, 4, rows);
        int split = Math.min(split0, rows);
        int node = rnd.nextInt(4);
        int[] parents = java.util.stream.IntStream.range(0, 4).filter(v -> v != node && rnd.nextBoolean()).toArray();
        CountTable whole = CountTable.count(d, node, parents);
        CountTable a = CountTable.builder(d.variables(), node, parents).addRows(d, 0, split).freeze();
        CountTable b = CountTable.builder(d.variables(), node, parents).addRows(d, split, rows).freeze();
        assertEquals(whole, a.merge(b));
        assertEquals(whole, CountTable.builder(d.variables(), node, parents).merge(b).merge(a).freeze());
        // row by row, through the assignment form
        CountTable.Builder one = CountTable.builder(d.variables(), node, parents);
        int[] assignment = new int[4];
        for (int r = 0; r < rows; r++) {
            for (int v = 0; v < 4; v++) {
                assignment[v] = d.column(v)[r];
            }
            one.add(assignment);
        }
        assertEquals(whole, one.freeze());
        assertEquals(rows, whole.total());
    }

    @Property(tries = 50)
    void rowNumberingHasTheLastParentFastest(@ForAll @LongRange(min = 0, max = 1_000_000) long seed) {
        SplittableRandom rnd = new SplittableRandom(seed);
        DiscreteDataset d = RandomData.draw(rnd, 3, 5, 100);
        CountTable t = CountTable.count(d, 2, 0, 1);
        int c1 = d.variable(1).cardinality();
        for (int r = 0; r < d.rows(); r++) {
            int row = d.column(0)[r] * c1 + d.column(1)[r];
            assertEquals(row, t.rowOf(new int[] {d.column(0)[r], d.column(1)[r], 0}));
        }
        int total = 0;
        for (int j = 0; j < t.rows(); j++) {
            int expected = 0;
            for (int r = 0; r < d.rows(); r++) {
                if (d.column(0)[r] * c1 + d.column(1)[r] == j) {
                    expected++;
                }
            }
            assertEquals(expected, t.rowTotal(j));
            total += t.rowTotal(j);
        }
        assertEquals(100, total);
    }
}
