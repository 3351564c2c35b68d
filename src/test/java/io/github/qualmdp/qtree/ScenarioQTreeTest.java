package io.github.qualmdp.qtree;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.scenario.Area;
import io.github.qualmdp.scenario.Rect;
import io.github.qualmdp.scenario.Region;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;
import java.util.concurrent.ConcurrentHashMap;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * The Q-tree learned from each bundled scenario's simulated exploration (20,000 transitions, the
 * scenario's exploration seed and episode length, {@link J48Options#DEFAULTS}, the scenario's
 * area as the domain): its boxes tile the area, and it recovers every rectangular reward region.
 *
 * <p>Region recovery is checked for rectangles only: an edge of a rectangle that lies strictly
 * inside the area (not on its boundary, where no split is needed) must be matched by a split
 * threshold on that coordinate within {@value #EDGE_TOLERANCE} m. Circles are skipped: an
 * axis-aligned tree approximates a disc by a staircase whose thresholds have no single edge to
 * be compared with.
 */
class ScenarioQTreeTest {
    static final int TRANSITIONS = 20_000;
    static final double EDGE_TOLERANCE = 0.1;
    static final int POINTS = 100_000;

    private static final Map<String, Learned> CACHE = new ConcurrentHashMap<>();

    record Learned(Scenario scenario, QTree qtree) {
    }

    /** Explores the scenario and learns its Q-tree once per test class run. */
    static Learned learned(String name) {
        return CACHE.computeIfAbsent(name, n -> {
            Scenario s = Scenarios.load(n);
            TransitionDataset log = Explorer.explore(new World(s), TRANSITIONS, s.exploration().episodeLength(),
                    s.exploration().seed(), null);
            Area a = s.area();
            Box domain = Box.domain(new double[] {a.xMin(), a.yMin()}, new double[] {a.xMax(), a.yMax()});
            QTree q = RewardTree.learn(log, List.of("x", "y"), RewardTree.DEFAULT_MAX_CLASSES, J48Options.DEFAULTS,
                    domain).qtree();
            System.out.printf("q-states %s: %d (depth %d)%n", n, q.size(), q.depth());
            return new Learned(s, q);
        });
    }

    @ParameterizedTest
    @ValueSource(strings = {"one-goal", "multi-goal", "goals-and-pits", "mixed"})
    void boxesTileTheAreaWithoutOverlap(String name) {
        QTree q = learned(name).qtree();
        Area a = learned(name).scenario().area();
        double area = a.width() * a.height();
        List<QState> st = q.states();
        double sum = 0;
        for (QState s : st) {
            assertTrue(!s.box().isEmpty(), s + " is empty");
            sum += s.box().volume();
        }
        assertEquals(area, sum, 1e-9 * area, "box areas");
        for (int i = 0; i < st.size(); i++) {
            for (int j = i + 1; j < st.size(); j++) {
                double overlap = 1;
                for (int v = 0; v < 2; v++) {
                    double lo = Math.max(st.get(i).box().lo(v), st.get(j).box().lo(v));
                    double hi = Math.min(st.get(i).box().hi(v), st.get(j).box().hi(v));
                    overlap *= Math.max(0, hi - lo);
                }
                assertEquals(0, overlap, 0, st.get(i) + " overlaps " + st.get(j));
            }
        }
    }

    /**
     * 100,000 seeded points of the area, a third of their coordinates placed exactly on a split
     * threshold or on the area's bounds (where the open/closed semantics matter): each lies in
     * exactly one box, by brute force over {@link Box#contains}, and it is the box of the q-state
     * that {@link QTree#lookup(double[])} returns.
     */
    @ParameterizedTest
    @ValueSource(strings = {"one-goal", "multi-goal", "goals-and-pits", "mixed"})
    void everyPointLiesInExactlyTheBoxLookupReturns(String name) {
        QTree q = learned(name).qtree();
        Box dom = q.domain();
        List<QState> st = q.states();
        double[][] special = new double[2][];
        for (int v = 0; v < 2; v++) {
            double[] t = q.thresholds(v);
            special[v] = new double[t.length + 2];
            System.arraycopy(t, 0, special[v], 0, t.length);
            special[v][t.length] = dom.lo(v);
            special[v][t.length + 1] = dom.hi(v);
        }
        SplittableRandom rnd = new SplittableRandom(42);
        double[] p = new double[2];
        for (int k = 0; k < POINTS; k++) {
            for (int v = 0; v < 2; v++) {
                p[v] = rnd.nextInt(3) == 0 ? special[v][rnd.nextInt(special[v].length)]
                        : dom.lo(v) + rnd.nextDouble() * (dom.hi(v) - dom.lo(v));
            }
            int found = -1;
            int hits = 0;
            for (QState s : st) {
                if (s.box().contains(p, dom)) {
                    found = s.id();
                    hits++;
                }
            }
            double px = p[0];
            double py = p[1];
            assertEquals(1, hits, () -> "(" + px + ", " + py + ") lies in that many boxes");
            assertEquals(found, q.lookup(p), () -> "lookup of (" + px + ", " + py + ")");
        }
    }

    @ParameterizedTest
    @ValueSource(strings = {"one-goal", "multi-goal", "goals-and-pits", "mixed"})
    void everyRectangularRegionEdgeInsideTheAreaHasASplitNearby(String name) {
        Learned l = learned(name);
        Area a = l.scenario().area();
        double[][] thr = {l.qtree().thresholds(0), l.qtree().thresholds(1)};
        double worst = 0;
        List<String> misses = new ArrayList<>();
        int edges = 0;
        List<Region> regions = l.scenario().regions();
        for (int i = 0; i < regions.size(); i++) {
            Region r = regions.get(i);
            String label = r.name() != null ? r.name() : "regions[" + i + "]";
            if (!(r.shape() instanceof Rect rect)) {
                continue;
            }
            double[][] byVar = {{rect.xMin(), rect.xMax()}, {rect.yMin(), rect.yMax()}};
            double[][] bounds = {{a.xMin(), a.xMax()}, {a.yMin(), a.yMax()}};
            String[][] labels = {{"xMin", "xMax"}, {"yMin", "yMax"}};
            for (int v = 0; v < 2; v++) {
                for (int e = 0; e < 2; e++) {
                    double edge = byVar[v][e];
                    if (!(edge > bounds[v][0] && edge < bounds[v][1])) {
                        continue;
                    }
                    edges++;
                    double d = Double.POSITIVE_INFINITY;
                    for (double t : thr[v]) {
                        d = Math.min(d, Math.abs(t - edge));
                    }
                    worst = Math.max(worst, d);
                    if (d > EDGE_TOLERANCE) {
                        misses.add(label + "." + labels[v][e] + " = " + edge + ": nearest split " + d + " m away");
                    }
                }
            }
        }
        System.out.printf("worst edge distance %s: %.4f m%n", name, worst);
        assertTrue(edges > 0, "no rectangle edge inside the area to check");
        assertTrue(misses.isEmpty(), name + ": " + misses);
    }
}
