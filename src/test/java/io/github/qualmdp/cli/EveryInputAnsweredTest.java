package io.github.qualmdp.cli;

import io.github.qualmdp.files.RunLayout;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.data.TransitionIO;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.function.UnaryOperator;
import java.util.zip.GZIPOutputStream;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Issue 36, one test per numbered case: every input gets an answer (the right result, or exit 2
 * with one line naming the input and what was expected), within seconds, never a trace, an exit 1
 * for the user's input, or {@code NaN} printed as a result.
 */
class EveryInputAnsweredTest {
    /** The issue's {@code FAST}, a little faster still. */
    static final String[] FAST = {"--transitions", "1000", "--eval-episodes", "20", "--repeat", "1", "--oracle-samples",
        "4"};
    static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    static Path tmp;
    /** A 2,000-row one-goal exploration as CSV. */
    static Path log;
    static String logText;

    @BeforeAll
    static void makeLog() throws IOException {
        log = tmp.resolve("log.csv");
        TransitionIO.writeCsv(Explorer.explore(new World(Scenarios.load("one-goal")), 2000, 40, 1, null), log, false);
        logText = Files.readString(log);
    }

    /** One-goal with {@code edit} applied, written as NAME.json. */
    static Path scenario(String name, UnaryOperator<ObjectNode> edit) throws IOException {
        ObjectNode s = (ObjectNode) JSON.readTree(Scenarios.text("one-goal"));
        s.put("name", name);
        s = edit.apply(s);
        Path f = tmp.resolve(name.replaceAll("[^A-Za-z0-9-]", "_") + ".json");
        Files.writeString(f, JSON.writeValueAsString(s));
        return f;
    }

    static String[] with(String[] base, String... more) {
        List<String> l = new ArrayList<>(List.of(more));
        l.addAll(List.of(base));
        return l.toArray(String[]::new);
    }

    static CliHarness.Result within(int seconds, String... args) {
        return assertTimeoutPreemptively(Duration.ofSeconds(seconds), () -> CliHarness.run(args),
                () -> "no answer within " + seconds + " s: " + String.join(" ", args));
    }

    /** Exit 2, one line starting with {@code qualmdp: }, containing every one of {@code words}. */
    static void refused(CliHarness.Result r, String... words) {
        assertEquals(2, r.status(), () -> "exit " + r.status() + ": " + r.err());
        String err = r.err();
        assertEquals(1, err.lines().count(), () -> "one line: " + err);
        assertTrue(err.startsWith("qualmdp: "), err);
        assertFalse(err.contains("Exception") || err.contains("internal error") || err.contains("\tat "), err);
        assertFalse(err.matches("(?s).*\\b[A-Z][A-Za-z]+\\[[a-zA-Z]+=.*"), () -> "a Java record in: " + err);
        for (String w : words) {
            assertTrue(err.contains(w), () -> "does not say '" + w + "': " + err);
        }
    }

    static ObjectNode rect(ObjectNode parent, double xMin, double xMax, double yMin, double yMax) {
        ObjectNode r = parent.objectNode();
        r.put("shape", "rect").put("xMin", xMin).put("xMax", xMax).put("yMin", yMin).put("yMax", yMax);
        return r;
    }

    // ------------------------------------------------------------------------------------ hangs

