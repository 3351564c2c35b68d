package io.github.qualmdp.bn;

import io.github.qualmdp.data.DiscreteDataset;
import io.github.qualmdp.data.DiscreteVariable;
import io.github.qualmdp.data.WekaSupport;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import weka.classifiers.bayes.net.BIFReader;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** Two-stage DBNs: structure on synthetic qualified data, CPT rules, XML BIF through Weka. */
class DbnLearnerTest {
    private static final DiscreteDataset SYNTH = SyntheticQualifiedData.generate(5000, 20, new SplittableRandom(11));

    @Test
    void qAtTPlusOneDependsOnQAtTAndTheSliceTHasNoParents() {
        DbnLearner.Learned learned = new DbnLearner().learnDetailed("right", SYNTH);
        Dbn dbn = learned.dbn();
        int[] qParents = dbn.parentsOf(0);
        assertTrue(java.util.Arrays.stream(qParents).anyMatch(p -> p == 0), "Q_t among Q_t1's parents");
        for (int v = 0; v < 3; v++) {
            assertEquals(0, learned.structure().parentsOf(v).length, "t node " + v + " has no parents");
        }
        assertTrue(java.util.Arrays.stream(dbn.parentsOf(2)).anyMatch(p -> p == 2), "boundY_t among boundY_t1's parents");
        for (Cpt cpt : dbn.cpts()) {
            assertRowsSumToOne(cpt);
        }
    }

    @Test
    void defaultPriorNeverMovesMassToValuesNotSeenAfterAConfiguration() {
        Dbn dbn = new DbnLearner().learn("right", SYNTH);
        Cpt q = dbn.cptOf(0);
        CountTable counts = CountTable.count(SYNTH, 3, q.parents());
        for (int j = 0; j < q.rows(); j++) {
            if (counts.rowTotal(j) == 0) {
                continue;
            }
            for (int k = 0; k < q.cardinality(); k++) {
                assertEquals(counts.count(j, k) == 0, q.p(j, k) == 0.0, "row " + j + " value " + k);
            }
        }
    }

    /** Q_t1 copies Q_t; Q_t never takes its value 3, so configuration Q_t = 3 is unseen. */
    private static DiscreteDataset persistence() {
        DiscreteVariable q = RandomData.variable("Q_t", 4);
        DiscreteVariable d = RandomData.variable("d_t", 2);
        int[] qt = {0, 0, 1, 1, 2, 2, 2, 0, 1, 2, 0, 1};
        int[] dt = {0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1};
        int[] dt1 = {0, 1, 0, 1, 0, 1, 0, 0, 0, 1, 0, 1};
        return new DiscreteDataset(List.of(q, d, q.renamed("Q_t1"), d.renamed("d_t1")),
                new int[][] {qt, dt, qt.clone(), dt1});
    }

    /**
     * A fine partition from few samples: 30 q-states, 45 rows, the next q-state one of three drawn
     * at random whatever the q-state at t, so that the counts favour no Q_t parent of Q_t1.
     */
    private static DiscreteDataset sparseFinePartition() {
        SplittableRandom rnd = new SplittableRandom(5);
        DiscreteVariable q = RandomData.variable("Q_t", 30);
        DiscreteVariable d = RandomData.variable("d_t", 2);
        int n = 45;
        int[][] cols = new int[4][n];
        for (int row = 0; row < n; row++) {
            cols[0][row] = rnd.nextInt(30);
            cols[1][row] = rnd.nextInt(2);
            cols[2][row] = rnd.nextInt(3);
            cols[3][row] = rnd.nextInt(4) == 0 ? 1 - cols[1][row] : cols[1][row];
        }
        return new DiscreteDataset(List.of(q, d, q.renamed("Q_t1"), d.renamed("d_t1")), cols);
    }

