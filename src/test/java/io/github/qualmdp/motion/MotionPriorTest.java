package io.github.qualmdp.motion;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.bn.Cpt;
import io.github.qualmdp.bn.Dbn;
import io.github.qualmdp.bn.DbnLearner;
import io.github.qualmdp.data.DiscreteVariable;
import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.qtree.Abstraction;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.QTree;
import io.github.qualmdp.qtree.QualifiedDataset;
import io.github.qualmdp.scenario.Area;
import io.github.qualmdp.scenario.Exploration;
import io.github.qualmdp.scenario.Noise;
import io.github.qualmdp.scenario.Point;
import io.github.qualmdp.scenario.Rect;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Shape;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import java.util.stream.IntStream;
import java.util.stream.LongStream;

import org.junit.jupiter.api.Test;

/**
 * The motion prior's CPT of {@code Q_t1} on a 5 x 5 grid of 2 m cells over 10 m x 10 m, against the
 * mix {@code (N_k + κ p_k) / (N + κ)} with counts and landing frequencies computed here from the
 * log (in closed form for a log whose moves are exactly 0.5 m, by moving every position by every
 * displacement otherwise), and against a wall that the prior must not pass.
 */
class MotionPriorTest {
    static final double CELL = 2;
    static final double[] LO = {0, 0};
    static final double[] HI = {10, 10};
    /** Enough positions and displacements that the prior takes all the log has. */
    static final int ALL = 1_000_000;

    /** The log, its grid, abstraction and qualification, and K2's DBN of each action. */
    record Fit(TransitionDataset data, QTree qt, Abstraction ab, QualifiedDataset qd, List<DbnLearner.Learned> dbns) {
        List<DbnLearner.Learned> apply(MotionPrior m) {
            return m.apply(dbns, data, ab, qd);
        }
    }

    static Fit fit(TransitionDataset data) {
        QTree qt = QTree.uniformGrid(List.of("x", "y"), LO, HI, CELL);
        Abstraction ab = Abstraction.build(data, qt, List.of());
        QualifiedDataset qd = ab.qualify(data);
        LearnOptions o = LearnOptions.defaults(0.9);
        DbnLearner k2 = new DbnLearner(o.k2(), o.prior());
        List<String> actions = data.schema().actions();
        List<DbnLearner.Learned> dbns = IntStream.range(0, actions.size())
                .mapToObj(a -> k2.learnDetailed(actions.get(a), qd.forAction(a))).toList();
        return new Fit(data, qt, ab, qd, dbns);
    }

    static Scenario scenario(List<Shape> obstacles, Noise noise, boolean bounds) {
        return new Scenario("test", "", new Area(0, 10, 0, 10), 0.5, noise, new Point(0.01, 0.01), 0, List.of(),
                obstacles, bounds, 0.9, Exploration.defaults());
    }

    /** {@code n} transitions of an open world with bound sensors and almost no noise (seed 2). */
    static TransitionDataset openWithSensors(int n) {
        return Explorer.explore(new World(scenario(List.of(), new Noise(0, 0.01), true)), n, 40, 2L, null);
    }

    /**
     * {@code n} moves of exactly 0.5 m (no slip, no noise) from positions uniform over the area,
     * each with an action whose move stays inside it: no move is blocked.
     */
    static TransitionDataset exactLog(int n, long seed) {
        TransitionSchema schema = new TransitionSchema(List.of(StateVariable.numeric("x"), StateVariable.numeric("y")),
                World.ACTIONS);
        TransitionDataset.Builder b = new TransitionDataset.Builder(schema, n);
        SplittableRandom rng = new SplittableRandom(seed);
        while (b.size() < n) {
            double x = 10 * rng.nextDouble();
            double y = 10 * rng.nextDouble();
            int a = rng.nextInt(4);
            double[] u = World.unit(a);
            double x1 = x + 0.5 * u[0];
            double y1 = y + 0.5 * u[1];
            if (x1 >= 0 && x1 <= 10 && y1 >= 0 && y1 <= 10) {
                b.add(new double[] {x, y}, a, new double[] {x1, y1}, 0);
            }
        }
        return b.build();
    }

