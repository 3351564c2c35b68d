package io.github.qualmdp.refine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.QTree;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

/**
 * {@link ObstacleGap} on logs whose positions are given: its probability, the crossing test, repeated positions,
 * a free space that is L-shaped around an obstacle.
 */
class ObstacleGapTest {
    private static final TransitionSchema SCHEMA = new TransitionSchema(
            List.of(StateVariable.numeric("x"), StateVariable.numeric("y")), List.of("left", "right"));

    private static Candidate gap(double[] xs, boolean cross) {
        TransitionDataset.Builder b = new TransitionDataset.Builder(SCHEMA, xs.length);
        for (int i = 0; i < xs.length; i++) {
            double y = (i % 10) / 10.0;
            // a move that stays put (blocked), or one that jumps to the other end across everything
            double x1 = cross && i == 0 ? 1 : xs[i];
            b.add(new double[] {xs[i], y}, i % 2, new double[] {x1, y}, 0);
        }
        TransitionDataset d = b.build();
        QTree t = QTree.uniformGrid(List.of("x", "y"), new double[] {0, 0}, new double[] {1, 1}, 1);
        Samples smp = new Samples(d, t);
        int[] rows = new int[xs.length];
        for (int r = 0; r < rows.length; r++) {
            rows[r] = r;
        }
        return ObstacleGap.gap(0, t.state(0).box(), rows, smp, 0.05);
    }

    /** 800 positions drawn evenly over [0, 4] x [0, 2] outside {@code walls} (x0, x1, y0, y1), every move blocked. */
    private static Samples spread(double[][] walls, List<Integer> rowsOut) {
        TransitionDataset.Builder b = new TransitionDataset.Builder(SCHEMA, 800);
        SplittableRandom rnd = new SplittableRandom(7);
        for (int r = 0; r < 800; ) {
            double x = 4 * rnd.nextDouble();
            double y = 2 * rnd.nextDouble();
            boolean inside = false;
            for (double[] w : walls) {
                inside |= x > w[0] && x < w[1] && y > w[2] && y < w[3];
            }
            if (!inside) {
                b.add(new double[] {x, y}, r % 2, new double[] {x, y}, 0);
                rowsOut.add(r++);
            }
        }
        QTree t = QTree.uniformGrid(List.of("x", "y"), new double[] {0, 0}, new double[] {4, 2}, 4);
        return new Samples(b.build(), t);
    }

    /**
     * A U's corner: its arm x 1..1.2 above y 1.1 and its bottom wall y 0.9..1.1 right of x 1. The
     * column left of the arm fills the wall's band in y and the strip below fills the arm's band in
     * x, so no band is empty; cut at the arm's face (or the wall's), one side's samples leave the
     * band of the other obstacle. With no obstacle, no cut leaves a band.
     */
    @Test
    void anLShapedFreeSpaceIsCutWhereOneSideLeavesAGap() {
        Box box = Box.domain(new double[] {0, 0}, new double[] {4, 2});
        List<Integer> rows = new ArrayList<>();
        Samples smp = spread(new double[][] {{1, 1.2, 1.1, 2}, {1, 4, 0.9, 1.1}}, rows);
        int[] rs = rows.stream().mapToInt(Integer::intValue).toArray();
        assertNull(ObstacleGap.gap(0, box, rs, smp, 0.05), "no band is empty across the whole box");
        Candidate c = ObstacleGap.cutThenGap(0, box, rs, smp, 0.05);
        assertNotNull(c);
        // x: the column (x < 1) on one side, the arm (1..1.2) holds the cut; y: the strip below
        // (y < 0.9) on one side, the wall (0.9..1.1) holds it; a cut far from both leaves no gap
        assertTrue(c.var() == 0 ? c.threshold() > 0.9 && c.threshold() < 1.2
                : c.threshold() > 0.8 && c.threshold() < 1.2, "in the arm or the wall: " + c);
        rows.clear();
        Samples open = spread(new double[0][], rows);
        assertNull(ObstacleGap.cutThenGap(0, box, rows.stream().mapToInt(Integer::intValue).toArray(), open, 0.05));
    }

    /** The criterion proposes the cut for the L-shaped box, and the plain gap once the cut is made. */
    @Test
    void theCriterionSplitsAnLShapedBoxIntoPiecesWithoutAnObstacleInside() {
        List<Integer> rows = new ArrayList<>();
        Samples smp = spread(new double[][] {{1, 1.2, 1.1, 2}, {1, 4, 0.9, 1.1}}, rows);
        QTree qt = QTree.uniformGrid(List.of("x", "y"), new double[] {0, 0}, new double[] {4, 2}, 4);
        ObstacleGap crit = new ObstacleGap(0.05);
        for (int round = 0; round < 6; round++) {
            List<Candidate> cs = crit.propose(Round.of(qt, null, smp, 1, 0));
            if (cs.isEmpty()) {
                break;
            }
            qt = Refiner.apply(qt, cs, round + 1, new ArrayList<>());
        }
        // the inside of the U (x > 1.2, y > 1.1) and the rest of the free space are not connected
        int[] state = smp.statesAtT(qt);
        boolean[][] holds = new boolean[qt.size()][2];
        for (int r : rows) {
            boolean inside = smp.t[0][r] > 1.2 && smp.t[1][r] > 1.1;
            holds[state[r]][inside ? 1 : 0] = true;
        }
        for (int q = 0; q < qt.size(); q++) {
            assertFalse(holds[q][0] && holds[q][1], qt.state(q) + " holds the U's inside and its outside");
        }
    }

    @Test
    void anEmptyBandIsSplitAtItsMiddleWithItsProbabilityAsGain() {
        // 20 positions evenly over [0, 0.35] and 20 over [0.65, 1.0]: a gap of 0.3 in a range of 1
        // (p = 39 x 0.7^38 = 5e-5); a gap of 0.2 would have p = 8e-3, above the significance
        double[] xs = new double[40];
        for (int i = 0; i < 20; i++) {
            xs[i] = 0.35 * i / 19;
            xs[20 + i] = 0.65 + 0.35 * i / 19;
        }
        Candidate c = gap(xs, false);
        assertNotNull(c);
        assertEquals(0, c.var());
        assertEquals(0.5, c.threshold(), 1e-12);
        double p = 39 * Math.pow(1 - 0.3, 38);
        assertEquals(-Math.log10(p), c.gain(), 1e-9);
        assertNull(gap(xs, true), "a move crosses the band: no obstacle there");
    }

    @Test
    void evenlySpreadPositionsLeaveNoGap() {
        double[] xs = new double[40];
        for (int i = 0; i < xs.length; i++) {
            xs[i] = i / 39.0;
        }
        assertNull(gap(xs, false));
    }

    @Test
    void allPositionsOfASideAtOnePointGiveTheLargestFiniteGain() {
        // a robot pressed against both faces of a wall: every sample at x = 0.2 or x = 0.8
        double[] xs = new double[12];
        for (int i = 0; i < xs.length; i++) {
            xs[i] = i < 6 ? 0.2 : 0.8;
        }
        Candidate c = gap(xs, false);
        assertNotNull(c);
        assertEquals(0.5, c.threshold(), 1e-12);
        assertTrue(Double.isFinite(c.gain()) && c.gain() == Double.MAX_VALUE, "gain " + c.gain());
    }
}