    /** Case 1: 10,000 goals, or 10,000 small obstacles, are refused at once, naming the limit and --limit. */
    @Test
    void case01ThousandsOfRegionsAreRefusedNamingTheLimit() throws IOException {
        Path goals = scenario("goals10k", s -> {
            ArrayNode a = s.putArray("regions");
            for (int i = 0; i < 10_000; i++) {
                a.add(rect(s, (i % 100) * 0.1, (i % 100) * 0.1 + 0.05, (i / 100) * 0.1, (i / 100) * 0.1 + 0.05)
                        .put("reward", 1));
            }
            return s;
        });
        Path obstacles = scenario("obstacles10k", s -> {
            ArrayNode a = s.putArray("obstacles");
            for (int i = 0; i < 10_000; i++) {
                a.add(rect(s, (i % 100) * 0.1 + 0.02, (i % 100) * 0.1 + 0.03, (i / 100) * 0.1 + 0.02,
                        (i / 100) * 0.1 + 0.03));
            }
            return s;
        });
        for (Path f : List.of(goals, obstacles)) {
            Path out = tmp.resolve("o1-" + f.getFileName());
            refused(within(20, with(FAST, "run", f.toString(), "--quiet", "--out", out.toString())), "10,000",
                    "--limit shapes=N");
            assertFalse(Files.exists(out));
        }
    }

    /** Case 2: a log of x, y scaled by 1e-300 or 1e-320 (subnormal) learns, grid on, in seconds. */
    @Test
    void case02LogsOfTinyMagnitudesLearn() throws IOException {
        for (double f : new double[] {1e-300, 1e-320}) {
            Path scaled = tmp.resolve("scaled-" + f + ".csv");
            Files.writeString(scaled, scale(logText, f));
            Path out = tmp.resolve("o2-" + f);
            CliHarness.Result r = within(30, "learn", "--data", scaled.toString(), "--out", out.toString(), "--quiet");
            assertEquals(0, r.status(), r.err());
            assertTrue(Files.exists(out.resolve("grid-model.json")));
        }
    }

    /** x_t, y_t, x_t1, y_t1 (columns 0, 1, 5, 6) times {@code f}. */
    static String scale(String csv, double f) {
        StringBuilder b = new StringBuilder();
        for (String line : csv.split("\n")) {
            if (b.length() == 0) {
                b.append(line).append('\n');
                continue;
            }
            String[] c = line.split(",", -1);
            for (int i : new int[] {0, 1, 5, 6}) {
                c[i] = Double.toString(Double.parseDouble(c[i]) * f);
            }
            b.append(String.join(",", c)).append('\n');
        }
        return b.toString();
    }

    /** Case 3: a discount of 0.999999 is refused before the work, naming the horizon and --limit. */
    @Test
    void case03ADiscountNearOneIsRefusedNamingTheHorizonLimit() {
        Path out = tmp.resolve("o3");
        refused(within(20, with(FAST, "run", "one-goal", "--discount", "0.999999", "--quiet", "--out", out.toString())),
                "0.999999", "6,907,752 steps", "--limit horizon=N");
        assertFalse(Files.exists(out));
        refused(within(20, "learn", "--data", log.toString(), "--discount", "0.999999", "--out", out.toString()),
                "--limit horizon=N");
        refused(within(20, "evaluate", "one-goal", "--model", model().toString(), "--discount", "0.999999"),
                "6,907,752 steps", "--discount");
        // a horizon under the limit still runs
        CliHarness.Result r = within(60, with(FAST, "run", "one-goal", "--discount", "0.99", "--quiet", "--out",
                tmp.resolve("o3-ok").toString(), "--oracle-cell", "0.25"));
        assertEquals(0, r.status(), r.err());
    }

    // ------------------------------------------------------------------------------ stack traces

    /** Case 4: a huge --repeat is refused up front; the out-of-memory line itself no longer throws. */
    @Test
    void case04AHugeRepeatIsRefusedAndTheOutOfMemoryLineIsOneLine() {
        Path out = tmp.resolve("o4");
        refused(within(20, "run", "one-goal", "--transitions", "1000", "--eval-episodes", "20", "--repeat",
                "1000000000", "--out", out.toString()), "--repeat", "1 to 1000");
        assertFalse(Files.exists(out));
        // the handler's summary of a command with a positional parameter (it read it as a char[])
        picocli.CommandLine cl = new picocli.CommandLine(new OutOfMemoryProbe());
        java.io.StringWriter err = new java.io.StringWriter();
        picocli.CommandLine real = Cli.commandLine();
        cl.setExecutionStrategy(real.getExecutionStrategy());
        cl.setExecutionExceptionHandler(real.getExecutionExceptionHandler());
        cl.setErr(new java.io.PrintWriter(err, true));
        int status = cl.execute("one-goal", "--transitions", "2000000000");
        assertEquals(Cli.INTERNAL_ERROR, status, err.toString());
        assertTrue(err.toString().startsWith("qualmdp: out of memory: 'probe one-goal --transitions 2000000000'"),
                err.toString());
        assertEquals(1, err.toString().lines().count(), err.toString());
    }