    /** The grid column (or row) of coordinate {@code c}: cells are (k c, (k+1) c], the first closed at 0. */
    static int cellOf(double c) {
        return c <= 0 ? 0 : (int) Math.ceil(c / CELL) - 1;
    }

    /** The q-state of grid cell (column i, row j). */
    static int qState(QTree qt, int i, int j) {
        return qt.lookup(new double[] {(i + 0.5) * CELL, (j + 0.5) * CELL});
    }

    /**
     * K2's DBNs of {@code f} with action {@code a}'s CPT of {@code Q_t1} replaced by one given
     * {@code Q_t} and {@code boundX_t} (uniform rows: every row the prior leaves keeps them).
     */
    static List<DbnLearner.Learned> withBoundXParent(Fit f, int a) {
        int slice = f.qd().factors().size();
        int r = f.qt().size();
        Dbn k2 = f.dbns().get(a).dbn();
        List<Cpt> cpts = new ArrayList<>(k2.cpts());
        double[] uniform = new double[r * 3 * r];
        Arrays.fill(uniform, 1.0 / r);
        cpts.set(0, new Cpt(slice, new int[] {0, 1}, new int[] {r, 3}, r, uniform));
        List<DbnLearner.Learned> forced = new ArrayList<>(f.dbns());
        forced.set(a, new DbnLearner.Learned(new Dbn(k2.action(), k2.nodes(), slice, cpts),
                f.dbns().get(a).structure()));
        return forced;
    }

    /**
     * Of the moves of action {@code a} in {@code d} that changed the position, the share whose x
     * displacement goes past {@code dx} (beyond it in the sign of {@code dx}): the moves long enough
     * to cross a cell's edge that far away (a move clipped at the area's edge is shorter).
     */
    static double farShare(TransitionDataset d, int a, double dx) {
        long moved = 0;
        long far = 0;
        for (int row = 0; row < d.size(); row++) {
            double mx = d.valueT1(0, row) - d.valueT(0, row);
            if (d.action(row) == a && (mx != 0 || d.valueT1(1, row) != d.valueT(1, row))) {
                moved++;
                far += Math.signum(dx) * mx > Math.abs(dx) ? 1 : 0;
            }
        }
        return (double) far / moved;
    }

    /** Row {@code j} of {@code c} as a distribution: entries in [0, 1], summing to 1. */
    static void assertDistribution(Cpt c, int j) {
        double sum = 0;
        for (int k = 0; k < c.cardinality(); k++) {
            assertTrue(c.p(j, k) >= 0 && c.p(j, k) <= 1, "row " + j + " value " + k + ": " + c.p(j, k));
            sum += c.p(j, k);
        }
        assertEquals(1, sum, 1e-12, "row " + j);
    }

    @Test
    void kappaZeroLeavesK2sDbnsAsTheyAre() {
        Fit f = fit(exactLog(800, 3));
        for (MotionPrior m : List.of(new MotionPrior(0, 3, 1.0 / 6, 32, 64), MotionPrior.defaults().withKappa(0))) {
            List<DbnLearner.Learned> out = f.apply(m);
            assertSame(f.dbns(), out);
            for (int a = 0; a < out.size(); a++) {
                assertSame(f.dbns().get(a), out.get(a));
            }
        }
        // and a κ > 0 does change them: the assertion above could fail
        assertNotEquals(f.dbns().get(0).dbn().cptOf(0), f.apply(MotionPrior.defaults()).get(0).dbn().cptOf(0));
    }

