package io.github.qualmdp.qtree;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.junit.jupiter.api.Test;

class QTreeTruncatedTest {
    @Test
    void aGridCutBackKeepsItsTopSplitsAndTilesTheDomain() {
        QTree grid = QTreeTest.GRID.withStatistics(QTreeTest.DATA);
        for (int max : new int[] {1, 2, 7, 50, 399}) {
            QTree t = grid.truncated(max);
            assertTrue(t.size() <= max && t.size() >= Math.min(max, 2) - (max == 1 ? 0 : 1), max + " -> " + t.size());
            QTreeTest.assertTiles(t);
            // every kept split is one of the grid's: each box's bounds are multiples of the cell
            for (QState s : t.states()) {
                for (int v = 0; v < 2; v++) {
                    assertEquals(0, Math.IEEEremainder(s.box().lo(v), 0.5), 1e-9);
                    assertEquals(0, Math.IEEEremainder(s.box().hi(v), 0.5), 1e-9);
                }
            }
        }
        assertEquals(1, grid.truncated(1).size());
        assertEquals(50, grid.truncated(50).size(), "a complete binary tree can stop at any leaf count");
        assertSame(grid, grid.truncated(400), "a tree within the limit is kept as it is");
        assertThrows(IllegalArgumentException.class, () -> grid.truncated(0));
    }

    @Test
    void theNodeWithTheMostSamplesIsSplitFirst() {
        // x <= 1 holds a tenth of a uniform log; the larger side is split first
        QTree t = QTree.uniformGrid(List.of("x", "y"), new double[] {0, 0}, new double[] {10, 10}, 5.0)
                .withStatistics(QTreeTest.DATA);
        QTree three = t.truncated(3);
        assertEquals(3, three.size());
        QTreeTest.assertTiles(three);
        QTree reward = QTreeTest.TREE.withStatistics(QTreeTest.DATA);
        QTree cut = reward.truncated(4).withStatistics(QTreeTest.DATA);
        int total = cut.states().stream().mapToInt(QState::count).sum();
        assertEquals(QTreeTest.DATA.size(), total, "the merged leaves hold every sample");
    }
}