    /** A command with a positional parameter that runs out of memory. */
    @picocli.CommandLine.Command(name = "probe")
    static final class OutOfMemoryProbe implements java.util.concurrent.Callable<Integer> {
        @picocli.CommandLine.Parameters(index = "0")
        String scenario;

        @picocli.CommandLine.Option(names = "--transitions")
        int transitions;

        @Override
        public Integer call() {
            throw new OutOfMemoryError("Java heap space");
        }
    }

    // ------------------------------------------------------------------------- silently wrong

    /** Case 5: every degenerate scenario, and an oracle coarser than a step, is refused, never scored NaN. */
    @Test
    void case05DegenerateScenariosAreRefusedNotScoredNaN() throws IOException {
        Path out = tmp.resolve("o5");
        refused(within(20, with(FAST, "run", "one-goal", "--oracle-cell", "100", "--out", out.toString())),
                "--oracle-cell", "coarser than the step");
        Path inside = scenario("goal-in-obstacle", s -> {
            s.putArray("obstacles").add(rect(s, 7, 9.5, 7.5, 9.5));
            return s;
        });
        Path none = scenario("no-regions", s -> {
            s.putArray("regions");
            return s;
        });
        Path constant = scenario("constant", s -> {
            s.put("defaultReward", 10);
            return s;
        });
        Path whole = scenario("whole", s -> {
            s.putArray("regions").add(rect(s, 0, 10, 0, 10).put("reward", 10));
            return s;
        });
        for (Path f : List.of(inside, none, constant, whole)) {
            CliHarness.Result r = within(20, with(FAST, "run", f.toString(), "--out", out.toString()));
            refused(r, "scenario", "the normalized score is undefined");
            assertFalse(r.out().contains("NaN"), r.out());
            assertFalse(Files.exists(out));
        }
        // evaluate in a scenario with no regions
        Path model = tmp.resolve("o5-model");
        assertEquals(0, CliHarness.run("learn", "--data", log.toString(), "--out", model.toString(), "--quiet",
                "--no-grid", "--no-exports").status());
        CliHarness.Result r = within(20, "evaluate", none.toString(), "--model", model.resolve("model.json").toString(),
                "--eval-episodes", "20");
        refused(r, "no regions", "the normalized score is undefined");
        assertFalse(r.out().contains("NaN"), r.out());
    }

    /** Case 5, run.json: an undefined number is stored as null, as --json prints it, never the string "NaN". */
    @Test
    void case05UndefinedNumbersInTheRunRecordAreNull() throws IOException {
        io.github.qualmdp.files.RunRecord rec = io.github.qualmdp.files.RunRecord.of("run", List.of(), null, null,
                null, null, new io.github.qualmdp.files.RunRecord.Results(Double.NaN, 1.0, java.util.Map.of("grid",
                        new io.github.qualmdp.files.RunRecord.ModelResult(1, 9, 9, 1, 0, Double.POSITIVE_INFINITY,
                                1.0, Double.NaN))));
        Path dir = tmp.resolve("o5-record");
        try (io.github.qualmdp.files.RunFolder.Session s = io.github.qualmdp.files.RunFolder.open(dir, "run",
                io.github.qualmdp.files.RunLayout.RECORD, List.of(), false)) {
            s.commit(rec);
        }
        String json = Files.readString(dir.resolve(io.github.qualmdp.files.RunLayout.RECORD));
        assertFalse(json.contains("NaN") || json.contains("Infinity"), json);
        assertTrue(json.contains("\"score\" : null") && json.contains("\"oracleJ\" : null"), json);
    }