    /**
     * Every move is exactly 0.5 m along its action, so a position (x, y) moved by action a lands in
     * the cell of (x, y) + 0.5 u_a clipped to the area: p_k is the share of the q-state's positions
     * (rows of every action) whose landing cell is k.
     */
    @Test
    void rowsAreCountsMixedWithTheLandingFrequenciesOfExactMoves() {
        TransitionDataset d = exactLog(3_000, 11);
        Fit f = fit(d);
        int r = f.qt().size();
        assertEquals(25, r);
        for (double kappa : new double[] {2, 37.5}) {
            List<DbnLearner.Learned> out = f.apply(new MotionPrior(kappa, 3, 1.0 / 6, ALL, ALL));
            for (int a = 0; a < 4; a++) {
                Cpt c = out.get(a).dbn().cptOf(0);
                assertArrayEquals(new int[] {0}, c.parents(), "Q_t1 <- Q_t under " + World.ACTIONS.get(a));
                double[] u = World.unit(a);
                long[][] n = new long[r][r];
                double[][] p = new double[r][r];
                int[] members = new int[r];
                for (int row = 0; row < d.size(); row++) {
                    double x = d.valueT(0, row);
                    double y = d.valueT(1, row);
                    int q = qState(f.qt(), cellOf(x), cellOf(y));
                    if (d.action(row) == a) {
                        n[q][qState(f.qt(), cellOf(d.valueT1(0, row)), cellOf(d.valueT1(1, row)))]++;
                    }
                    double lx = Math.min(10, Math.max(0, x + 0.5 * u[0]));
                    double ly = Math.min(10, Math.max(0, y + 0.5 * u[1]));
                    p[q][qState(f.qt(), cellOf(lx), cellOf(ly))]++;
                    members[q]++;
                }
                for (int q = 0; q < r; q++) {
                    assertTrue(members[q] > 0, "q-state " + q + " has positions");
                    long total = 0;
                    for (int k = 0; k < r; k++) {
                        total += n[q][k];
                    }
                    for (int k = 0; k < r; k++) {
                        double want = (n[q][k] + kappa * p[q][k] / members[q]) / (total + kappa);
                        assertEquals(want, c.p(q, k), 1e-12, World.ACTIONS.get(a) + " from " + q + " to " + k);
                    }
                    assertDistribution(c, q);
                }
            }
        }
    }

    /**
     * Exact 0.5 m moves on an open world: each row's prior is the positions' landing frequencies
     * ({@code w} of them at an even stride, w = min(16, positions)) mixed with those of an even
     * 4 x 4 lattice over the cell moved the same way, as {@code (w p + L l) / (w + L)}.
     */
    @Test
    void positionsAreMixedWithALatticeOverTheState() {
        TransitionDataset d = exactLog(3_000, 11);
        Fit f = fit(d);
        int r = f.qt().size();
        int side = 4;
        double kappa = 32;
        for (double lattice : new double[] {8, 100}) {
            List<DbnLearner.Learned> out = f.apply(new MotionPrior(kappa, 3, 1.0 / 6, side * side, ALL, lattice));
            for (int a = 0; a < 4; a++) {
                Cpt c = out.get(a).dbn().cptOf(0);
                assertArrayEquals(new int[] {0}, c.parents());
                double[] u = World.unit(a);
                List<List<Integer>> members = new ArrayList<>();
                for (int q = 0; q < r; q++) {
                    members.add(new ArrayList<>());
                }
                long[][] n = new long[r][r];
                for (int row = 0; row < d.size(); row++) {
                    int q = qState(f.qt(), cellOf(d.valueT(0, row)), cellOf(d.valueT(1, row)));
                    members.get(q).add(row);
                    if (d.action(row) == a) {
                        n[q][qState(f.qt(), cellOf(d.valueT1(0, row)), cellOf(d.valueT1(1, row)))]++;
                    }
                }
                for (int q = 0; q < r; q++) {
                    List<Integer> rows = members.get(q);
                    int w = Math.min(side * side, rows.size());
                    double[] pos = new double[r];
                    for (int i = 0; i < w; i++) {
                        int row = rows.get((int) ((long) i * rows.size() / w));
                        double lx = Math.min(10, Math.max(0, d.valueT(0, row) + 0.5 * u[0]));
                        double ly = Math.min(10, Math.max(0, d.valueT(1, row) + 0.5 * u[1]));
                        pos[qState(f.qt(), cellOf(lx), cellOf(ly))] += 1.0 / w;
                    }
                    Box box = f.qt().state(q).box();
                    double[] lat = new double[r];
                    for (int i = 0; i < side; i++) {
                        for (int j = 0; j < side; j++) {
                            double lx = Math.min(10, Math.max(0, box.lo(0) + (i + 0.5) * CELL / side + 0.5 * u[0]));
                            double ly = Math.min(10, Math.max(0, box.lo(1) + (j + 0.5) * CELL / side + 0.5 * u[1]));
                            lat[qState(f.qt(), cellOf(lx), cellOf(ly))] += 1.0 / (side * side);
                        }
                    }
                    long total = LongStream.of(n[q]).sum();
                    for (int k = 0; k < r; k++) {
                        double prior = (w * pos[k] + lattice * lat[k]) / (w + lattice);
                        assertEquals((n[q][k] + kappa * prior) / (total + kappa), c.p(q, k), 1e-12,
                                "lattice " + lattice + ", " + World.ACTIONS.get(a) + " from " + q + " to " + k);
                    }
                    assertDistribution(c, q);
                }
            }
        }
    }

