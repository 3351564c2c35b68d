package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.chart.Figure;
import io.github.qualmdp.files.RunLayout;
import io.github.qualmdp.files.RunStatus;
import io.github.qualmdp.learn.CompiledPolicy;
import io.github.qualmdp.learn.Diagnostics;
import io.github.qualmdp.learn.ModelJson;
import io.github.qualmdp.viewer.ViewerPanel;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.SplittableRandom;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;

/**
 * Issue 14, "logs first class": a log from outside the simulator (its own variable names, a nominal
 * variable of its own, a 20 x 20 area, compass actions, the reward of the state reached) goes
 * through {@code learn} to a folder with report.md, diagnostics and figures that the viewer opens
 * and {@code figures} redraws byte for byte; {@code --reward-of} changes what is learned and the
 * wrong one is warned about.
 */
class LogsFirstClassTest {
    @TempDir
    static Path tmp;
    static Path log;
    static Path atT1;
    static CliHarness.Result learnedT1;

    static final List<String> ACTIONS = List.of("east", "west", "north", "south");

    /** Rewarded on arrival: 5 for reaching px, py > 15. */
    static double reward(double px, double py) {
        return px > 15 && py > 15 ? 5 : 0;
    }

    /** A random walk: episodes of 40 moves of about 1 from uniform starts, clipped to [0, 20]^2. */
    static String randomWalk(int rows, long seed) {
        SplittableRandom rng = new SplittableRandom(seed);
        StringBuilder b = new StringBuilder("px_t,py_t,mode_t,action,px_t1,py_t1,mode_t1,reward\n");
        double px = 0;
        double py = 0;
        String mode = "slow";
        for (int r = 0; r < rows; r++) {
            if (r % 40 == 0) {
                px = 20 * rng.nextDouble();
                py = 20 * rng.nextDouble();
                mode = rng.nextBoolean() ? "slow" : "fast";
            }
            int a = rng.nextInt(4);
            double step = mode.equals("fast") ? 1.2 : 0.8;
            double nx = Math.max(0, Math.min(20, px + (a == 0 ? step : a == 1 ? -step : 0) + 0.1 * rng.nextGaussian()));
            double ny = Math.max(0, Math.min(20, py + (a == 2 ? step : a == 3 ? -step : 0) + 0.1 * rng.nextGaussian()));
            String nm = rng.nextDouble() < 0.05 ? (mode.equals("slow") ? "fast" : "slow") : mode;
            b.append(String.format(Locale.ROOT, "%.6f,%.6f,%s,%s,%.6f,%.6f,%s,%s%n", px, py, mode, ACTIONS.get(a), nx,
                    ny, nm, ScenarioFree.num(reward(nx, ny))));
            px = nx;
            py = ny;
            mode = nm;
        }
        return b.toString();
    }

    /** Number formatting without a scenario. */
    static final class ScenarioFree {
        static String num(double v) {
            return v == Math.rint(v) ? Long.toString((long) v) : Double.toString(v);
        }
    }

    @BeforeAll
    static void learn() throws IOException {
        log = Files.writeString(tmp.resolve("robot.csv"), randomWalk(6000, 11));
        atT1 = tmp.resolve("t1");
        learnedT1 = CliHarness.run("learn", "--data", log.toString(), "--out", atT1.toString(), "--reward-of", "t1",
                "--grid-cell", "2");
    }

    @Test
    void aLogsFolderHoldsReportDiagnosticsAndFiguresAndIsComplete() throws IOException {
        assertEquals(0, learnedT1.status(), learnedT1.err());
        assertFalse(learnedT1.err().contains("warning"), "the right reward time is not warned about: " + learnedT1.err());
        assertEquals(RunStatus.State.COMPLETE, RunStatus.status(atT1).state());
        String report = Files.readString(atT1.resolve(RunLayout.REPORT));
        for (String part : List.of("# qualmdp learn", "## Q-tree", "## Policy", "## Data diagnostics",
                "### Samples per q-state and action", "### Unseen configurations", "state at t+1",
                "| q-state | samples | east | west | north | south |", "mode_t1 depends on")) {
            assertTrue(report.contains(part), "report.md holds " + part);
        }
        Diagnostics d = Diagnostics.read(atT1.resolve(RunLayout.DIAGNOSTICS));
        assertEquals(6000, d.rows());
        assertEquals(6000, d.qstates().stream().mapToInt(Diagnostics.QStateSamples::samples).sum(),
                "every row counted once");
        assertEquals("px", d.coverage().x());
        assertEquals("py", d.coverage().y());
        assertEquals(6000, java.util.Arrays.stream(d.coverage().counts()).flatMapToInt(java.util.Arrays::stream).sum());
        assertEquals("t1", d.rewardFit().used());
        assertTrue(d.rewardFit().atT1().leaves() < d.rewardFit().atT().leaves(), "at t+1 the rewards fit: "
                + d.rewardFit());
        for (String f : List.of("reward-tree.png", "partition.png", "policy.png", "values.png", "coverage.png",
                "policy-grid.png", "values-grid.png", "partition-grid.png")) {
            BufferedImage img = ImageIO.read(atT1.resolve(f).toFile());
            assertNotNull(img, f);
            assertTrue(img.getWidth() >= 400 && img.getHeight() >= 400, f);
        }
        assertFalse(Files.exists(atT1.resolve("area.png")), "no simulator, no area");
        assertFalse(Files.exists(atT1.resolve("policy-oracle.png")), "no simulator, no oracle");
    }

