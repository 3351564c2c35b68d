package io.github.qualmdp.refine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.QState;
import io.github.qualmdp.qtree.QTree;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

/** Seeded random cases: split application keeps a tiling; the split search against brute force. */
class RefinerPropertyTest {
    @Test
    void randomRoundsOfSplitsKeepEveryBoxInsideTheDomainWithoutOverlap() {
        for (int seed = 0; seed < 150; seed++) {
            SplittableRandom rng = new SplittableRandom(seed);
            double[] lo = {rng.nextDouble(-5, 0), rng.nextDouble(-5, 0)};
            double[] hi = {lo[0] + rng.nextDouble(1, 10), lo[1] + rng.nextDouble(1, 10)};
            QTree t = QTree.uniformGrid(List.of("x", "y"), lo, hi, rng.nextDouble(1, 6));
            List<Split> log = new ArrayList<>();
            int rounds = 1 + rng.nextInt(5);
            for (int round = 1; round <= rounds; round++) {
                List<Candidate> cs = new ArrayList<>();
                Set<Integer> used = new HashSet<>();
                int k = 1 + rng.nextInt(Math.min(6, t.size()));
                for (int i = 0; i < k; i++) {
                    int s = rng.nextInt(t.size());
                    if (!used.add(s)) {
                        continue;
                    }
                    Box b = t.state(s).box();
                    int v = rng.nextInt(2);
                    double thr = b.lo(v) + (0.05 + 0.9 * rng.nextDouble()) * (b.hi(v) - b.lo(v));
                    cs.add(new Candidate(s, v, thr, Criterion.VALUE, rng.nextDouble()));
                }
                int before = t.size();
                QTree next = Refiner.apply(t, cs, round, log);
                assertEquals(before + cs.size(), next.size());
                // every chosen q-state's region is now covered by two boxes cut at the threshold
                for (Candidate c : cs) {
                    Box old = t.state(c.state()).box();
                    double[] mid = {(old.lo(0) + old.hi(0)) / 2, (old.lo(1) + old.hi(1)) / 2};
                    mid[c.var()] = c.threshold();
                    Box got = next.state(next.lookup(mid)).box();
                    assertEquals(c.threshold(), got.hi(c.var()), "the <= half ends at the threshold");
                }
                t = next;
            }
            Tiling.assertTiles(t, rng);
            assertTrue(log.stream().allMatch(s -> s.round() >= 1 && s.round() <= rounds));
        }
    }

    @Test
    void twoSplitsOfOneQStateInARoundAreRejected() {
        QTree t = QTree.uniformGrid(List.of("x", "y"), new double[] {0, 0}, new double[] {4, 4}, 2);
        List<Candidate> cs = List.of(new Candidate(1, 0, 0.5, Criterion.VALUE, 1),
                new Candidate(1, 1, 3, Criterion.VALUE, 1));
        assertThrows(IllegalArgumentException.class, () -> Refiner.apply(t, cs, 1, new ArrayList<>()));
    }

    /** A random log of rows with x, y in [0, 1) and 2 actions; y1 = y so nothing is blocked. */
    static TransitionDataset randomLog(SplittableRandom rng, int n) {
        TransitionSchema schema = new TransitionSchema(List.of(StateVariable.numeric("x"), StateVariable.numeric("y")),
                List.of("a", "b"));
        TransitionDataset.Builder b = new TransitionDataset.Builder(schema, n);
        for (int i = 0; i < n; i++) {
            // coarse coordinates so that ties happen
            double x = rng.nextInt(20) / 20.0;
            double y = rng.nextInt(20) / 20.0;
            b.add(new double[] {x, y}, rng.nextInt(2), new double[] {x + 0.01, y}, rng.nextDouble());
        }
        return b.build();
    }

