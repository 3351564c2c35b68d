package io.github.qualmdp.eval;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.motion.MotionPrior;
import io.github.qualmdp.refine.RefineOptions;

import org.junit.jupiter.api.Test;

/** Each row of a comparison names its model and how its transitions were estimated. */
class ModelLegendTest {
    @Test
    void thePapersModelNeverHasTheMotionPriorAndTheOthersSayWhetherTheyDo() {
        LearnOptions withPrior = LearnOptions.defaults(0.9).withMotion(MotionPrior.defaults());
        String legend = ModelLegend.markdown(withPrior, 0.5, RefineOptions.defaults());
        String[] lines = legend.split("\n");
        String qualitative = line(lines, "**qualitative**");
        String grid = line(lines, "**grid**");
        String refined = line(lines, "**refined**");
        assertTrue(qualitative.contains("no motion prior"), qualitative);
        assertTrue(grid.contains("0.5 m grid") && grid.contains(MotionPrior.defaults().label()), grid);
        assertTrue(refined.contains(" gap+obstacle+extent+reference+spread+regret") && refined.contains("96 q-states"), refined);

        String off = ModelLegend.markdown(withPrior.withMotion(null), 1.0, null);
        assertTrue(line(off.split("\n"), "**grid**").contains("1.0 m grid over the reward variables"), off);
        assertTrue(line(off.split("\n"), "**grid**").endsWith("no motion prior."), off);
        assertFalse(off.contains("**refined**"), off);
    }

    private static String line(String[] lines, String model) {
        for (String l : lines) {
            if (l.startsWith("- " + model)) {
                return l;
            }
        }
        throw new AssertionError("no line for " + model);
    }
}
