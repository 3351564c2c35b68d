package io.github.qualmdp.qtree;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.files.InvalidInputException;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class QTreeTest {
    static final TransitionDataset DATA = SyntheticLogs.log(5_000, 21);
    static final QTree TREE = RewardTree.learn(DATA, List.of("x", "y"), 16, J48Options.DEFAULTS).qtree();
    static final QTree GRID = QTree.uniformGrid(List.of("x", "y"), new double[] {0, 0}, new double[] {10, 10}, 0.5);

    /** Boxes tile the domain: volumes add up and no two boxes share interior. */
    static void assertTiles(QTree q) {
        double sum = 0;
        for (QState s : q.states()) {
            sum += s.box().volume();
        }
        assertEquals(q.domain().volume(), sum, 1e-9 * q.domain().volume());
        List<QState> st = q.states();
        for (int i = 0; i < st.size(); i++) {
            for (int j = i + 1; j < st.size(); j++) {
                double overlap = 1;
                for (int v = 0; v < q.variables().size(); v++) {
                    double lo = Math.max(st.get(i).box().lo(v), st.get(j).box().lo(v));
                    double hi = Math.min(st.get(i).box().hi(v), st.get(j).box().hi(v));
                    overlap *= Math.max(0, hi - lo);
                }
                assertEquals(0, overlap, 0, st.get(i) + " overlaps " + st.get(j));
            }
        }
    }

    @Test
    void boxesTileTheDomain() {
        assertTiles(TREE);
        assertTiles(GRID);
        assertEquals(TREE.domain(), RewardTree.dataDomain(DATA, new int[] {0, 1}));
    }

    @Provide
    Arbitrary<double[]> points() {
        double[] xs = TREE.thresholds(0);
        double[] ys = TREE.thresholds(1);
        Arbitrary<Double> x = Arbitraries.oneOf(Arbitraries.doubles().between(TREE.domain().lo(0), TREE.domain().hi(0)),
                Arbitraries.of(Arrays.stream(xs).boxed().toList()), Arbitraries.of(TREE.domain().lo(0), TREE.domain().hi(0)));
        Arbitrary<Double> y = Arbitraries.oneOf(Arbitraries.doubles().between(TREE.domain().lo(1), TREE.domain().hi(1)),
                Arbitraries.of(Arrays.stream(ys).boxed().toList()), Arbitraries.of(TREE.domain().lo(1), TREE.domain().hi(1)));
        return Combinators.combine(x, y).as((a, b) -> new double[] {a, b});
    }

    @Property(tries = 2000, seed = "20261214")
    void everyPointOfTheDomainLiesInExactlyTheBoxLookupReturns(@ForAll("points") double[] p) {
        int inside = 0;
        int which = -1;
        for (QState s : TREE.states()) {
            if (s.box().contains(p, TREE.domain())) {
                inside++;
                which = s.id();
            }
        }
        assertEquals(1, inside, Arrays.toString(p));
        assertEquals(TREE.lookup(p), which);
    }

    @Test
    void uniformGridCellsAreHalfOpenBelow() {
        assertEquals(400, GRID.size());
        java.util.SplittableRandom rnd = new java.util.SplittableRandom(5);
        for (int i = 0; i < 20_000; i++) {
            double[] p = {rnd.nextDouble(10), rnd.nextDouble(10)};
            if (i % 4 == 0) {
                p[0] = rnd.nextInt(21) * 0.5;
            }
            if (i % 3 == 0) {
                p[1] = rnd.nextInt(21) * 0.5;
            }
            // cell k on an axis holds (k * 0.5, (k + 1) * 0.5]; the first one is closed at 0
            int cx = Math.max(0, (int) Math.ceil(p[0] / 0.5) - 1);
            int cy = Math.max(0, (int) Math.ceil(p[1] / 0.5) - 1);
            assertEquals(cx * 20 + cy, GRID.lookup(p), Arrays.toString(p));
            assertTrue(GRID.state(GRID.lookup(p)).box().contains(p, GRID.domain()));
        }
        QTree offset = QTree.uniformGrid(List.of("x"), new double[] {-1.2}, new double[] {1.3}, 1.0);
        assertEquals(4, offset.size());
        assertEquals(List.of(-1.0, 0.0, 1.0), Arrays.stream(offset.thresholds(0)).boxed().toList());
        assertEquals(0, offset.lookup(new double[] {-1.0}));
        assertEquals(3, offset.lookup(new double[] {1.0000001}));
        assertTrue(GRID.depth() <= 2 * 5, "balanced: depth " + GRID.depth());
    }

    @Test
    void splitReplacesOneLeafAndRenumbersInTreeOrder() {
        QState s = GRID.state(45);
        double mid = (s.box().lo(1) + s.box().hi(1)) / 2;
        QTree q = GRID.split(45, 1, mid);
        assertEquals(GRID.size() + 1, q.size());
        assertTiles(q);
        java.util.SplittableRandom rnd = new java.util.SplittableRandom(9);
        for (int i = 0; i < 5_000; i++) {
            double[] p = {rnd.nextDouble(10), rnd.nextDouble(10)};
            int old = GRID.lookup(p);
            int now = q.lookup(p);
            if (old < 45) {
                assertEquals(old, now);
            } else if (old > 45) {
                assertEquals(old + 1, now);
            } else {
                assertEquals(p[1] <= mid ? 45 : 46, now);
            }
        }
        assertThrows(IllegalArgumentException.class, () -> GRID.split(45, 1, s.box().hi(1)));
        assertThrows(IllegalArgumentException.class, () -> GRID.split(400, 0, 1));
    }

    @Test
    void withStatisticsCountsRowsAtT() {
        QTree g = GRID.withStatistics(DATA);
        assertEquals(DATA.size(), g.states().stream().mapToInt(QState::count).sum());
        int q = g.lookup(new double[] {8, 8});
        assertEquals(10, g.state(q).reward(), 0);
    }

    @Test
    void jsonRoundTripRestoresAnEqualTree(@TempDir Path dir) throws Exception {
        for (QTree q : List.of(TREE, GRID, GRID.split(3, 0, 0.25))) {
            Path f = dir.resolve("qtree.json");
            QTreeJson.write(q, f, true);
            QTree back = QTreeJson.read(f);
            assertEquals(q, back);
            assertEquals(q.states(), back.states());
        }
        String text = Files.readString(dir.resolve("qtree.json"));
        assertTrue(text.contains("\"threshold\""));
        Files.writeString(dir.resolve("bad.json"), text.replace("\"q1\"", "\"q9\""));
        InvalidInputException e = assertThrows(InvalidInputException.class, () -> QTreeJson.read(dir.resolve("bad.json")));
        assertTrue(e.getMessage().contains("bad.json"), e.getMessage());
    }

    @Test
    void textShowsFullPrecisionThresholdsAndEveryLeaf() {
        String text = QTreeText.format(TREE);
        for (double t : TREE.thresholds(0)) {
            assertTrue(text.contains("x <= " + t) && text.contains("x > " + t), "threshold " + t);
        }
        for (QState s : TREE.states()) {
            assertTrue(text.contains(s.name() + " reward="), s.name());
        }
        assertNotEquals(-1, text.indexOf("Number of q-states: " + TREE.size()));
    }

    @Test
    void constructorRejectsInconsistentLeaves() {
        QNode.Split root = (QNode.Split) GRID.root();
        assertThrows(IllegalArgumentException.class, () -> new QTree(GRID.variables(), GRID.domain(),
                new QNode.Split(root.var(), root.threshold(), root.gt(), root.le())));
    }

    /**
     * A 0.4 m goal among 0 rewards is not a sliver: undoing its splits would spread its reward
     * over a box three times its size. A 5 cm step along a goal's edge whose rewards its sibling
     * also holds goes.
     */
    @Test
    void thinSplitsGoUnlessTheirSideHoldsARewardTheOtherSideDoesNot() {
        Box domain = Box.domain(new double[] {0, 0}, new double[] {10, 10});
        // x <= 6 | 6 < x <= 6.4 (goal, 10) | x > 6.4 (0)
        QNode smallGoal = new QNode.Split(0, 6, QTree.leaf(0, 100),
                new QNode.Split(0, 6.4, QTree.leaf(10, 30), QTree.leaf(0, 200)));
        QTree kept = QTree.of(List.of("x", "y"), domain, smallGoal).withoutThinSplits(0.5);
        assertEquals(3, kept.size(), kept.toString());
        assertEquals(10, kept.states().get(1).reward());
        // a goal y <= 5 whose edge J48 drew at x = 6 with a 5 cm step: 6 < x <= 6.05 holds goal
        // and background, and so does its sibling
        QNode step = new QNode.Split(0, 6.05,
                new QNode.Split(0, 6, new QNode.Split(1, 5, QTree.leaf(10, 300), QTree.leaf(0, 300)),
                        new QNode.Split(1, 5.1, QTree.leaf(10, 3), QTree.leaf(0, 3))),
                new QNode.Split(1, 5, QTree.leaf(10, 200), QTree.leaf(0, 200)));
        QTree pruned = QTree.of(List.of("x", "y"), domain, step).withoutThinSplits(0.5);
        // the step goes; the goal's own split on y stays
        assertEquals(4, pruned.size(), pruned.toString());
        for (QState q : pruned.states()) {
            assertTrue(q.box().hi(0) == 6 || q.box().lo(0) == 6.05 || q.box().hi(0) == 6.05, q.toString());
            assertTrue(q.box().hi(1) == 5 || q.box().lo(1) == 5, q.toString());
        }
    }
}