    @Test
    void theSplitSearchFindsTheBruteForceBestThreshold() {
        for (int seed = 0; seed < 60; seed++) {
            SplittableRandom rng = new SplittableRandom(1000 + seed);
            TransitionDataset d = randomLog(rng, 20 + rng.nextInt(60));
            QTree t = QTree.uniformGrid(List.of("x", "y"), new double[] {0, 0}, new double[] {1, 1}, 1);
            Samples smp = new Samples(d, t);
            int n = d.size();
            double[] y = new double[n];
            int[] rows = new int[n];
            for (int r = 0; r < n; r++) {
                y[r] = rng.nextDouble() * 10 + (d.valueT(0, r) > 0.5 ? 5 : 0) * d.action(r);
                rows[r] = r;
            }
            int minSamples = 1 + rng.nextInt(8);
            double minSide = rng.nextInt(3) * 0.1;
            Box box = t.state(0).box();
            Candidate c = Lookahead.bestSplit(0, box, minSide, rows, y, smp, minSamples, 2, Criterion.VALUE, 1);
            // brute force: every distinct midpoint on each variable, SSE per action computed directly
            double parent = bruteSse(d, y, -1, 0, Double.NaN, true) + 0;
            double best = 0;
            int bv = -1;
            double bt = Double.NaN;
            for (int v = 0; v < 2; v++) {
                double[] xs = new double[n];
                for (int r = 0; r < n; r++) {
                    xs[r] = d.valueT(v, r);
                }
                double[] sorted = java.util.Arrays.stream(xs).sorted().distinct().toArray();
                for (int i = 0; i + 1 < sorted.length; i++) {
                    double thr = (sorted[i] + sorted[i + 1]) / 2;
                    int left = 0;
                    for (double x : xs) {
                        left += x <= thr ? 1 : 0;
                    }
                    if (left < minSamples || n - left < minSamples || thr - box.lo(v) < minSide
                            || box.hi(v) - thr < minSide) {
                        continue;
                    }
                    double child = bruteSse(d, y, v, 0, thr, true) + bruteSse(d, y, v, 0, thr, false);
                    double gain = parent - child;
                    if (gain > best + 1e-9) {
                        best = gain;
                        bv = v;
                        bt = thr;
                    }
                }
            }
            if (bv < 0) {
                assertTrue(c == null || c.gain() < 1e-9, "seed " + seed);
                continue;
            }
            assertEquals(best, c.gain(), 1e-6 * Math.max(1, best), "seed " + seed);
            // the found threshold achieves the gain it claims
            double claimed = parent - bruteSse(d, y, c.var(), 0, c.threshold(), true)
                    - bruteSse(d, y, c.var(), 0, c.threshold(), false);
            assertEquals(claimed, c.gain(), 1e-6 * Math.max(1, best), "seed " + seed);
        }
    }

    /** Σ over actions of the squared error about the action's mean, of rows on one side of var v at thr. */
    private static double bruteSse(TransitionDataset d, double[] y, int v, int unused, double thr, boolean le) {
        double total = 0;
        for (int a = 0; a < 2; a++) {
            List<Double> ys = new ArrayList<>();
            for (int r = 0; r < d.size(); r++) {
                if (d.action(r) == a && (v < 0 || (d.valueT(v, r) <= thr) == le)) {
                    ys.add(y[r]);
                }
            }
            double m = ys.stream().mapToDouble(Double::doubleValue).average().orElse(0);
            for (double x : ys) {
                total += (x - m) * (x - m);
            }
        }
        return total;
    }

