package io.github.qualmdp.qtree;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.data.TransitionDataset;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

class RewardTreeTest {
    static TransitionDataset data;
    static RewardTree tree;

    @BeforeAll
    static void learn() {
        data = SyntheticLogs.log(20_000, 7);
        tree = RewardTree.learn(data, List.of(), RewardTree.DEFAULT_MAX_CLASSES, J48Options.DEFAULTS);
    }

    @Test
    void defaultRewardVariablesAreTheNumericOnes() {
        assertEquals(List.of("x", "y", "z"), tree.variables());
        assertEquals(3, tree.classes().size());
        assertTrue(tree.qtree().size() >= 5, tree.qtree().toString());
    }

    @Test
    void qtreeAgreesWithJ48On100kRandomPointsAndOnThresholds() {
        QTree q = tree.qtree();
        SplittableRandom rnd = new SplittableRandom(11);
        List<double[]> points = new ArrayList<>();
        for (int i = 0; i < 100_000; i++) {
            points.add(new double[] {rnd.nextDouble(-0.5, 10.5), rnd.nextDouble(-0.5, 10.5), rnd.nextDouble(-0.5, 5.5)});
        }
        int onThreshold = 0;
        for (int v = 0; v < 3; v++) {
            for (double t : q.thresholds(v)) {
                for (double x : new double[] {t, Math.nextDown(t), Math.nextUp(t)}) {
                    for (int k = 0; k < 20; k++) {
                        double[] p = {rnd.nextDouble(10), rnd.nextDouble(10), rnd.nextDouble(5)};
                        p[v] = x;
                        points.add(p);
                        onThreshold++;
                    }
                }
            }
        }
        assertTrue(onThreshold > 0);
        for (double[] p : points) {
            int id = q.lookup(p);
            assertEquals(tree.classify(p), tree.leafClass(id), () -> "point " + Arrays.toString(p) + " in q" + id);
        }
    }

    @Test
    void leafClassesReflectTheObservedRewards() {
        for (QState s : tree.qtree().states()) {
            if (s.count() > 0) {
                int c = tree.leafClass(s.id());
                assertEquals(tree.classes().mean(c), s.reward(), 1e-9, s.toString());
            }
        }
    }

    @Test
    void regionEdgesAreRecoveredWithinATenthOfAMetre() {
        QTree q = tree.qtree();
        double[] xs = q.thresholds(0);
        double[] ys = q.thresholds(1);
        double worst = 0;
        for (int i = 0; i < 4; i++) {
            worst = Math.max(worst, nearest(i < 2 ? xs : ys, i < 2 ? SyntheticLogs.GOAL[i] : SyntheticLogs.GOAL[i]));
            worst = Math.max(worst, nearest(i < 2 ? xs : ys, SyntheticLogs.PIT[i]));
        }
        System.out.println("synthetic log, 20000 rows: worst region-edge distance " + worst + " m");
        for (double e : new double[] {SyntheticLogs.GOAL[0], SyntheticLogs.GOAL[1], SyntheticLogs.PIT[0], SyntheticLogs.PIT[1]}) {
            assertTrue(nearest(xs, e) < 0.1, "x edge " + e + " thresholds " + Arrays.toString(xs));
        }
        for (double e : new double[] {SyntheticLogs.GOAL[2], SyntheticLogs.GOAL[3], SyntheticLogs.PIT[2], SyntheticLogs.PIT[3]}) {
            assertTrue(nearest(ys, e) < 0.1, "y edge " + e + " thresholds " + Arrays.toString(ys));
        }
    }

    static double nearest(double[] ts, double e) {
        return Arrays.stream(ts).map(t -> Math.abs(t - e)).min().orElse(Double.POSITIVE_INFINITY);
    }