    /** A model learned from the log ({@code --no-grid}), once. */
    static Path model() {
        Path m = tmp.resolve("learned");
        if (!Files.exists(m.resolve("model.json"))) {
            CliHarness.Result r = CliHarness.run("learn", "--data", log.toString(), "--out", m.toString(), "--quiet",
                    "--no-grid", "--no-exports");
            assertEquals(0, r.status(), r.err());
        }
        return m.resolve("model.json");
    }

    /** Case 6: a model learned on a 10 x 10 m area is refused in a 20 x 10 m scenario, as a smaller area is. */
    @Test
    void case06AModelOfPartOfTheAreaIsRefused() throws IOException {
        Path wide = scenario("wide", s -> {
            ((ObjectNode) s.get("area")).put("xMax", 20);
            return s;
        });
        refused(within(20, "evaluate", wide.toString(), "--model", model().toString(), "--eval-episodes", "20"),
                model().toString(), "does not match the area of scenario wide");
    }

    /** Case 7: scenario names that differ only outside ASCII get folders of their own. */
    @Test
    void case07NamesThatDifferOutsideAsciiKeepTheirFoldersApart() {
        String a = io.github.qualmdp.files.RunLayout.clean("g\u00f8al-\u30b4\u30fc\u30eb-\ud83d\ude00");
        String b = io.github.qualmdp.files.RunLayout.clean("g\u00f8al-\u30b4\u30fc\u30eb-\ud83d\ude01");
        String lone = io.github.qualmdp.files.RunLayout.clean("a\ud800b");
        assertFalse(a.equals(b), a);
        assertFalse(lone.equals("a_b") || lone.equals(io.github.qualmdp.files.RunLayout.clean("a_b")), lone);
        assertTrue(a.startsWith("g\u00f8al-\u30b4\u30fc\u30eb-_-"), a);
        for (String n : List.of(a, b, lone)) {
            assertTrue(io.github.qualmdp.files.RunLayout.isPlainName(n), n);
            assertEquals(1, io.github.qualmdp.files.RunLayout.defaultFolder(n).getNameCount() - 1, n);
        }
        // ASCII names keep their folders
        assertEquals("one-goal", io.github.qualmdp.files.RunLayout.clean("one-goal"));
    }

    /** Case 8: act refuses to write its answers over its own --states (or --model), even with --force. */
    @Test
    void case08ActNeverReplacesItsInput() throws IOException {
        Path states = tmp.resolve("states.csv");
        String text = "x,y,boundX,boundY\n1,1,none,none\n";
        Files.writeString(states, text);
        refused(within(20, "act", "--model", model().toString(), "--states", states.toString(), "--out",
                states.toString(), "--force"), states.toString(), "--states");
        assertEquals(text, Files.readString(states));
        Path same = states.getParent().resolve(".").resolve(states.getFileName());
        refused(within(20, "act", "--model", model().toString(), "--states", states.toString(), "--out",
                same.toString(), "--force"), "--states");
        Path copy = tmp.resolve("model-copy.json");
        Files.copy(model(), copy, java.nio.file.StandardCopyOption.REPLACE_EXISTING);
        refused(within(20, "act", "--model", copy.toString(), "--states", states.toString(), "--out", copy.toString(),
                "--force"), "--model");
    }