    @Test
    void positionParentKeepsQtAsAParentOfQt1WhereTheCountsAloneDropIt() {
        DiscreteDataset data = sparseFinePartition();
        K2Options opt = K2Options.defaults();
        DbnLearner.Learned k2 = new DbnLearner(opt, CptPrior.defaults()).learnDetailed("a", data);
        DbnLearner.Learned kept = new DbnLearner(opt, CptPrior.defaults(), true).learnDetailed("a", data);
        assertFalse(java.util.Arrays.stream(k2.dbn().parentsOf(0)).anyMatch(p -> p == 0),
                "the counts alone should drop Q_t: " + java.util.Arrays.toString(k2.dbn().parentsOf(0)));
        assertEquals(0, kept.structure().parentsOf(2)[0], "Q_t is Q_t1's first parent");
        // the rows of Q_t1 are its counts given Q_t: a row seen once is that one value
        Cpt q1 = kept.dbn().cptOf(0);
        assertArrayEquals(new int[] {0}, q1.parents());
        for (int row = 0; row < data.rows(); row++) {
            int qt = data.column(0)[row];
            long seen = java.util.stream.IntStream.range(0, data.rows()).filter(r -> data.column(0)[r] == qt).count();
            if (seen == 1) {
                assertEquals(1.0, q1.p(qt, data.column(2)[row]), 1e-12, "Q_t = " + qt);
            }
        }
        // nothing else changes: the t slice has no parents, d_t1 keeps K2's parents
        for (int v = 0; v < 2; v++) {
            assertEquals(0, kept.structure().parentsOf(v).length);
        }
        assertArrayEquals(k2.structure().parentsOf(3), kept.structure().parentsOf(3));
        assertEquals(k2.dbn().cptOf(1), kept.dbn().cptOf(1)); // the whole table, bit for bit
        assertTrue(new DbnLearner(opt, CptPrior.defaults(), true).positionParent());
        assertFalse(new DbnLearner().positionParent());
        // u = 0 leaves no room for it
        DbnLearner none = new DbnLearner(opt.withMaxParents(0), CptPrior.defaults(), true);
        assertEquals(0, none.learn("a", data).parentsOf(0).length);
    }

    @Test
    void unseenConfigurationsGetTheMarginalOrStay() {
        DiscreteDataset data = persistence();
        K2Options opt = new K2Options(null, 1, Score.cooperHerskovits());
        for (CptPrior.Support support : CptPrior.Support.values()) {
            CptPrior marginal = new CptPrior(0.5, support, CptPrior.Unseen.MARGINAL);
            Dbn dbn = new DbnLearner(opt, marginal).learn("a", data);
            Cpt q1 = dbn.cptOf(0);
            assertArrayEquals(new int[] {0}, q1.parents());
            // marginal of Q_t1: counts [4, 4, 4, 0]
            double[] expected = support == CptPrior.Support.SEEN
                    ? new double[] {1.0 / 3, 1.0 / 3, 1.0 / 3, 0}
                    : new double[] {4.5 / 14, 4.5 / 14, 4.5 / 14, 0.5 / 14};
            assertArrayEquals(expected, q1.distribution(3), 1e-15);
            // a seen row: 4 copies of value 1
            double[] seen1 = support == CptPrior.Support.SEEN ? new double[] {0, 1, 0, 0}
                    : new double[] {0.5 / 6, 4.5 / 6, 0.5 / 6, 0.5 / 6};
            assertArrayEquals(seen1, q1.distribution(1), 1e-15);
            Dbn stay = new DbnLearner(opt, new CptPrior(0.5, support, CptPrior.Unseen.STAY)).learn("a", data);
            assertArrayEquals(new double[] {0, 0, 0, 1}, stay.cptOf(0).distribution(3), 0.0);
            for (Cpt cpt : stay.cpts()) {
                assertRowsSumToOne(cpt);
            }
        }
    }

    @Test
    void stayFallsBackToTheMarginalWhenTheTCopyIsNoParent() {
        DiscreteDataset data = persistence();
        // d_t1 given Q_t only (its t copy d_t is no parent): unseen Q_t = 3 gets d_t1's marginal
        Cpt c = CptEstimator.estimate(data, 3, new int[] {0}, new CptPrior(0, CptPrior.Support.SEEN,
                CptPrior.Unseen.STAY), 1);
        assertArrayEquals(new double[] {7.0 / 12, 5.0 / 12}, c.distribution(3), 1e-15);
        // an empty data set: every row unseen, marginal undefined: uniform
        DiscreteDataset empty = new DiscreteDataset(data.variables(), new int[][] {{}, {}, {}, {}});
        Dbn dbn = new DbnLearner().learn("a", empty);
        for (Cpt cpt : dbn.cpts()) {
            assertRowsSumToOne(cpt);
            assertEquals(1.0 / cpt.cardinality(), cpt.p(0, 0), 0.0);
        }
    }

    @Test
    void allSupportMatchesWekasSimpleEstimatorOnSeenRows() throws Exception {
        DiscreteDataset d = RandomData.draw(new SplittableRandom(5), 5, 4, 800);
        WekaK2 weka = WekaK2.run(d, new int[] {0, 1, 2, 3, 4}, 2);
        CptPrior all = new CptPrior(0.5, CptPrior.Support.ALL, CptPrior.Unseen.MARGINAL);
        for (int v = 0; v < 5; v++) {
            Cpt ours = CptEstimator.estimate(d, v, weka.parents[v], all, -1);
            CountTable counts = CountTable.count(d, v, weka.parents[v]);
            for (int j = 0; j < ours.rows(); j++) {
                if (counts.rowTotal(j) == 0) {
                    continue;
                }
                for (int k = 0; k < ours.cardinality(); k++) {
                    assertEquals(weka.net.getProbability(v, j, k), ours.p(j, k), 1e-12, "node " + v + " row " + j);
                }
            }
        }
    }

