package io.github.qualmdp.eval;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.mdp.FlatMdp;
import io.github.qualmdp.mdp.Solution;
import io.github.qualmdp.mdp.Sweep;
import io.github.qualmdp.mdp.ValueIteration;
import io.github.qualmdp.mdp.ValueIterationOptions;
import io.github.qualmdp.scenario.Area;
import io.github.qualmdp.scenario.Exploration;
import io.github.qualmdp.scenario.Noise;
import io.github.qualmdp.scenario.Point;
import io.github.qualmdp.scenario.Rect;
import io.github.qualmdp.scenario.Region;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Shape;
import io.github.qualmdp.sim.World;

import java.util.List;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

/**
 * The oracle's grid model against the simulator it stands for, and its matrix-free solver against
 * the explicit flat MDP of the same transitions.
 */
class OracleGridTest {
    /**
     * A 2 m x 1.5 m world whose cells (6 cm) do not divide the area (the last column and row are
     * narrower) nor the step (0.25 m), with a goal, a pit and a wall.
     */
    static Scenario small(List<Shape> obstacles) {
        return new Scenario("small", "", new Area(0, 2, 0, 1.5), 0.25, new Noise(0.2, 0.04), new Point(0.1, 0.1), 0,
                List.of(new Region("goal", new Rect(1.6, 2, 1.1, 1.5), 10),
                        new Region("pit", new Rect(0.8, 1.1, 0.5, 0.8), -10)),
                obstacles, true, 0.9, Exploration.defaults());
    }

    static final double CELL = 0.06;
    static final List<Shape> WALL = List.of(new Rect(1.3, 1.35, 0, 1.0));

    /** The model's row (cell, action) against the end cells of many simulated moves from uniform starts in the cell. */
    private static double totalVariation(OracleGrid g, World w, int cell, int action, int moves, long seed) {
        SplittableRandom rng = new SplittableRandom(seed);
        int ix = cell / g.ny;
        int iy = cell % g.ny;
        double lx = g.x0 + ix * g.cell;
        double ly = g.y0 + iy * g.cell;
        double hx = Math.min(w.scenario().area().xMax(), lx + g.cell);
        double hy = Math.min(w.scenario().area().yMax(), ly + g.cell);
        double[] freq = new double[g.states()];
        double[] next = new double[2];
        for (int k = 0; k < moves; k++) {
            double px;
            double py;
            do {
                px = lx + rng.nextDouble() * (hx - lx);
                py = ly + rng.nextDouble() * (hy - ly);
            } while (!w.isFree(px, py));
            w.move(px, py, action, rng, next);
            freq[OracleGrid.index(next[0], next[1], g.x0, g.y0, g.cell, g.nx, g.ny)] += 1.0 / moves;
        }
        OracleGrid.Row row = g.transitions(cell, action);
        double sum = 0;
        for (double p : row.probabilities()) {
            sum += p;
        }
        assertEquals(1.0, sum, 1e-12, "row sums to 1");
        double[] model = new double[g.states()];
        for (int i = 0; i < row.successors().length; i++) {
            model[row.successors()[i]] = row.probabilities()[i];
        }
        double tv = 0;
        for (int c = 0; c < g.states(); c++) {
            tv += Math.abs(model[c] - freq[c]) / 2;
        }
        return tv;
    }

    @Test
    void theExactRowsAreTheSimulatorsDistribution() {
        Scenario s = small(List.of());
        World w = new World(s);
        OracleGrid g = OracleGrid.estimate(s, w, CELL, 16, 7L);
        assertEquals(34, g.nx);
        assertEquals(25, g.ny);
        assertEquals(0, g.explicitRows(), "no obstacle: every row is exact");
        int interior = 15 * g.ny + 12;
        int corner = (g.nx - 1) * g.ny + g.ny - 1; // narrower cells, moves clipped on both axes
        int lowEdge = 3 * g.ny;
        // 200,000 moves: the sampling error of the total variation is about 0.01 over ~30 end cells
        for (int a = 0; a < 4; a++) {
            for (int c : new int[] {interior, corner, lowEdge}) {
                double tv = totalVariation(g, w, c, a, 200_000, 11 + c + a);
                assertTrue(tv < 0.02, "cell " + c + " action " + a + ": total variation " + tv);
            }
        }
        // the same comparison is sensitive: a model of a world with twice the noise is far off
        World noisier = new World(new Scenario("n", "", s.area(), s.step(), new Noise(0.2, 0.08), s.start(), 0,
                s.regions(), s.obstacles(), true, 0.9, s.exploration()));
        assertTrue(totalVariation(g, noisier, interior, World.RIGHT, 200_000, 3) > 0.1);
    }

    @Test
    void movesThatCanMeetAWallAreSampledAndTheRestAreExact() {
        Scenario s = small(WALL);
        World w = new World(s);
        OracleGrid g = OracleGrid.estimate(s, w, CELL, 4000, 7L);
        int nearLeft = (int) (1.2 / CELL) * g.ny + 5; // x 1.2-1.26, the wall at 1.3
        int far = 2 * g.ny + 20;
        assertTrue(java.util.Arrays.binarySearch(g.explicit[World.RIGHT].cells, nearLeft) >= 0);
        assertTrue(java.util.Arrays.binarySearch(g.explicit[World.RIGHT].cells, far) < 0);
        assertTrue(g.explicitRows() < 4 * g.states() / 2, "only cells near the wall: " + g.explicitRows());
        // a move right from next to the wall is blocked: the robot stays in its cell
        OracleGrid.Row row = g.transitions(nearLeft, World.RIGHT);
        int self = java.util.Arrays.binarySearch(row.successors(), nearLeft);
        assertTrue(self >= 0 && row.probabilities()[self] > 0.75, "blocked moves stay");
        // sampled rows (4000 moves) and exact rows both match the simulator
        for (int c : new int[] {nearLeft, far}) {
            for (int a = 0; a < 4; a++) {
                double tv = totalVariation(g, w, c, a, 100_000, 5 + a);
                assertTrue(tv < 0.06, "cell " + c + " action " + a + ": total variation " + tv);
            }
        }
    }