    /** Case 9: refinement flags out of range are refused even without --refine. */
    @Test
    void case09RefineFlagsAreCheckedWithoutRefine() {
        String[][] bad = {{"--refine-budget", "0"}, {"--refine-budget", "-1"}, {"--refine-rounds", "-1"},
            {"--refine-min-samples", "-1"}};
        for (String[] b : bad) {
            Path out = tmp.resolve("o9");
            refused(within(20, "learn", "--data", log.toString(), "--out", out.toString(), b[0], b[1]), b[0]);
            assertFalse(Files.exists(out));
            refused(within(20, with(FAST, "run", "one-goal", "--out", out.toString(), b[0], b[1])), b[0]);
        }
    }

    // ------------------------------------------------------ exit 1 where the input is at fault

    /** Case 10: rewards of +-1e308, in a scenario or a log, are refused naming the input, never exit 1. */
    @Test
    void case10HugeRewardsAreTheInputsFault() throws IOException {
        Path big = scenario("big-rewards", s -> {
            s.put("defaultReward", -1e308);
            ((ObjectNode) s.get("regions").get(0)).put("reward", 1e308);
            return s;
        });
        refused(within(20, with(FAST, "run", big.toString(), "--out", tmp.resolve("o10").toString())),
                "scenario big-rewards", "reward", "1.0E100");
        // the scenario file itself still reads (and writes back) as it is; a log has the same bound
        assertEquals(io.github.qualmdp.data.TransitionDataset.MAX_REWARD, io.github.qualmdp.scenario.Scorable.MAX_REWARD);
        StringBuilder b = new StringBuilder();
        for (String line : logText.split("\n")) {
            if (b.length() == 0) {
                b.append(line).append('\n');
                continue;
            }
            int comma = line.lastIndexOf(',');
            b.append(line, 0, comma + 1).append(Double.parseDouble(line.substring(comma + 1)) > 0 ? "1e308" : "-1e308")
                    .append('\n');
        }
        Path rewards = tmp.resolve("rewards.csv");
        Files.writeString(rewards, b.toString());
        refused(within(20, "learn", "--data", rewards.toString(), "--out", tmp.resolve("o10").toString()),
                rewards + ":2:", "reward");
        // rewards of 1e100 are still learned and scored
        Path large = scenario("large-rewards", s -> {
            ((ObjectNode) s.get("regions").get(0)).put("reward", 1e100);
            return s;
        });
        CliHarness.Result r = within(60, with(FAST, "run", large.toString(), "--quiet", "--oracle-cell", "0.25", "--out",
                tmp.resolve("o10-ok").toString()));
        assertEquals(0, r.status(), r.err());
        assertFalse(r.out().contains("NaN") || r.out().contains("Infinity"), r.out());
    }

    /** Case 11: columns Q_t, Q_t1 are refused naming the file and the clash. */
    @Test
    void case11ColumnsNamedQAreRefused() throws IOException {
        Path q = tmp.resolve("q.csv");
        int nl = logText.indexOf('\n');
        Files.writeString(q, logText.substring(0, nl).replace("x_", "Q_") + logText.substring(nl));
        refused(within(20, "learn", "--data", q.toString(), "--out", tmp.resolve("o11").toString()), q.toString(),
                "'Q_t'", "q-state");
    }

    // ------------------------------------------------------------------ valid input refused

    /** Case 12: CR-only line endings, and a mix of \n, \r\n and \r, read as the same log. */
    @Test
    void case12CrOnlyAndMixedLineEndingsAreRead() throws IOException {
        Path cr = tmp.resolve("cr.csv");
        Files.writeString(cr, logText.replace("\n", "\r"));
        Path mixed = tmp.resolve("mixed.csv");
        StringBuilder b = new StringBuilder();
        String[] ends = {"\n", "\r\n", "\r"};
        String[] lines = logText.split("\n");
        for (int i = 0; i < lines.length; i++) {
            b.append(lines[i]).append(ends[i % 3]);
        }
        Files.writeString(mixed, b.toString());
        var base = TransitionIO.read(log);
        for (Path f : List.of(cr, mixed)) {
            var d = TransitionIO.read(f);
            assertEquals(base.size(), d.size(), f.toString());
            for (int v = 0; v < base.schema().size(); v++) {
                assertTrue(java.util.Arrays.equals(base.columnT(v), d.columnT(v)), f + " column " + v);
                assertTrue(java.util.Arrays.equals(base.columnT1(v), d.columnT1(v)), f + " column " + v);
            }
            assertTrue(java.util.Arrays.equals(base.rewards(), d.rewards()), f.toString());
            CliHarness.Result r = within(30, "learn", "--data", f.toString(), "--out",
                    tmp.resolve("o12-" + f.getFileName()).toString(), "--quiet", "--no-grid", "--no-exports");
            assertEquals(0, r.status(), r.err());
        }
    }