    @Test
    void theRewardOfTheStateReachedGivesASmallQTreeAndAPolicyTowardsTheGoal() throws IOException {
        assertEquals(0, learnedT1.status(), learnedT1.err());
        CompiledPolicy p = ModelJson.readPolicy(atT1.resolve(RunLayout.MODEL));
        int q = p.abstraction().qtree().size();
        assertTrue(q <= 6, "the goal's box and a few more: " + q + " q-states");
        for (double[] at : new double[][] {{3, 3}, {8, 3}, {3, 10}}) {
            String a = p.actionNames().get(p.act(new double[] {at[0], at[1], 0}));
            assertTrue(a.equals("east") || a.equals("north"), "towards px, py > 15 from " + at[0] + "," + at[1]
                    + ": " + a);
        }
        // the same log read with the reward at t: J48 sees noise, and learn says so
        Path atT = tmp.resolve("t");
        CliHarness.Result r = CliHarness.run("learn", "--data", log.toString(), "--out", atT.toString(), "--no-grid");
        assertEquals(0, r.status(), r.err());
        assertTrue(r.err().contains("warning") && r.err().contains("--reward-of t1"), r.err());
        assertTrue(Files.readString(atT.resolve(RunLayout.REPORT)).contains("**Warning:**"));
        int qt = ModelJson.readPolicy(atT.resolve(RunLayout.MODEL)).abstraction().qtree().size();
        assertTrue(qt > 2 * q, "the reward at t spreads over many leaves: " + qt + " against " + q);
    }

    @Test
    void theViewerOpensTheFolderAndFiguresRedrawsItByteForByte() throws IOException {
        assertEquals(0, learnedT1.status(), learnedT1.err());
        ViewerPanel.Loaded l = ViewerPanel.load(atT1);
        assertTrue(l.run().scenario() == null, "a log's folder has no scenario");
        List<String> tabs = l.figures().stream().map(Figure::file).toList();
        assertEquals(List.of("reward-tree.png", "partition.png", "policy.png", "policy-grid.png", "values.png",
                "values-grid.png", "partition-grid.png", "coverage.png"), tabs);
        ViewerPanel panel = new ViewerPanel((t, m) -> {
            throw new AssertionError(t + ": " + m);
        });
        assertTrue(panel.openNow(atT1));
        assertEquals(tabs.size(), panel.tabs().getTabCount());
        assertEquals(null, panel.pickedScenario(), "no scenario is shown for a log");
        assertTrue(io.github.qualmdp.viewer.HoverInfo.describe(l.run(), null, 17, 17).contains("px 17"));
        byte[] before = Files.readAllBytes(atT1.resolve("policy.png"));
        Files.delete(atT1.resolve("coverage.png"));
        CliHarness.Result r = CliHarness.run("figures", atT1.toString(), "--force");
        assertEquals(0, r.status(), r.err());
        assertTrue(r.out().contains("coverage.png"), r.out());
        assertArrayEquals(before, Files.readAllBytes(atT1.resolve("policy.png")), "the same files give the same figure");
        assertEquals(RunStatus.State.COMPLETE, RunStatus.status(atT1).state(), "the manifest lists the new files");
    }

    @Test
    void learnJsonHoldsWhatTheTextHolds() throws IOException {
        Path a = tmp.resolve("json");
        CliHarness.Result r = CliHarness.run("learn", "--data", log.toString(), "--out", a.toString(), "--reward-of",
                "t1", "--grid-cell", "2", "--json", "--quiet");
        assertEquals(0, r.status(), r.err());
        assertEquals("", r.err(), "--quiet");
        JsonNode j = new ObjectMapper().readTree(r.out());
        assertEquals(a.toString(), j.get("folder").asText());
        JsonNode models = j.get("record").get("results").get("models");
        // the text of the first run: "<kind> <q> q-states <s> states <nz> transitions, <sweeps> sweeps, ..."
        Matcher m = Pattern.compile("(\\w+)\\s+(\\d+) q-states\\s+(\\d+) states\\s+(\\d+) transitions, (\\d+) sweeps")
                .matcher(learnedT1.out());
        int rows = 0;
        while (m.find()) {
            JsonNode x = models.get(m.group(1));
            assertEquals(Integer.parseInt(m.group(2)), x.get("qStates").asInt());
            assertEquals(Integer.parseInt(m.group(3)), x.get("states").asInt());
            assertEquals(Long.parseLong(m.group(4)), x.get("nonZeros").asLong());
            assertEquals(Integer.parseInt(m.group(5)), x.get("iterations").asInt());
            rows++;
        }
        assertEquals(2, rows, learnedT1.out());
        assertTrue(learnedT1.out().contains("wrote " + atT1));
        assertEquals("t1", j.get("record").get("settings").get("learn").get("rewardOf").asText());
        assertTrue(j.get("warnings").isArray() && j.get("warnings").isEmpty());
    }
}
