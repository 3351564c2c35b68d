package io.github.qualmdp.refine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.qtree.QTree;

import java.util.List;

import org.junit.jupiter.api.Test;

/** {@link ObstacleGap} on logs whose positions are given: its probability, the crossing test, repeated positions. */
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