    /**
     * With bound sensors and {@code Q_t1 <- Q_t, boundX_t} set by hand, a configuration's lattice
     * keeps only the points whose nearest position of the q-state has the configuration's value: in
     * a cell at the left border (x in [0, 2]) the 4 x 4 lattice's points at x = 0.25 are (mostly)
     * within a step of the border (boundX low) and the rest are not, so a move right of 0.5 m leaves
     * the cell from the "none" points at x = 1.75 (by the moves not shortened by the area's right
     * edge) and from none of the "low" points. The prior's
     * weights are so large that the rows are the lattice's landing frequencies.
     */
    @Test
    void aConfigurationsLatticeKeepsThePointsOfItsDiscreteValues() {
        TransitionDataset d = openWithSensors(4_000);
        Fit f = fit(d);
        QualifiedDataset qd = f.qd();
        int a = World.RIGHT;
        List<DbnLearner.Learned> forced = withBoundXParent(f, a);
        double kappa = 1e6;
        Cpt c = new MotionPrior(kappa, 3, 1.0 / 6, 16, ALL, 1e9).apply(forced, d, f.ab(), qd).get(a).dbn().cptOf(0);
        // the moves right that changed the position, and those long enough to take x = 1.75 past 2
        // (a move clipped at the area's right edge is shorter)
        double farShare = farShare(d, a, 0.25);
        assertTrue(farShare > 0.9 && farShare < 1, "share " + farShare);
        List<String> bound = qd.factors().get(1).values();
        int lowValue = bound.indexOf(World.BOUND_VALUES.get(World.LOW));
        int noneValue = bound.indexOf(World.BOUND_VALUES.get(World.NONE));
        int allLow = 0;
        for (int row = 0; row < 5; row++) {
            int q = qState(f.qt(), 0, row);
            // each lattice point's configuration: the boundX of the q-state's nearest position
            int[] points = new int[3];
            int leaving = 0;
            for (int i = 0; i < 4; i++) {
                for (int j = 0; j < 4; j++) {
                    double x = (i + 0.5) * CELL / 4;
                    double y = row * CELL + (j + 0.5) * CELL / 4;
                    int nearest = -1;
                    double best = Double.POSITIVE_INFINITY;
                    for (int k = 0; k < qd.size(); k++) {
                        double e = Math.hypot(d.valueT(0, k) - x, d.valueT(1, k) - y);
                        if (qd.valueT(0, k) == q && e < best) {
                            best = e;
                            nearest = k;
                        }
                    }
                    int b = qd.valueT(1, nearest);
                    points[b]++;
                    leaving += b == noneValue && i == 3 ? 1 : 0;
                    allLow += b == lowValue && i == 0 ? 1 : 0;
                    assertTrue(b != lowValue || i <= 1, "a point at x = " + x + " is not within a step of the border");
                }
            }
            int right = qState(f.qt(), 1, row);
            assertEquals(4, leaving, "row " + row + ": the points at x = 1.75 are away from the border");
            assertEquals(0, c.p(q * 3 + lowValue, right), 1e-3, "row " + row + ", boundX low: no point leaves the cell");
            assertEquals(farShare * leaving / points[noneValue], c.p(q * 3 + noneValue, right), 1e-3,
                    "row " + row + ", boundX none: the points at x = 1.75 leave it");
        }
        assertTrue(allLow >= 15, "the points at x = 0.25 are mostly within a step of the border: " + allLow);
    }