    @Test
    void optionsAreValidatedAndCriteriaParsed() {
        RefineOptions d = RefineOptions.defaults();
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> new RefineOptions(Set.of(), 10, 1, 0.8, 0, 1, 1, 1, 1, 1, 0, 0.5, 0.5, 1));
        assertTrue(e.getMessage().contains("criteria"));
        e = assertThrows(IllegalArgumentException.class,
                () -> new RefineOptions(d.criteria(), 0, 1, 0.8, 0, 1, 1, 1, 1, 1, 0, 0.5, 0.5, 1));
        assertTrue(e.getMessage().contains("maxQStates") && e.getMessage().contains("0"));
        e = assertThrows(IllegalArgumentException.class,
                () -> new RefineOptions(d.criteria(), 10, 1, 0.8, -1, 1, 1, 1, 1, 1, 0, 0.5, 0.5, 1));
        assertTrue(e.getMessage().contains("minGain"));
        e = assertThrows(IllegalArgumentException.class,
                () -> new RefineOptions(d.criteria(), 10, 1, 0.8, 0, -1, 1, 1, 1, 1, 0, 0.5, 0.5, 1));
        assertTrue(e.getMessage().contains("maxRounds"));
        assertEquals(RefineOptions.DEFAULT_CRITERIA, RefineOptions.parseCriteria("default"));
        assertEquals(Set.of(Criterion.VALUE, Criterion.SIZE_CAP), RefineOptions.parseCriteria("value,size_cap"));
        assertEquals("size-cap+value", RefineOptions.label(Set.of(Criterion.VALUE, Criterion.SIZE_CAP)));
        e = assertThrows(IllegalArgumentException.class, () -> RefineOptions.parseCriteria("value,nope"));
        assertTrue(e.getMessage().contains("nope"));
        for (QState s : QTree.uniformGrid(List.of("x"), new double[] {0}, new double[] {1}, 1).states()) {
            assertEquals(0, s.count());
        }
    }

    /** Adjacency of integer boxes against brute force: some unit cell of each shares a face. */
    @Test
    void adjacentBoxesShareAFaceLikeTheirUnitCells() {
        SplittableRandom rng = new SplittableRandom(5);
        for (int k = 0; k < 500; k++) {
            int[][] a = randomBox(rng);
            int[][] b = randomBox(rng);
            boolean overlap = false;
            boolean face = false;
            for (int ax = a[0][0]; ax < a[1][0]; ax++) {
                for (int ay = a[0][1]; ay < a[1][1]; ay++) {
                    for (int bx = b[0][0]; bx < b[1][0]; bx++) {
                        for (int by = b[0][1]; by < b[1][1]; by++) {
                            overlap |= ax == bx && ay == by;
                            face |= Math.abs(ax - bx) + Math.abs(ay - by) == 1;
                        }
                    }
                }
            }
            boolean expected = face && !overlap;
            Box ba = new Box(new double[] {a[0][0], a[0][1]}, new double[] {a[1][0], a[1][1]});
            Box bb = new Box(new double[] {b[0][0], b[0][1]}, new double[] {b[1][0], b[1][1]});
            assertEquals(expected, Gradient.adjacent(ba, bb), ba + " " + bb);
        }
    }

    private static int[][] randomBox(SplittableRandom rng) {
        int x0 = rng.nextInt(5);
        int y0 = rng.nextInt(5);
        return new int[][] {{x0, y0}, {x0 + 1 + rng.nextInt(5 - x0), y0 + 1 + rng.nextInt(5 - y0)}};
    }

    @Test
    void interleaveTakesOnePerStateAlternatelyWithinTheRoom() {
        List<Candidate> a = List.of(new Candidate(0, 0, 1, Criterion.VALUE, 3),
                new Candidate(1, 0, 1, Criterion.VALUE, 2), new Candidate(2, 0, 1, Criterion.VALUE, 1));
        List<Candidate> b = List.of(new Candidate(1, 1, 2, Criterion.GRADIENT, 9),
                new Candidate(3, 1, 2, Criterion.GRADIENT, 8));
        List<Candidate> c = Refiner.inTurn(List.of(a, b), 3);
        assertEquals(List.of(a.get(0), b.get(0), a.get(2)), c); // a.get(1) is state 1, already taken
        assertEquals(List.of(a.get(0), b.get(0), a.get(2), b.get(1)), Refiner.inTurn(List.of(a, b), 10));
    }
}
