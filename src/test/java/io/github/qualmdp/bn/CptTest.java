package io.github.qualmdp.bn;

import io.github.qualmdp.data.DiscreteDataset;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.LongRange;
import org.junit.jupiter.api.Test;

import java.util.Arrays;
import java.util.SplittableRandom;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** A CPT stored by its rows' non-zero entries is, bit for bit, the dense table it was made from. */
class CptTest {
    private static final double[] SPECIAL = {0.0, -0.0, 1.0, 0.5, Double.MIN_VALUE, Double.NaN, 1e-300};

    /** A random dense table, mostly +0.0 (as a grid's Q_t1 rows are), with -0.0 and NaN now and then. */
    private static double[] table(SplittableRandom rnd, int rows, int card) {
        double[] t = new double[rows * card];
        double density = rnd.nextDouble();
        for (int i = 0; i < t.length; i++) {
            if (rnd.nextDouble() < density) {
                t[i] = rnd.nextInt(4) == 0 ? SPECIAL[rnd.nextInt(SPECIAL.length)] : rnd.nextDouble();
            }
        }
        return t;
    }

    @Property(tries = 300)
    void everyEntryRowAndHashIsTheDenseTables(@ForAll @LongRange(min = 0, max = 1_000_000) long seed) {
        SplittableRandom rnd = new SplittableRandom(seed);
        int[] parents = new int[rnd.nextInt(3)];
        int[] pc = new int[parents.length];
        int rows = 1;
        for (int i = 0; i < parents.length; i++) {
            parents[i] = i;
            pc[i] = 1 + rnd.nextInt(5);
            rows *= pc[i];
        }
        int card = 1 + rnd.nextInt(9);
        int node = parents.length + rnd.nextInt(2);
        double[] t = table(rnd, rows, card);
        Cpt c = new Cpt(node, parents, pc, card, t);
        assertEquals(rows, c.rows());
        int stored = 0;
        for (int r = 0; r < rows; r++) {
            double[] row = Arrays.copyOfRange(t, r * card, (r + 1) * card);
            for (int k = 0; k < card; k++) {
                assertEquals(Double.doubleToRawLongBits(t[r * card + k]), Double.doubleToRawLongBits(c.p(r, k)),
                        "row " + r + " value " + k);
                stored += Double.doubleToRawLongBits(row[k]) != 0L ? 1 : 0;
            }
            assertArrayEquals(row, c.distribution(r));
            for (int e = c.start(r); e < c.end(r); e++) {
                assertTrue(e == c.start(r) || c.value(e - 1) < c.value(e), "ascending values");
                assertEquals(Double.doubleToRawLongBits(t[r * card + c.value(e)]),
                        Double.doubleToRawLongBits(c.probability(e)));
            }
        }
        assertEquals(stored, c.entries());
        // the hash and equality of the record that held the dense table
        assertEquals(31 * (31 * node + Arrays.hashCode(parents)) + Arrays.hashCode(t), c.hashCode());
        Cpt.Builder b = Cpt.builder(node, parents, pc, card);
        for (int r = 0; r < rows; r++) {
            if (rnd.nextBoolean()) {
                b.addRow(c, r);
            } else {
                b.addRow(c.distribution(r));
            }
        }
        Cpt rebuilt = b.build();
        assertEquals(c, rebuilt);
        assertEquals(c.hashCode(), rebuilt.hashCode());
        int at = rnd.nextInt(t.length);
        double[] changed = t.clone();
        changed[at] = Double.doubleToRawLongBits(t[at]) == 0L ? -0.0 : 0.0;
        assertNotEquals(c, new Cpt(node, parents, pc, card, changed), "entry " + at);
    }

    @Property(tries = 100)
    void estimatedRowsSumToOne(@ForAll @LongRange(min = 0, max = 1_000_000) long seed) {
        SplittableRandom rnd = new SplittableRandom(seed);
        DiscreteDataset d = RandomData.draw(rnd, 4, 5, rnd.nextInt(200));
        int node = 3;
        int[] parents = java.util.stream.IntStream.range(0, 3).filter(v -> rnd.nextBoolean()).toArray();
        for (CptPrior prior : new CptPrior[] {CptPrior.defaults(), new CptPrior(1, CptPrior.Support.ALL,
                CptPrior.Unseen.MARGINAL)}) {
            Cpt c = CptEstimator.estimate(d, node, parents, prior, parents.length > 0 ? parents[0] : -1);
            for (int r = 0; r < c.rows(); r++) {
                double sum = 0;
                for (double p : c.distribution(r)) {
                    assertTrue(p >= 0 && p <= 1, "row " + r + ": " + p);
                    sum += p;
                }
                assertEquals(1.0, sum, 1e-12, "row " + r);
            }
        }
    }

    @Test
    void aTableOfTheWrongShapeOrRowCountIsRefused() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> new Cpt(1, new int[] {0}, new int[] {2}, 3, new double[5]));
        assertEquals("table has 5 entries, expected 6", e.getMessage());
        Cpt.Builder b = Cpt.builder(1, new int[] {0}, new int[] {2}, 2).addRow(new double[] {1, 0});
        assertThrows(IllegalArgumentException.class, b::build, "a row is missing");
        assertThrows(IllegalArgumentException.class, () -> b.addRow(new double[] {1}));
        b.addRow(new double[] {0, 1});
        assertEquals(1.0, b.build().p(1, 1));
        assertThrows(IllegalStateException.class, () -> b.addRow(new double[] {0, 1}));
        assertThrows(IndexOutOfBoundsException.class, () -> b.build().p(0, 2));
    }
}