    /**
     * An obstacle over x in [9.5, 10]: the 4 x 4 lattice of a cell of the last column loses its
     * points at x = 9.75, which the occupancy map takes for the obstacle, so a move left leaves the
     * cell from a third of the points that remain (those at x = 8.25), not from a quarter.
     */
    @Test
    void theLatticeKeepsOnlyThePointsTheMapLeavesFree() {
        TransitionDataset d = Explorer.explore(new World(scenario(List.of(new Rect(9.5, 10, 0, 10)), new Noise(0, 0.01),
                false)), 20_000, 40, 6L, null);
        Fit f = fit(d);
        MotionPrior m = new MotionPrior(1e6, 3, 1.0 / 6, 16, ALL, 1e9);
        double[][] t = {d.columnT(0), d.columnT(1)};
        double[][] t1 = {d.columnT1(0), d.columnT1(1)};
        OccupancyMap map = OccupancyMap.of(Box.domain(LO, HI), t, t1, d.actions(), m.visitsPerCell(), m.cellSteps());
        double farShare = farShare(d, World.LEFT, -0.25);
        Cpt c = f.apply(m).get(World.LEFT).dbn().cptOf(0);
        assertArrayEquals(new int[] {0}, c.parents());
        for (int row = 1; row < 4; row++) {
            for (int j = 0; j < 4; j++) {
                double y = row * CELL + (j + 0.5) * CELL / 4;
                assertTrue(!map.isFree(new double[] {9.75, y}), "the map has the obstacle at y = " + y);
                for (double x : new double[] {8.25, 8.75, 9.25}) {
                    assertTrue(map.isFree(new double[] {x, y}), "the map leaves (" + x + ", " + y + ") free");
                }
            }
            int q = qState(f.qt(), 4, row);
            assertEquals(farShare / 3, c.p(q, qState(f.qt(), 3, row)), 1e-3, "row " + row);
        }
    }