    @Test
    void midpointThresholdsLieBetweenDataValuesAndDefaultJ48MovesThemOntoData() {
        double[] xcol = data.columnT(0).clone();
        Arrays.sort(xcol);
        for (double t : tree.qtree().thresholds(0)) {
            assertTrue(Arrays.binarySearch(xcol, t) < 0, "midpoint threshold " + t + " is a data value");
        }
        RewardTree weka = RewardTree.learn(data, List.of("x", "y"), 16, new J48Options(true, 0.25, 2, false, true));
        for (double t : weka.qtree().thresholds(0)) {
            assertTrue(Arrays.binarySearch(xcol, t) >= 0, "split point " + t + " is not a data value");
        }
    }

    @Test
    void singleRewardGivesOneQState() {
        TransitionDataset.Builder b = new TransitionDataset.Builder(SyntheticLogs.SCHEMA, 10);
        for (int i = 0; i < 10; i++) {
            b.add(new double[] {i, i, 0, 1}, 0, new double[] {i, i, 0, 1}, 3.5);
        }
        RewardTree t = RewardTree.learn(b.build(), List.of(), 16, J48Options.DEFAULTS);
        assertNull(t.j48());
        assertEquals(1, t.qtree().size());
        assertEquals(3.5, t.qtree().state(0).reward());
        assertEquals(10, t.qtree().state(0).count());
    }

    @Test
    void badRewardVariablesAreNamed() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> RewardTree.learn(data, List.of("w"), 16, J48Options.DEFAULTS));
        assertTrue(e.getMessage().contains("'w'"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> RewardTree.learn(data, List.of("b"), 16, J48Options.DEFAULTS));
        assertTrue(e.getMessage().contains("not numeric"), e.getMessage());
    }

    @Test
    void j48OptionsAreValidated() {
        assertThrows(IllegalArgumentException.class, () -> new J48Options(false, 1.0, 2, false, false));
        assertThrows(IllegalArgumentException.class, () -> new J48Options(false, 0.25, 0, false, false));
        assertThrows(IllegalArgumentException.class, () -> new J48Options(true, 0.1, 2, false, false));
        RewardTree pruned = RewardTree.learn(data, List.of("x", "y"), 16, new J48Options(false, 0.1, 2, true, true));
        assertTrue(pruned.qtree().size() >= 1);
    }

    @Test
    void rewardClassesBinCloseValuesTogether() {
        double[] r = {0, 0.01, 0.02, 0.02, 5, 5.01, 4.99, 10, 10, 10.02};
        RewardClasses c = RewardClasses.of(r, 3);
        assertEquals(3, c.size());
        assertEquals(c.classOf(0), c.classOf(0.02));
        assertEquals(c.classOf(4.99), c.classOf(5.01));
        assertEquals(c.classOf(10), c.classOf(10.02));
        assertEquals(3, Arrays.stream(r).map(c::classOf).distinct().count());
        assertEquals((5 + 5.01 + 4.99) / 3, c.mean(c.classOf(5)), 1e-12);
        RewardClasses exact = RewardClasses.of(r, 16);
        assertEquals(8, exact.size());
        assertEquals("10.02", exact.names().get(7));
    }

    @Test
    void rewardClassesAreContiguousAndCountAllRows() {
        SplittableRandom rnd = new SplittableRandom(3);
        for (int trial = 0; trial < 50; trial++) {
            int n = 1 + rnd.nextInt(300);
            double[] r = new double[n];
            for (int i = 0; i < n; i++) {
                r[i] = Math.round(rnd.nextGaussian() * 20) / 2.0;
            }
            int k = 1 + rnd.nextInt(8);
            RewardClasses c = RewardClasses.of(r, k);
            assertTrue(c.size() <= k);
            long total = 0;
            for (int i = 0; i < c.size(); i++) {
                total += c.count(i);
                assertTrue(c.min(i) <= c.max(i));
                if (i > 0) {
                    assertTrue(c.max(i - 1) < c.min(i));
                }
            }
            assertEquals(n, total);
            for (double x : r) {
                int ci = c.classOf(x);
                assertTrue(x >= c.min(ci) && x <= c.max(ci));
            }
        }
    }
}
