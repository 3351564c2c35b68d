package io.github.qualmdp.refine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.QState;
import io.github.qualmdp.qtree.QTree;

import java.util.SplittableRandom;

/** Checks that a Q-tree's boxes lie in its domain and tile it without overlap. */
final class Tiling {
    private Tiling() {
    }

    static void assertTiles(QTree t, SplittableRandom rng) {
        Box d = t.domain();
        int k = d.dimensions();
        double volume = 0;
        for (QState s : t.states()) {
            Box b = s.box();
            for (int v = 0; v < k; v++) {
                assertTrue(b.lo(v) >= d.lo(v) && b.hi(v) <= d.hi(v) && b.lo(v) < b.hi(v), s + " leaves " + d);
            }
            volume += b.volume();
        }
        assertEquals(d.volume(), volume, 1e-9 * d.volume(), "boxes cover the domain exactly once");
        // pairwise: interiors are disjoint
        for (QState a : t.states()) {
            for (QState b : t.states()) {
                if (a.id() < b.id()) {
                    boolean overlap = true;
                    for (int v = 0; v < k; v++) {
                        overlap &= Math.min(a.box().hi(v), b.box().hi(v)) > Math.max(a.box().lo(v), b.box().lo(v));
                    }
                    assertTrue(!overlap, a + " overlaps " + b);
                }
            }
        }
        // random points (and the domain's corners) lie in exactly one box: the one lookup gives
        double[] p = new double[k];
        for (int i = 0; i < 2000; i++) {
            for (int v = 0; v < k; v++) {
                p[v] = i < 4 ? ((i >> v & 1) == 0 ? d.lo(v) : d.hi(v)) : d.lo(v) + rng.nextDouble() * (d.hi(v) - d.lo(v));
            }
            int in = 0;
            for (QState s : t.states()) {
                if (s.box().contains(p, d)) {
                    in++;
                    assertEquals(s.id(), t.lookup(p));
                }
            }
            assertEquals(1, in, "point in exactly one box");
        }
    }
}