    /**
     * On a simulated open world with bound sensors, a CPT of {@code Q_t1} given {@code Q_t} and
     * {@code boundX_t} (set by hand, so that some configurations never occur: a q-state away from
     * the left border with boundX low) is mixed with the landing frequencies of every position of
     * the configuration (or of its q-state, when it has none) moved by every displacement of the
     * action, computed here; K2's own CPT is checked the same way.
     */
    @Test
    void rowsAreCountsMixedWithEveryPositionMovedByEveryDisplacement() {
        TransitionDataset d = openWithSensors(2_000);
        Fit f = fit(d);
        QualifiedDataset qd = f.qd();
        assertEquals(List.of("Q", "boundX", "boundY"), qd.factors().stream().map(DiscreteVariable::name).toList());
        int r = f.qt().size();
        double kappa = 3;
        MotionPrior m = new MotionPrior(kappa, 3, 1.0 / 6, ALL, ALL);
        int a = World.RIGHT;
        List<DbnLearner.Learned> forced = withBoundXParent(f, a);
        int fallbacks = 0;
        for (List<DbnLearner.Learned> dbns : List.of(forced, f.dbns())) {
            Cpt c = m.apply(dbns, d, f.ab(), qd).get(a).dbn().cptOf(0);
            Cpt before = dbns.get(a).dbn().cptOf(0);
            int[] par = c.parents();
            int[] pc = c.parentCardinalities();
            List<double[]> disp = new ArrayList<>();
            for (int row = 0; row < d.size(); row++) {
                double dx = d.valueT1(0, row) - d.valueT(0, row);
                double dy = d.valueT1(1, row) - d.valueT(1, row);
                if (d.action(row) == a && (dx != 0 || dy != 0)) {
                    disp.add(new double[] {dx, dy});
                }
            }
            assertTrue(disp.size() > 400);
            for (int j = 0; j < c.rows(); j++) {
                int[] digit = new int[par.length];
                for (int i = par.length - 1, rest = j; i >= 0; i--) {
                    digit[i] = rest % pc[i];
                    rest /= pc[i];
                }
                List<Integer> members = new ArrayList<>();
                long[] n = new long[r];
                for (int row = 0; row < qd.size(); row++) {
                    boolean in = true;
                    for (int i = 0; i < par.length; i++) {
                        in &= qd.valueT(par[i], row) == digit[i];
                    }
                    if (in) {
                        members.add(row);
                        if (qd.action(row) == a) {
                            n[qd.valueT1(0, row)]++;
                        }
                    }
                }
                if (members.isEmpty()) {
                    fallbacks++;
                    int qAt = -1;
                    for (int i = 0; i < par.length; i++) {
                        qAt = par[i] == 0 ? digit[i] : qAt;
                    }
                    for (int row = 0; row < qd.size(); row++) {
                        if (qAt < 0 || qd.valueT(0, row) == qAt) {
                            members.add(row);
                        }
                    }
                }
                if (members.isEmpty()) {
                    assertArrayEquals(before.distribution(j), c.distribution(j), "row " + j + " without positions");
                    continue;
                }
                long[] hits = new long[r];
                for (int row : members) {
                    for (double[] dv : disp) {
                        double lx = Math.min(10, Math.max(0, d.valueT(0, row) + dv[0]));
                        double ly = Math.min(10, Math.max(0, d.valueT(1, row) + dv[1]));
                        hits[f.qt().lookup(new double[] {lx, ly})]++;
                    }
                }
                long total = 0;
                for (long x : n) {
                    total += x;
                }
                for (int k = 0; k < r; k++) {
                    double p = (double) hits[k] / ((double) members.size() * disp.size());
                    assertEquals((n[k] + kappa * p) / (total + kappa), c.p(j, k), 1e-12, "row " + j + " value " + k);
                }
                assertDistribution(c, j);
            }
        }
        assertTrue(fallbacks >= 4 * 5, "configurations without positions: " + fallbacks);
    }

    /** One position and one displacement per configuration: each row's prior is one q-state. */
    @Test
    void onePositionAndOneDisplacementGiveAPointMassPrior() {
        Fit f = fit(exactLog(1_500, 5));
        double kappa = 4;
        List<DbnLearner.Learned> out = f.apply(new MotionPrior(kappa, 3, 1.0 / 6, 1, 1));
        for (int a = 0; a < 4; a++) {
            Cpt c = out.get(a).dbn().cptOf(0);
            assertArrayEquals(new int[] {0}, c.parents());
            int[][] n = new int[c.rows()][c.cardinality()];
            for (int row = 0; row < f.qd().size(); row++) {
                if (f.qd().action(row) == a) {
                    n[f.qd().valueT(0, row)][f.qd().valueT1(0, row)]++;
                }
            }
            for (int j = 0; j < c.rows(); j++) {
                long total = IntStream.of(n[j]).sum();
                int masses = 0;
                for (int k = 0; k < c.cardinality(); k++) {
                    double prior = (c.p(j, k) * (total + kappa) - n[j][k]) / kappa;
                    assertTrue(Math.abs(prior) < 1e-9 || Math.abs(prior - 1) < 1e-9, "row " + j + ": " + prior);
                    masses += Math.abs(prior - 1) < 1e-9 ? 1 : 0;
                }
                assertEquals(1, masses, "row " + j);
            }
        }
    }

