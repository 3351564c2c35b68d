package io.github.qualmdp.refine;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.QTree;
import io.github.qualmdp.scenario.Rect;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.scenario.Shape;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

import java.util.List;
import java.util.Set;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

/**
 * The wall criterion against the scenario's own geometry: on u-trap and walls-with-gaps every
 * wall split lies on an obstacle (inside the obstacle's extent on that variable, or within one
 * step of it: the band where moves that slip into a face stay put), the refinement finds at least one face per obstacle orientation, and
 * one-goal (no obstacle) gets no wall split.
 */
class WallSplitTest {
    static Refinement walls(String name) {
        Scenario s = Scenarios.load(name);
        World w = new World(s);
        TransitionDataset d = Explorer.explore(w, 20_000, 40, 1L, x -> { });
        LearnOptions o = LearnOptions.defaults(s.discount()).withDomain(
                Box.domain(new double[] {0, 0}, new double[] {10, 10}));
        LearnedModel base = Learner.qualitative(d, o);
        return Refiner.refine(base, d, RefineOptions.defaults().withCriteria(Set.of(Criterion.WALL)));
    }

    /** Whether {@code t} on variable {@code v} (0: x, 1: y) is within {@code tol} of an obstacle's extent. */
    static boolean onObstacle(List<Shape> obstacles, int v, double t, double tol) {
        for (Shape sh : obstacles) {
            Rect r = (Rect) sh;
            double lo = v == 0 ? r.xMin() : r.yMin();
            double hi = v == 0 ? r.xMax() : r.yMax();
            if (t >= lo - tol && t <= hi + tol) {
                return true;
            }
        }
        return false;
    }

    @Test
    void wallSplitsLieOnObstacleFacesOrEnds() {
        for (String name : List.of("u-trap", "walls-with-gaps")) {
            Scenario s = Scenarios.load(name);
            Refinement r = walls(name);
            assertFalse(r.splits().isEmpty(), name);
            boolean sawX = false;
            boolean sawY = false;
            for (Split sp : r.splits()) {
                assertTrue(sp.criterion() == Criterion.WALL, sp.toString());
                int v = sp.variable().startsWith("x") ? 0 : 1;
                sawX |= v == 0;
                sawY |= v == 1;
                assertTrue(onObstacle(s.obstacles(), v, sp.threshold(), s.step() * (1 + 1e-9)), name + ": " + sp);
            }
            assertTrue(sawX && sawY, name + ": " + r.splits());
            Tiling.assertTiles(r.model().abstraction().qtree(), new SplittableRandom(11));
        }
    }

    /** The noise estimate that places wall ends, against the scenario's declared sigma. */
    @Test
    void noiseEstimateMatchesTheScenariosSigma() {
        for (String name : List.of("u-trap", "one-goal")) {
            Scenario s = Scenarios.load(name);
            TransitionDataset d = Explorer.explore(new World(s), 20_000, 40, 1L, x -> { });
            LearnedModel base = Learner.qualitative(d, LearnOptions.defaults(s.discount()).withDomain(
                    Box.domain(new double[] {0, 0}, new double[] {10, 10})));
            double sigma = new Samples(d, base.abstraction().qtree()).noise();
            double want = s.noise().sigma();
            assertTrue(Math.abs(sigma - want) < 0.15 * want, name + ": estimated " + sigma + ", declared " + want);
        }
    }

    /**
     * The moves the gradient criterion counts between q-states, against a count through the
     * Q-tree's own dataset lookup: symmetric, none within a q-state, none for a blocked move.
     */
    @Test
    void movesBetweenQStatesMatchABruteForceCount() {
        Scenario s = Scenarios.load("u-trap");
        TransitionDataset d = Explorer.explore(new World(s), 20_000, 40, 1L, x -> { });
        QTree qt = walls("u-trap").model().abstraction().qtree();
        Samples smp = new Samples(d, qt);
        int[][] m = Gradient.moves(qt, smp, smp.statesAtT(qt));
        int q = qt.size();
        int[][] want = new int[q][q];
        for (int r = 0; r < d.size(); r++) {
            boolean same = true;
            for (int v = 0; v < d.schema().size(); v++) {
                same &= d.valueT(v, r) == d.valueT1(v, r);
            }
            int a = qt.lookup(d, r, false);
            int b = qt.lookup(d, r, true);
            if (!same && a != b) {
                want[a][b]++;
                want[b][a]++;
            }
        }
        int total = 0;
        for (int a = 0; a < q; a++) {
            assertArrayEquals(want[a], m[a], "row " + a);
            assertEquals(0, m[a][a]);
            for (int b = 0; b < q; b++) {
                assertEquals(m[a][b], m[b][a]);
                total += m[a][b];
            }
        }
        assertTrue(total > 0);
    }

    /**
     * A face split goes through the obstacle, not a centimetre in front of it: no q-state of the
     * wall refinement holds free positions on both sides of an obstacle along a band of it at
     * least two steps long (such a sliver lets the model's moves pass the wall).
     */
    @Test
    void noQStateStraddlesAnObstacleFace() {
        for (String name : List.of("u-trap", "walls-with-gaps")) {
            Scenario s = Scenarios.load(name);
            QTree qt = walls(name).model().abstraction().qtree();
            for (var q : qt.states()) {
                Box b = q.box();
                for (Shape sh : s.obstacles()) {
                    Rect r = (Rect) sh;
                    double[] lo = {r.xMin(), r.yMin()};
                    double[] hi = {r.xMax(), r.yMax()};
                    for (int v = 0; v < 2; v++) {
                        int o = 1 - v;
                        double band = Math.min(b.hi(o), hi[o]) - Math.max(b.lo(o), lo[o]);
                        boolean bothSides = b.lo(v) < lo[v] && b.hi(v) > hi[v];
                        assertFalse(bothSides && band >= 2 * s.step(),
                                name + ": " + q.name() + " " + b + " straddles obstacle " + r);
                    }
                }
            }
        }
    }

    @Test
    void noObstacleNoWallSplit() {
        assertTrue(walls("one-goal").splits().isEmpty());
    }
}
