package io.github.qualmdp.chart;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.qtree.QTree;

import java.awt.image.BufferedImage;
import java.util.List;

import org.junit.jupiter.api.Test;

/** The reward-tree figure of a tree of thousands of leaves stays within its width, its lower levels collapsed. */
class RewardTreeBoundTest {
    static long grey(BufferedImage img) {
        long n = 0;
        for (int x = 0; x < img.getWidth(); x++) {
            for (int y = 0; y < img.getHeight(); y++) {
                n += (img.getRGB(x, y) & 0xFFFFFF) == 0xCFD8DC ? 1 : 0;
            }
        }
        return n;
    }

    @Test
    void aHugeTreeIsDrawnToTheDepthThatFitsAndASmallOneWhole() {
        QTree huge = QTree.uniformGrid(List.of("a", "b"), new double[] {0, 0}, new double[] {60, 60}, 1);
        assertEquals(3600, huge.size());
        BufferedImage img = RewardTreeFigure.render(huge, new double[] {-1, 1}, "huge", 800, 800);
        assertTrue(img.getWidth() <= RewardTreeFigure.MAX_WIDTH, img.getWidth() + " px");
        assertTrue(grey(img) > 1000, "collapsed subtrees drawn: " + grey(img));
        QTree small = QTree.uniformGrid(List.of("a", "b"), new double[] {0, 0}, new double[] {2, 2}, 1);
        BufferedImage whole = RewardTreeFigure.render(small, new double[] {-1, 1}, "small", 800, 800);
        assertEquals(800, whole.getWidth());
        assertTrue(grey(whole) < 50, "nothing collapsed in a tree that fits: " + grey(whole));
    }
}