    // -------------------------------------------------------------------------------- unclear

    /** Case 13: a folder, a FIFO or /dev/null as the scenario is named for what it is. */
    @Test
    void case13AFolderOrDeviceAsTheScenarioIsNamedAsSuch() throws IOException, InterruptedException {
        Path dir = Files.createDirectories(tmp.resolve("a-folder"));
        refused(within(20, "run", dir.toString(), "--out", tmp.resolve("o13").toString()), dir.toString(), "is a folder");
        refused(within(20, "explore", dir.toString(), "--out", tmp.resolve("o13.arff").toString()), "is a folder");
        if (Files.exists(Path.of("/dev/null"))) {
            refused(within(20, "run", "/dev/null", "--out", tmp.resolve("o13").toString()), "/dev/null",
                    "not a regular file");
        }
        Path fifo = tmp.resolve("fifo");
        Process p = new ProcessBuilder("mkfifo", fifo.toString()).start();
        if (p.waitFor() == 0) {
            refused(within(20, "run", fifo.toString(), "--out", tmp.resolve("o13").toString()), fifo.toString(),
                    "not a regular file");
        }
    }

    /** Case 14: nesting 2,000 deep and a 5,000-digit number are named in words, with the line, not Jackson's names. */
    @Test
    void case14JsonBeyondTheParsersLimitsIsNamedInWords() throws IOException {
        Path deep = tmp.resolve("deep.json");
        Files.writeString(deep, "{\"name\": \"d\",\n \"regions\": " + "[".repeat(2000) + "]".repeat(2000) + "}");
        refused(within(20, "run", deep.toString(), "--out", tmp.resolve("o14").toString()), deep + ":2:",
                "nested more than 1000 deep");
        Path digits = tmp.resolve("digits.json");
        Files.writeString(digits, Scenarios.text("one-goal").replace("\"step\": 0.5", "\"step\": 0." + "5".repeat(5000)));
        refused(within(20, "run", digits.toString(), "--out", tmp.resolve("o14").toString()), digits + ":",
                "more than 1000 digits");
        Path model = tmp.resolve("deep-model.json");
        Files.writeString(model, "{\"format\": \"qualmdp-model/1\", \"x\": " + "[".repeat(2000) + "]".repeat(2000) + "}");
        CliHarness.Result r = within(20, "evaluate", "one-goal", "--model", model.toString());
        refused(r, model.toString(), "nested more than 1000 deep", "line 1");
        for (CliHarness.Result x : List.of(r)) {
            assertFalse(x.err().contains("StreamReadConstraints"), x.err());
        }
    }

