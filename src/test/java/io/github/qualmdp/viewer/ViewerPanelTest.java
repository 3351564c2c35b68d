package io.github.qualmdp.viewer;

import io.github.qualmdp.files.RunLayout;
import io.github.qualmdp.files.RunStatus;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import io.github.qualmdp.chart.RunData;
import io.github.qualmdp.cli.Main;
import io.github.qualmdp.sim.World;

import java.awt.GraphicsEnvironment;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The viewer's panel and controller classes, headless. */
class ViewerPanelTest {
    @TempDir
    static Path tmp;
    static Path dir;

    @BeforeAll
    static void runPipeline() {
        dir = tmp.resolve("run");
        assertEquals(0, Main.run("run", "one-goal", "--out", dir.toString(), "--eval-episodes", "200", "--repeat", "1",
                "--oracle-cell", "0.1", "--oracle-samples", "16"));
    }

    @Test
    void aRunThatDidNotFinishIsShownAsIncompleteNotAsARun() throws IOException {
        Path killed = Files.createDirectories(tmp.resolve("killed"));
        for (String f : List.of("scenario.json", "model.json", "grid-model.json")) {
            Files.copy(dir.resolve(f), killed.resolve(f));
        }
        Files.writeString(killed.resolve(io.github.qualmdp.files.RunLayout.IN_PROGRESS),
                io.github.qualmdp.files.RunStatus.json(new io.github.qualmdp.files.RunStatus.InProgress(
                        io.github.qualmdp.files.RunStatus.InProgress.FORMAT, "run", "1-2-3", 4242,
                        "2026-01-01T00:00:00Z", List.of("scenario.json", "model.json", "grid-model.json"))));
        List<String> messages = new ArrayList<>();
        ViewerPanel p = new ViewerPanel((title, msg) -> messages.add(title + ": " + msg));
        assertFalse(p.openNow(killed));
        assertTrue(messages.get(0).contains("did not finish") && messages.get(0).contains("pid 4242"),
                messages.get(0));
    }

    @Test
    void aFolderWithNoRunOrACorruptModelGivesAMessageAndThePanelStaysUsable() throws IOException {
        List<String> messages = new ArrayList<>();
        ViewerPanel p = new ViewerPanel((title, msg) -> messages.add(title + ": " + msg));
        Path empty = Files.createDirectories(tmp.resolve("empty"));
        assertFalse(p.openNow(empty));
        assertEquals(1, messages.size());
        assertTrue(messages.get(0).contains("holds no run"), messages.get(0));
        assertFalse(messages.get(0).contains("Exception"), messages.get(0));

        Path bad = Files.createDirectories(tmp.resolve("bad"));
        Files.copy(dir.resolve("scenario.json"), bad.resolve("scenario.json"));
        Files.writeString(bad.resolve("model.json"), "{ not json");
        assertFalse(p.openNow(bad));
        assertEquals(2, messages.size());
        assertTrue(messages.get(1).contains("model.json") && messages.get(1).contains("not valid JSON"),
                messages.get(1));

        assertTrue(p.openNow(dir));
        assertEquals(2, messages.size());
        assertTrue(p.figures().size() >= 9);
        assertEquals(p.figures().size(), p.tabs().getTabCount());
        assertEquals("one-goal", p.current().scenario().name());
    }

    @Test
    void hoverDescribesPositionQStateSensorsActionAndValue() {
        RunData run = RunData.load(dir);
        String s = HoverInfo.describe(run, null, 0.2, 9.8);
        assertTrue(s.contains("x 0.20 m, y 9.80 m"), s);
        assertTrue(s.contains("boundX low, boundY high"), s);
        double[] st = run.observe(0.2, 9.8);
        String q = run.qualitative().qstates().get(run.qualitative().policy().abstraction().qualify(st)[0]).name();
        assertTrue(s.contains("qualitative: " + q + ","), s);
        assertTrue(s.contains("action " + World.ACTIONS.get(run.qualitative().policy().act(st))), s);
        assertTrue(s.contains("oracle: action " + World.ACTIONS.get(run.oracle().act(st))), s);
        assertTrue(HoverInfo.describe(run, run.grid(), 5, 5).contains("grid: q"));
        assertEquals("", HoverInfo.describe(run, null, -1, 5));
    }

    @Test
    void exportWritesThePngOfTheShownFigure() throws IOException {
        List<String> messages = new ArrayList<>();
        ViewerPanel p = new ViewerPanel((title, msg) -> messages.add(msg));
        assertTrue(p.openNow(dir));
        Path out = tmp.resolve("exported.png");
        p.export(p.figures().get(0), out);
        assertTrue(messages.isEmpty(), messages.toString());
        assertTrue(ImageIO.read(out.toFile()).getHeight() >= 700);
    }

    @Test
    void exportReplacesAnExistingFileOnlyWhenTheUserSaysSo() throws IOException {
        List<String> messages = new ArrayList<>();
        ViewerPanel p = new ViewerPanel((title, msg) -> messages.add(msg));
        assertTrue(p.openNow(dir));
        Path mine = Files.writeString(tmp.resolve("mine.png"), "my picture");
        p.export(p.figures().get(0), mine);
        assertEquals(1, messages.size(), messages.toString());
        assertTrue(messages.get(0).contains(mine + ": exists"), messages.get(0));
        assertEquals("my picture", Files.readString(mine));
        p.export(p.figures().get(0), mine, true);
        assertTrue(ImageIO.read(mine.toFile()).getHeight() >= 700);
    }

    @Test
    void theRunPanelRunsTheSameCommandAsTheTerminal() {
        RunRequest r = new RunRequest("one-goal", Path.of("out/x"), 7, 5000, 3, 2, "bdeu");
        assertEquals(List.of("run", "one-goal", "--out", Path.of("out/x").toString(), "--seed", "7", "--transitions",
                "5000", "--j48-min-leaf", "3", "--max-parents", "2", "--score", "bdeu"), r.args());
        List<String> c = PipelineRun.command(r);
        assertTrue(c.contains("io.github.qualmdp.cli.Main"));
        assertEquals(r.args(), c.subList(c.size() - r.args().size(), c.size()));
        // and the arguments parse: the same options exist on 'run'
        assertEquals(0, Main.run(new String[] {"run", "--help"}));
    }

    @Test
    void viewWithoutADisplayExitsTwoWithAMessage() {
        assumeTrue(GraphicsEnvironment.isHeadless());
        PrintStream old = System.err;
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int code;
        try {
            System.setErr(new PrintStream(err, true, StandardCharsets.UTF_8));
            code = Main.run("view", dir.toString());
        } finally {
            System.setErr(old);
        }
        assertEquals(2, code);
        assertTrue(err.toString(StandardCharsets.UTF_8).contains("no display"), err.toString(StandardCharsets.UTF_8));
    }
}