    @Test
    void bifRoundTripThroughWekasReader(@TempDir Path dir) throws Exception {
        // names that need escaping
        List<DiscreteVariable> vars = new ArrayList<>();
        String[] names = {"Q<t>", "bound&X_t", "b'Y\"_t", "Q<t1>", "bound&X_t1", "b'Y\"_t1"};
        for (int v = 0; v < 6; v++) {
            DiscreteVariable orig = SYNTH.variable(v);
            List<String> vals = new ArrayList<>(orig.values());
            vals.set(0, vals.get(0) + " & <lo>");
            vars.add(new DiscreteVariable(names[v], vals));
        }
        DiscreteDataset renamed = new DiscreteDataset(vars, SYNTH.columns());
        Dbn dbn = new DbnLearner(K2Options.defaults(), new CptPrior(0.5, CptPrior.Support.SEEN,
                CptPrior.Unseen.STAY)).learn("right", renamed);
        Path file = BifWriter.write(dbn, dir, false);
        assertEquals("dbn-right.xml", file.getFileName().toString());
        assertThrows(io.github.qualmdp.files.InvalidInputException.class, () -> BifWriter.write(dbn, dir, false));
        WekaSupport.init();
        BIFReader reader = new BIFReader().processFile(file.toString());
        assertEquals(6, reader.getNrOfNodes());
        for (int v = 0; v < 6; v++) {
            assertEquals(names[v], reader.getNodeName(v));
            assertEquals(vars.get(v).values().get(0), reader.getNodeValue(v, 0));
            int[] parents = v < 3 ? new int[0] : dbn.parentsOf(v - 3);
            assertEquals(parents.length, reader.getNrOfParents(v), "parents of " + names[v]);
            for (int i = 0; i < parents.length; i++) {
                assertEquals(parents[i], reader.getParent(v, i));
            }
            int r = vars.get(v).cardinality();
            int rows = reader.getParentCardinality(v);
            for (int j = 0; j < rows; j++) {
                for (int k = 0; k < r; k++) {
                    double expected = v < 3 ? 1.0 / r : dbn.cptOf(v - 3).p(j, k);
                    assertEquals(expected, reader.getProbability(v, j, k), 1e-12, names[v] + " row " + j);
                }
            }
        }
        assertFalse(Files.readString(file).contains("Q<t>"));
    }

    @Test
    void bifRejectsUnsafeNames() {
        DiscreteDataset data = persistence();
        Dbn dbn = new DbnLearner().learn("a", data);
        assertThrows(IllegalArgumentException.class, () -> BifWriter.fileName("up/down"));
        List<DiscreteVariable> vars = new ArrayList<>(dbn.nodes());
        vars.set(1, vars.get(1).renamed(" d_t"));
        Dbn bad = new Dbn("a", vars, 2, dbn.cpts());
        assertThrows(IllegalArgumentException.class, () -> BifWriter.toXml(bad));
        vars.set(1, vars.get(3)); // d_t1 twice
        Dbn dup = new Dbn("a", vars, 2, dbn.cpts());
        assertThrows(IllegalArgumentException.class, () -> BifWriter.toXml(dup));
    }

    @Test
    void learnerValidatesItsInput() {
        assertThrows(IllegalArgumentException.class, () -> new DbnLearner(
                K2Options.defaults().withOrdering(new int[] {1, 0, 2, 3}), CptPrior.defaults()));
        DiscreteDataset odd = new DiscreteDataset(List.of(RandomData.variable("a", 2)), new int[][] {{0, 1}});
        assertThrows(IllegalArgumentException.class, () -> new DbnLearner().learn("a", odd));
        assertThrows(IllegalArgumentException.class, () -> new CptPrior(-1, CptPrior.Support.SEEN, CptPrior.Unseen.STAY));
        assertEquals(new CptPrior(0.25, CptPrior.Support.ALL, CptPrior.Unseen.STAY), CptPrior.parse("all:0.25:stay"));
        assertEquals(CptPrior.defaults(), CptPrior.parse(CptPrior.defaults().label()));
        assertThrows(IllegalArgumentException.class, () -> CptPrior.parse("some:1"));
    }

    private static void assertRowsSumToOne(Cpt cpt) {
        for (int j = 0; j < cpt.rows(); j++) {
            double s = 0;
            for (int k = 0; k < cpt.cardinality(); k++) {
                double p = cpt.p(j, k);
                assertTrue(p >= 0 && p <= 1, "probability " + p);
                s += p;
            }
            assertEquals(1.0, s, 1e-12, "row " + j + " of " + cpt);
        }
    }
}
