package io.github.qualmdp.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.scenario.Scenarios;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

import org.junit.jupiter.api.Test;

class ExplorerTest {
    @Test
    void rowsFollowTheWorld() {
        World w = new World(Scenarios.load("mixed"));
        int len = 7;
        TransitionDataset d = Explorer.explore(w, 10_003, len, 4, null);
        assertEquals(10_003, d.size());
        assertEquals(w.schema(), d.schema());
        int[] actions = new int[4];
        int breaks = 0;
        for (int r = 0; r < d.size(); r++) {
            double x = d.valueT(0, r);
            double y = d.valueT(1, r);
            assertTrue(w.isFree(x, y));
            assertTrue(w.isFree(d.valueT1(0, r), d.valueT1(1, r)));
            assertEquals(w.reward(x, y), d.reward(r));
            assertEquals(w.boundX(x), (int) d.valueT(2, r));
            assertEquals(w.boundY(y), (int) d.valueT(3, r));
            assertEquals(w.boundX(d.valueT1(0, r)), (int) d.valueT1(2, r));
            assertEquals(w.boundY(d.valueT1(1, r)), (int) d.valueT1(3, r));
            actions[d.action(r)]++;
            if (r + 1 < d.size()) {
                boolean continues = d.valueT(0, r + 1) == d.valueT1(0, r) && d.valueT(1, r + 1) == d.valueT1(1, r);
                if ((r + 1) % len != 0) {
                    assertTrue(continues, "row " + (r + 1) + " continues the episode");
                } else if (!continues) {
                    breaks++;
                }
            }
        }
        assertTrue(breaks > 10_003 / len - 5, "episodes restart at fresh positions");
        for (int c : actions) {
            assertTrue(Math.abs(c - d.size() / 4.0) < 4 * Math.sqrt(d.size() * 0.1875), Arrays.toString(actions));
        }
    }

    @Test
    void startsAreUniformOverTheFreeArea() {
        World w = new World(Scenarios.load("mixed"));
        TransitionDataset d = Explorer.explore(w, 20_000, 1, 8, null);
        // episodes of length 1: every row starts anew; count starts left and right of x = 5
        int left = 0;
        for (int r = 0; r < d.size(); r++) {
            if (d.valueT(0, r) < 5) {
                left++;
            }
        }
        // free area: 100 minus the wall (0.05 x 6.1, left half) and the box (1.4 x 1.4, right half)
        double leftArea = 50 - 0.05 * 6.1;
        double rightArea = 50 - 1.4 * 1.4;
        double p = leftArea / (leftArea + rightArea);
        assertTrue(Math.abs((double) left / d.size() - p) < 4 * Math.sqrt(p * (1 - p) / d.size()),
                left + " starts on the left, expected fraction " + p);
    }

    @Test
    void sameSeedSameRowsOtherSeedOtherRows() {
        World w = new World(Scenarios.load("goals-and-pits"));
        TransitionDataset a = Explorer.explore(w, 5000, 40, 1, null);
        TransitionDataset b = Explorer.explore(w, 5000, 40, 1, null);
        TransitionDataset c = Explorer.explore(w, 5000, 40, 2, null);
        for (int v = 0; v < 4; v++) {
            assertTrue(Arrays.equals(a.columnT(v), b.columnT(v)));
            assertTrue(Arrays.equals(a.columnT1(v), b.columnT1(v)));
        }
        assertTrue(Arrays.equals(a.actions(), b.actions()));
        assertFalse(Arrays.equals(a.columnT(0), c.columnT(0)));
    }

    @Test
    void progressIsReportedUpToTheTotal() {
        World w = new World(Scenarios.load("one-goal"));
        List<Long> seen = new ArrayList<>();
        Explorer.explore(w, 200_000, 40, 1, seen::add);
        assertEquals(200_000L, seen.get(seen.size() - 1));
        for (int i = 1; i < seen.size(); i++) {
            assertTrue(seen.get(i) > seen.get(i - 1));
        }
        assertTrue(seen.size() > 2);
    }

    @Test
    void rejectsBadCounts() {
        World w = new World(Scenarios.load("one-goal"));
        assertThrows(IllegalArgumentException.class, () -> Explorer.explore(w, 0, 40, 1, null));
        assertThrows(IllegalArgumentException.class, () -> Explorer.explore(w, 10, 0, 1, null));
    }
}