    /** A 1.5 m x 1.2 m world of whole 5 cm cells and 0.25 m moves (5 cells): translation-invariant away from the wall. */
    static Scenario uniform() {
        return new Scenario("uniform", "", new Area(0, 1.5, 0, 1.2), 0.25, new Noise(0.1, 0.05), new Point(0.1, 0.1),
                0, List.of(new Region("goal", new Rect(1.2, 1.5, 0.9, 1.2), 10),
                        new Region("pit", new Rect(0.6, 0.8, 0.4, 0.6), -10)),
                List.of(new Rect(1.0, 1.05, 0, 0.8)), true, 0.9, Exploration.defaults());
    }

    @Test
    void theStencilSolverAgreesWithValueIterationOnTheExplicitMatrix() {
        Scenario general = small(WALL);
        OracleGrid g = OracleGrid.estimate(general, new World(general), CELL, 32, 7L);
        assertEquals(null, g.unit, "cells of 6 cm: per-position kernels");
        agree(general, g);
        Scenario uniform = uniform();
        OracleGrid u = OracleGrid.estimate(uniform, new World(uniform), 0.05, 32, 7L);
        assertTrue(u.unit != null && u.shiftCells == 5, "whole cells and a step of 5 cells: one kernel");
        assertTrue(u.explicitRows() > 0);
        agree(uniform, u);
    }

    private static void agree(Scenario s, OracleGrid g) {
        double threshold = Oracle.stopThreshold(s.discount());
        StencilIteration.Result stencil = StencilIteration.solve(g, s.discount(), threshold, 100_000, 2);
        FlatMdp flat = g.toFlatMdp(World.ACTIONS);
        Solution ref = ValueIteration.solve(flat, ValueIterationOptions.defaults().withGamma(s.discount())
                .withEpsilon(Oracle.EPSILON).withSweep(Sweep.JACOBI));
        assertEquals(ref.iterations(), stencil.iterations(), "the same Jacobi iterates");
        double[] v = stencil.values();
        double max = 0;
        for (int c = 0; c < v.length; c++) {
            max = Math.max(max, Math.abs(ref.value(c)));
            // the same operator, summed in another order: equal to rounding
            assertEquals(ref.value(c), v[c], 1e-9, "cell " + c);
        }
        assertTrue(max > 10, "the goal is worth something: " + max);
        int differ = 0;
        for (int c = 0; c < v.length; c++) {
            if (ref.action(c) != stencil.policy()[c]) {
                differ++;
                // only near-ties may differ: both actions within rounding of each other
                double[] q = qValues(flat, ref.values(), s.discount(), c);
                assertEquals(q[ref.action(c)], q[stencil.policy()[c]], 1e-9, "cell " + c);
            }
        }
        assertTrue(differ < v.length / 100, differ + " policy differences");
    }

    private static double[] qValues(FlatMdp m, double[] v, double gamma, int s) {
        double[] q = new double[m.actionCount()];
        for (int a = 0; a < q.length; a++) {
            int[] succ = m.successors(s, a);
            double[] p = m.probabilities(s, a);
            double sum = 0;
            for (int k = 0; k < succ.length; k++) {
                sum += p[k] * v[succ[k]];
            }
            q[a] = m.reward(s) + gamma * sum;
        }
        return q;
    }

    @Test
    void theResultDoesNotDependOnTheThreadCountOrTheRun() {
        Scenario s = small(WALL);
        World w = new World(s);
        Oracle one = Oracle.solve(s, w, s.discount(), new Oracle.Options(CELL, 16, 3L), 1);
        Oracle three = Oracle.solve(s, w, s.discount(), new Oracle.Options(CELL, 16, 3L), 3);
        Oracle again = Oracle.solve(s, w, s.discount(), new Oracle.Options(CELL, 16, 3L), 3);
        double[] v1 = new double[one.states()];
        double[] v3 = new double[one.states()];
        double[] va = new double[one.states()];
        int[] p1 = new int[one.states()];
        int[] p3 = new int[one.states()];
        int i = 0;
        for (int ix = 0; ix < one.shape()[0]; ix++) {
            for (int iy = 0; iy < one.shape()[1]; iy++) {
                double x = (ix + 0.5) * CELL;
                double y = (iy + 0.5) * CELL;
                v1[i] = one.value(x, y);
                v3[i] = three.value(x, y);
                va[i] = again.value(x, y);
                p1[i] = one.act(new double[] {x, y});
                p3[i] = three.act(new double[] {x, y});
                i++;
            }
        }
        assertArrayEquals(v1, v3, 0.0);
        assertArrayEquals(v3, va, 0.0);
        assertArrayEquals(p1, p3);
        assertEquals(one.iterations(), three.iterations());
    }
}
