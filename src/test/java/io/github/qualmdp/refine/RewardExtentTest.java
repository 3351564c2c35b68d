package io.github.qualmdp.refine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.QTree;
import io.github.qualmdp.scenario.Area;
import io.github.qualmdp.scenario.Exploration;
import io.github.qualmdp.scenario.Noise;
import io.github.qualmdp.scenario.Point;
import io.github.qualmdp.scenario.Rect;
import io.github.qualmdp.scenario.Region;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

import java.util.List;
import java.util.stream.IntStream;

import org.junit.jupiter.api.Test;

/**
 * {@link RewardExtent} on boxes chosen by hand in an open world with one goal, {@code x} 4–5,
 * {@code y} 4–5 (reward 10): a box that holds only the goal's samples but reaches past them, as a
 * J48 leaf drawn from a few samples does, is cut back to them; a box that its samples fill, a
 * background box, a band too thin to be expected to hold a sample and a band whose neighbours are
 * rewarded too are not split.
 */
class RewardExtentTest {
    private static final int N = 12_000;
    private static final double DENSITY = N / 100.0;
    private static final TransitionDataset DATA;
    private static final Samples SAMPLES;
    private static final RewardExtent CRITERION = new RewardExtent(0, DENSITY);

    static {
        Scenario s = new Scenario("goal", "", new Area(0, 10, 0, 10), 0.5, new Noise(0.1, 0.05), new Point(0.25, 0.25),
                0, List.of(new Region("goal", new Rect(4, 5, 4, 5), 10)), List.of(), true, 0.9,
                new Exploration(N, 40, 5));
        DATA = Explorer.explore(new World(s), N, 40, 5L, x -> { });
        SAMPLES = new Samples(DATA, QTree.uniformGrid(List.of("x", "y"), new double[] {0, 0},
                new double[] {10, 10}, 10));
    }

    /** The rows whose position at t lies in {@code (x0, x1] × (y0, y1]}. */
    private static int[] rows(double x0, double x1, double y0, double y1) {
        return IntStream.range(0, DATA.size())
                .filter(r -> SAMPLES.t[0][r] > x0 && SAMPLES.t[0][r] <= x1 && SAMPLES.t[1][r] > y0
                        && SAMPLES.t[1][r] <= y1)
                .toArray();
    }

    private static Box box(double x0, double x1, double y0, double y1) {
        return Box.domain(new double[] {x0, y0}, new double[] {x1, y1});
    }

    private static double maxX(int[] rows) {
        return IntStream.of(rows).mapToDouble(r -> SAMPLES.t[0][r]).max().orElseThrow();
    }

    @Test
    void aRewardedBoxThatReachesFarPastItsSamplesIsCutBackToThem() {
        int[] goal = rows(4, 5, 4, 5);
        assertTrue(goal.length > 50, "the goal holds samples: " + goal.length);
        for (int r : goal) {
            assertEquals(10, SAMPLES.reward[r], "every sample of the goal is rewarded");
        }
        // the goal's samples in a box 4 m longer: they say nothing of x 5–9
        Candidate c = CRITERION.split(box(4, 9, 4, 5), goal, SAMPLES);
        assertNotNull(c);
        assertEquals(0, c.var());
        double margin = 1 / Math.sqrt(DENSITY);
        assertEquals(maxX(goal) + margin, c.threshold(), 1e-12, "a mean spacing past the last sample");
        assertEquals((9 - c.threshold()) * 1 * 10, c.gain(), 1e-9, "the band's area times the reward");
        // the same band below the samples, on the other variable
        Candidate down = CRITERION.split(box(4, 5, 0, 5), goal, SAMPLES);
        assertNotNull(down);
        assertEquals(1, down.var());
        assertTrue(down.threshold() < 4 && down.threshold() > 3.8, "just below the goal: " + down);
    }

    @Test
    void aBoxItsSamplesFillABackgroundBoxAndAThinBandAreNotSplit() {
        int[] goal = rows(4, 5, 4, 5);
        assertNull(CRITERION.split(box(4, 5, 4, 5), goal, SAMPLES), "the samples fill the goal's box");
        double thin = maxX(goal) + 1 / Math.sqrt(DENSITY) + 2.0 / DENSITY;
        assertNull(CRITERION.split(box(4, thin, 4, 5), goal, SAMPLES),
                "a band where evenly spread samples would leave two of them");
        int[] background = rows(0, 4, 0, 10);
        assertNull(CRITERION.split(box(0, 9, 0, 10), background, SAMPLES),
                "a background box is not cut back, however far it reaches past its samples");
        assertNull(new RewardExtent(10, DENSITY).split(box(4, 9, 4, 5), goal, SAMPLES),
                "rewards equal to the background are not rewarded");
        // a box inside the goal that reaches past its (chosen) samples: the band's neighbours are
        // the goal's samples, so the band is not background
        int[] part = rows(4, 4.45, 4.3, 4.6);
        assertNull(CRITERION.split(box(4, 4.9, 4.3, 4.6), part, SAMPLES), "the band lies inside the goal");
        assertNotNull(CRITERION.split(box(4, 6, 4.3, 4.6), part, SAMPLES),
                "while a band that reaches out of the goal is cut");
        // a domain of no area (every position on one line) gives an infinite density: no split, no NaN
        assertNull(new RewardExtent(0, Double.POSITIVE_INFINITY).split(box(4, 9, 4.5, 4.5), goal, SAMPLES));
    }
}