    /**
     * A log with no position in the middle cell (x and y in (4, 6]) but moves into it: without the
     * prior its row keeps K2's value (stay forever, a trap); with it, the row is the landing
     * frequencies of an even 5 x 5 lattice over the cell's box ({@code positions} = 25) moved by the
     * action's exact 0.5 m: the lattice points within 0.5 m of the cell's edge along the move leave it.
     */
    @Test
    void aQStateThatNoPositionLiesInTakesPointsSpreadOverItsBox() {
        TransitionDataset all = exactLog(3_000, 17);
        TransitionDataset.Builder b = new TransitionDataset.Builder(all.schema(), all.size());
        for (int row = 0; row < all.size(); row++) {
            double x = all.valueT(0, row);
            double y = all.valueT(1, row);
            if (!(x > 4 && x <= 6 && y > 4 && y <= 6)) {
                b.add(new double[] {x, y}, all.action(row), new double[] {all.valueT1(0, row), all.valueT1(1, row)}, 0);
            }
        }
        Fit f = fit(b.build());
        int hole = qState(f.qt(), 2, 2);
        for (int row = 0; row < f.qd().size(); row++) {
            assertNotEquals(hole, f.qd().valueT(0, row), "the log has no position in the hole");
        }
        for (int a = 0; a < 4; a++) {
            assertEquals(1, f.dbns().get(a).dbn().cptOf(0).p(hole, hole), 1e-12, "K2 alone: the hole is a trap");
        }
        int side = 5;
        for (double kappa : new double[] {2, 32}) {
            List<DbnLearner.Learned> out = f.apply(new MotionPrior(kappa, 3, 1.0 / 6, side * side, ALL));
            for (int a = 0; a < 4; a++) {
                Cpt c = out.get(a).dbn().cptOf(0);
                double[] u = World.unit(a);
                double[] want = new double[c.cardinality()];
                for (int i = 0; i < side; i++) {
                    for (int j = 0; j < side; j++) {
                        double x = 4 + (i + 0.5) * CELL / side + 0.5 * u[0];
                        double y = 4 + (j + 0.5) * CELL / side + 0.5 * u[1];
                        want[qState(f.qt(), cellOf(x), cellOf(y))] += 1.0 / (side * side);
                    }
                }
                assertTrue(want[hole] < 1 && want[hole] > 0.5, "the lattice mostly stays: " + want[hole]);
                for (int k = 0; k < c.cardinality(); k++) {
                    assertEquals(want[k], c.p(hole, k), 1e-12, World.ACTIONS.get(a) + " from the hole to " + k);
                }
            }
        }
    }

    /**
     * A wall 0.2 m thin across the whole area at x = 4, the border between grid columns 1 and 2:
     * the log shows no move right from column 1 into column 2 (or left back), and the prior, however
     * strong, adds none; without the wall the same prior does.
     */
    @Test
    void thePriorDoesNotLeakThroughAWall() {
        Rect wall = new Rect(3.9, 4.1, 0, 10);
        for (boolean walled : new boolean[] {true, false}) {
            TransitionDataset d = Explorer.explore(new World(scenario(walled ? List.of(wall) : List.of(),
                    Noise.defaults(), false)), 10_000, 40, 4L, null);
            Fit f = fit(d);
            for (double kappa : new double[] {2, 1_000}) {
                List<DbnLearner.Learned> out = f.apply(MotionPrior.defaults().withKappa(kappa));
                for (int[] move : new int[][] {{World.RIGHT, 1, 2}, {World.LEFT, 2, 1}}) {
                    int a = move[0];
                    Cpt c = out.get(a).dbn().cptOf(0);
                    assertArrayEquals(new int[] {0}, c.parents());
                    for (int j = 0; j < 5; j++) {
                        int from = qState(f.qt(), move[1], j);
                        int across = qState(f.qt(), move[2], j);
                        int seen = 0;
                        for (int row = 0; row < d.size(); row++) {
                            if (d.action(row) == a && f.qd().valueT(0, row) == from
                                    && f.qd().valueT1(0, row) == across) {
                                seen++;
                            }
                        }
                        String what = (walled ? "walled" : "open") + ", kappa " + kappa + ", "
                                + World.ACTIONS.get(a) + " from " + from + " to " + across;
                        if (walled) {
                            assertEquals(0, seen, what + ": the world blocks it");
                            assertEquals(0.0, c.p(from, across), what);
                            double stay = c.p(from, from);
                            assertTrue(stay > (kappa > 100 ? 0.8 : 0.5), what + ": stays " + stay);
                        } else {
                            assertTrue(seen > 0, what);
                            assertTrue(c.p(from, across) > 0.1, what + ": " + c.p(from, across));
                        }
                        assertDistribution(c, from);
                    }
                }
            }
        }
    }

