package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.learn.Limits;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.scenario.Scorable;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Locale;
import java.util.SplittableRandom;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.lifecycle.AfterContainer;
import net.jqwik.api.lifecycle.BeforeContainer;

/**
 * Issue 36: scenarios of many regions and obstacles (none to tens of thousands; rectangles and
 * circles anywhere in the area; rewards equal to the default, of every sign and up to the largest
 * magnitude; regions under obstacles or covering the whole area). The scenario check that a run
 * or an evaluation makes before any work answers within 2 s, and a scenario it lets through can
 * be scored: some free position earns another reward than some other. Through the command line
 * ({@code run}, the first of every ten), a scenario beyond the limits is refused in one line
 * naming the limit and {@code --limit}, never a hang.
 */
class ManyShapesFuzzTest {
    static Path dir;

    @BeforeContainer
    static void setUp() {
        dir = Fuzz.tempDir("qualmdp-shapes-fuzz");
    }

    @AfterContainer
    static void tearDown() {
        Fuzz.delete(dir);
    }

    static final int[] COUNTS = {0, 1, 2, 3, 10, 49, 50, 51, 200, 999, 1000, 1001, 5000, 20_000};
    static final double[] REWARDS = {0, 0, 1, -1, 10, -10, 1e100, -1e100, 1e-300};

    /** A scenario of one-goal's area and step with a random crowd of regions and obstacles, as JSON. */
    static String crowd(long seed) {
        SplittableRandom r = new SplittableRandom(seed);
        int regions = COUNTS[r.nextInt(COUNTS.length)];
        int obstacles = r.nextInt(3) == 0 ? COUNTS[r.nextInt(COUNTS.length)] : r.nextInt(4);
        double defaultReward = REWARDS[r.nextInt(REWARDS.length)];
        StringBuilder b = new StringBuilder("{\"name\": \"crowd-" + Long.toHexString(seed) + "\", \"area\": {\"xMin\": 0, "
                + "\"xMax\": 10, \"yMin\": 0, \"yMax\": 10}, \"step\": 0.5, \"start\": {\"x\": 0.01, \"y\": 0.01}, "
                + "\"defaultReward\": " + defaultReward + ", \"regions\": [");
        for (int i = 0; i < regions; i++) {
            b.append(i == 0 ? "" : ", ");
            double reward = r.nextInt(3) == 0 ? defaultReward : REWARDS[r.nextInt(REWARDS.length)];
            if (r.nextInt(50) == 0) {
                b.append("{\"shape\": \"rect\", \"xMin\": 0, \"xMax\": 10, \"yMin\": 0, \"yMax\": 10, \"reward\": ")
                        .append(reward).append('}');
            } else {
                b.append(shape(r, 2)).insert(b.length() - 1, ", \"reward\": " + reward);
            }
        }
        b.append("], \"obstacles\": [");
        for (int i = 0; i < obstacles; i++) {
            // small, away from the start's corner, so that most crowds stay valid scenarios
            b.append(i == 0 ? "" : ", ").append(shape(r, 0.05));
        }
        return b.append("]}").toString();
    }

    /** A rectangle or circle of side (radius) up to {@code size} inside [0.5, 10] x [0.5, 10]. */
    static String shape(SplittableRandom r, double size) {
        double x = 0.5 + r.nextDouble() * 9;
        double y = 0.5 + r.nextDouble() * 9;
        double s = Math.max(1e-3, r.nextDouble() * size);
        if (r.nextBoolean()) {
            return String.format(Locale.ROOT, "{\"shape\": \"circle\", \"cx\": %s, \"cy\": %s, \"r\": %s}",
                    x, y, Math.min(s, Math.min(Math.min(x, 10 - x), Math.min(y, 10 - y))));
        }
        return String.format(Locale.ROOT, "{\"shape\": \"rect\", \"xMin\": %s, \"xMax\": %s, \"yMin\": %s, \"yMax\": %s}",
                x, Math.min(10, x + s), y, Math.min(10, y + s));
    }

    @Property(tries = 80, seed = "3636")
    void aCrowdOfShapesIsCheckedAtOnceAndRefusedByTheCommandLineWhenBeyondTheLimits(@ForAll long seed)
            throws IOException {
        String json = crowd(seed);
        Path f = dir.resolve("crowd.json");
        Files.writeString(f, json);
        Scenario s;
        try {
            s = Scenarios.read(f);
        } catch (InvalidInputException e) {
            assertTrue(e.getMessage().startsWith(f.toString()) && e.getMessage().indexOf('\n') < 0, e.getMessage());
            return; // a crowd that is not a valid scenario (obstacles over the start, every point covered)
        }
        Limits l = Limits.DEFAULTS;
        boolean scorable = assertTimeoutPreemptively(Duration.ofSeconds(2), () -> {
            try {
                Scorable.require(s, s.step() / 10, l.shapes(), l.obstacles(), "--limit NAME=N raises it");
                return true;
            } catch (InvalidInputException e) {
                assertTrue(e.getMessage().startsWith("scenario " + s.name()) && e.getMessage().indexOf('\n') < 0,
                        e.getMessage());
                return false;
            }
        });
        int shapes = s.regions().size() + s.obstacles().size();
        if (shapes > l.shapes() || s.obstacles().size() > l.obstacles()) {
            assertFalse(scorable, "beyond the limits: " + shapes);
        }
        if (scorable) {
            assertTrue(twoRewards(s), () -> "let through, but one reward everywhere: " + json.substring(0, 300));
        }
        if ((seed & 0xf) < 2 && !scorable) {
            // the command line refuses at once, naming the scenario, before any folder is made
            Path out = dir.resolve("out");
            CliHarness.Result r = Fuzz.run("run", f.toString(), "--out", out.toString(), "--transitions", "200",
                    "--eval-episodes", "5", "--repeat", "1", "--quiet");
            Fuzz.assertRefused(r, "scenario " + s.name(), json.substring(0, Math.min(300, json.length())));
            if (shapes > l.shapes() || s.obstacles().size() > l.obstacles()) {
                assertTrue(r.err().contains("--limit "), r.err());
            }
            assertFalse(Files.exists(out));
        }
        assertEquals(shapes, s.regions().size() + s.obstacles().size());
    }

    /** True when two free points of a fine grid, or a region's centre, earn different rewards. */
    static boolean twoRewards(Scenario s) {
        double seen = Double.NaN;
        int n = 400;
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < n; j++) {
                double r = rewardAt(s, s.area().xMin() + (i + 0.5) * s.area().width() / n,
                        s.area().yMin() + (j + 0.5) * s.area().height() / n);
                if (Double.isNaN(seen)) {
                    seen = r;
                } else if (!Double.isNaN(r) && r != seen) {
                    return true;
                }
            }
        }
        // a region smaller than the grid's spacing
        for (var g : s.regions()) {
            double r = rewardAt(s, (g.shape().minX() + g.shape().maxX()) / 2, (g.shape().minY() + g.shape().maxY()) / 2);
            if (!Double.isNaN(r) && !Double.isNaN(seen) && r != seen) {
                return true;
            }
        }
        return false;
    }

    /** The reward at (x, y), the first region in file order deciding; NaN inside an obstacle. */
    static double rewardAt(Scenario s, double x, double y) {
        if (s.obstacles().stream().anyMatch(o -> o.contains(x, y))) {
            return Double.NaN;
        }
        for (var g : s.regions()) {
            if (g.shape().contains(x, y)) {
                return g.reward();
            }
        }
        return s.defaultReward();
    }
}