    /** Case 15: mismatched variables, shapes and areas are named in words, never as Java records. */
    @Test
    void case15MessagesShowNoJavaRecords() throws IOException {
        Path ab = tmp.resolve("ab.csv");
        int nl = logText.indexOf('\n');
        Files.writeString(ab, logText.substring(0, nl).replace("x_", "a_").replace("y_", "b_") + logText.substring(nl));
        Path m = tmp.resolve("o15");
        assertEquals(0, CliHarness.run("learn", "--data", ab.toString(), "--out", m.toString(), "--quiet", "--no-grid",
                "--no-exports").status());
        CliHarness.Result r = within(20, "evaluate", "one-goal", "--model", m.resolve("model.json").toString());
        refused(r, "are not those of scenario one-goal", "a (numeric)", "x (numeric)");
        assertFalse(r.err().contains("StateVariable"), r.err());
        Path outside = scenario("outside", s -> {
            ((ObjectNode) s.get("regions").get(0)).put("xMax", 11);
            s.putArray("obstacles").add(rect(s, 9, 12, 0, 1));
            return s;
        });
        r = within(20, "run", outside.toString(), "--out", tmp.resolve("o15").toString());
        refused(r, "rect x [7.3, 11] y [7.7, 9.4] is not inside the area x [0, 10] y [0, 10]");
        assertFalse(r.err().contains("Rect[") || r.err().contains("Area["), r.err());
        Path obstacle = scenario("obstacle-outside", s -> {
            s.putArray("obstacles").add(s.objectNode().put("shape", "circle").put("cx", 9.5).put("cy", 5).put("r", 1));
            return s;
        });
        r = within(20, "run", obstacle.toString(), "--out", tmp.resolve("o15").toString());
        refused(r, "circle (9.5, 5) r 1 is not inside the area x [0, 10] y [0, 10]");
    }

    /** Case 16: a gzip log (named .csv.gz, or .csv) learns to the same model files; xz, zstd, bzip2 are named. */
    @Test
    void case16GzipLogsAreReadByContentAndOtherCompressionsNamed() throws IOException {
        ByteArrayOutputStream z = new ByteArrayOutputStream();
        try (GZIPOutputStream g = new GZIPOutputStream(z)) {
            g.write(logText.getBytes(StandardCharsets.UTF_8));
        }
        Path gz = tmp.resolve("log.csv.gz");
        Files.write(gz, z.toByteArray());
        Path named = tmp.resolve("gz-named.csv");
        Files.write(named, z.toByteArray());
        Path plainOut = tmp.resolve("o16-plain");
        assertEquals(0, CliHarness.run("learn", "--data", log.toString(), "--out", plainOut.toString(), "--quiet")
                .status());
        for (Path f : List.of(gz, named)) {
            Path out = tmp.resolve("o16-" + f.getFileName());
            CliHarness.Result r = within(30, "learn", "--data", f.toString(), "--out", out.toString(), "--quiet");
            assertEquals(0, r.status(), r.err());
            for (String m : List.of("model.json", "grid-model.json", "dbn-up.xml", "qtree.json", "qualified.arff")) {
                assertEquals(Files.readString(plainOut.resolve(m)), Files.readString(out.resolve(m)), m);
            }
        }
        byte[][] magic = {{(byte) 0xfd, 0x37, 0x7a, 0x58, 0x5a, 0x00}, {0x28, (byte) 0xb5, 0x2f, (byte) 0xfd},
            {0x42, 0x5a, 0x68, 0x39}};
        String[] names = {"xz", "zstd", "bzip2"};
        for (int i = 0; i < magic.length; i++) {
            Path f = tmp.resolve("log-" + names[i] + ".csv");
            byte[] b = new byte[64];
            System.arraycopy(magic[i], 0, b, 0, magic[i].length);
            Files.write(f, b);
            refused(within(20, "learn", "--data", f.toString(), "--out", tmp.resolve("o16x").toString()), f.toString(),
                    "compressed with " + names[i]);
        }
        // a damaged gzip log is named as such
        Path cut = tmp.resolve("cut.csv.gz");
        Files.write(cut, java.util.Arrays.copyOf(z.toByteArray(), z.size() / 2));
        refused(within(20, "learn", "--data", cut.toString(), "--out", tmp.resolve("o16c").toString()), cut.toString(),
                "gzip");
    }

    static String lower(String s) {
        return s.toLowerCase(Locale.ROOT);
    }
}