    @Test
    void applyIsDeterministicAndIsWhatTheLearnerDoes() {
        // a goal, so that the reward varies (a log of one reward is refused: every policy has its value)
        Scenario walled = scenario(List.of(new Rect(3.9, 4.1, 2, 8)), Noise.defaults(), true);
        walled = new Scenario(walled.name(), walled.description(), walled.area(), walled.step(), walled.noise(),
                walled.start(), walled.defaultReward(), List.of(new io.github.qualmdp.scenario.Region("goal",
                new Rect(8, 10, 8, 10), 10)), walled.obstacles(), walled.boundSensors(), walled.discount(),
                walled.exploration());
        TransitionDataset d = Explorer.explore(new World(walled), 4_000, 40, 9L, null);
        MotionPrior m = MotionPrior.defaults();
        LearnOptions o = LearnOptions.defaults(0.9).withDomain(Box.domain(LO, HI));
        LearnedModel plain = Learner.grid(d, CELL, o);
        QualifiedDataset qd = plain.abstraction().qualify(d);
        List<DbnLearner.Learned> once = m.apply(plain.dbns(), d, plain.abstraction(), qd);
        List<DbnLearner.Learned> twice = m.apply(plain.dbns(), d, plain.abstraction(), qd);
        List<DbnLearner.Learned> learned = Learner.grid(d, CELL, o.withMotion(m)).dbns();
        for (int a = 0; a < once.size(); a++) {
            assertNotEquals(plain.dbns().get(a).dbn().cptOf(0), once.get(a).dbn().cptOf(0));
            assertEquals(once.get(a).dbn(), twice.get(a).dbn());
            assertEquals(once.get(a).dbn(), learned.get(a).dbn());
            for (int v = 0; v < once.get(a).dbn().sliceSize(); v++) {
                assertEquals(once.get(a).dbn().cptOf(v), twice.get(a).dbn().cptOf(v));
                if (v > 0) { // only Q_t1's CPT is touched
                    assertEquals(plain.dbns().get(a).dbn().cptOf(v), once.get(a).dbn().cptOf(v));
                }
            }
        }
    }

    @Test
    void rejectsBadSettings() {
        for (double k : new double[] {-1, -1e-300, Double.NaN, Double.POSITIVE_INFINITY}) {
            assertThrows(IllegalArgumentException.class, () -> new MotionPrior(k, 3, 1.0 / 6, 32, 64), "kappa " + k);
        }
        for (double v : new double[] {0, -1, Double.NaN, Double.POSITIVE_INFINITY}) {
            assertThrows(IllegalArgumentException.class, () -> new MotionPrior(2, v, 1.0 / 6, 32, 64), "visits " + v);
        }
        for (double c : new double[] {0, -1, Double.NaN}) {
            assertThrows(IllegalArgumentException.class, () -> new MotionPrior(2, 3, c, 32, 64), "cell steps " + c);
        }
        assertThrows(IllegalArgumentException.class, () -> new MotionPrior(2, 3, 1.0 / 6, 0, 64));
        assertThrows(IllegalArgumentException.class, () -> new MotionPrior(2, 3, 1.0 / 6, 32, 0));
        assertThrows(IllegalArgumentException.class, () -> new MotionPrior(2, 3, 1.0 / 6, -5, 64));
        assertThrows(IllegalArgumentException.class, () -> MotionPrior.defaults().withKappa(-2));
        for (double w : new double[] {-1, Double.NaN, Double.POSITIVE_INFINITY}) {
            assertThrows(IllegalArgumentException.class, () -> MotionPrior.defaults().withLattice(w), "lattice " + w);
        }
        // the boundaries are allowed
        assertEquals(0, new MotionPrior(0, 1e-9, 1.0 / 6, 1, 1).kappa());
    }
}
