package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.bench.ChildRun;
import io.github.qualmdp.data.WekaSupport;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.SplittableRandom;
import java.util.stream.Stream;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import weka.core.Instances;
import weka.core.converters.ArffLoader;
import weka.core.converters.ArffSaver;

/** learn and abstract on logs from outside: named columns, delimiters, ignored columns, bad input, exports. */
class LearnFromLogsTest {
    @TempDir
    Path dir;

    /** A random walk logged as a robot might: timestamp, id, its own names, semicolons, reward of the position at t. */
    private Path robotLog(String name, char delimiter, int rows) throws IOException {
        SplittableRandom r = new SplittableRandom(3);
        StringBuilder s = new StringBuilder(String.join(String.valueOf(delimiter), "stamp", "px_t", "py_t", "cmd",
                "px_t1", "py_t1", "run id", "r") + "\n");
        double x = 5;
        double y = 5;
        String[] cmds = {"fwd", "back", "left", "right"};
        for (int i = 0; i < rows; i++) {
            int a = r.nextInt(4);
            double nx = Math.min(10, Math.max(0, x + (a == 0 ? 0.5 : a == 1 ? -0.5 : 0) + r.nextGaussian() * 0.05));
            double ny = Math.min(10, Math.max(0, y + (a == 3 ? 0.5 : a == 2 ? -0.5 : 0) + r.nextGaussian() * 0.05));
            double reward = x > 8 && y > 8 ? 10 : 0;
            s.append(String.format(Locale.ROOT, "2024-05-01 10:%02d:%02d", (i / 60) % 60, i % 60)).append(delimiter)
                    .append(x).append(delimiter).append(y).append(delimiter).append(cmds[a]).append(delimiter)
                    .append(nx).append(delimiter).append(ny).append(delimiter).append("\"run ").append(i / 100)
                    .append('"').append(delimiter).append(reward).append('\n');
            x = nx;
            y = ny;
            if (i % 50 == 49) {
                x = r.nextDouble(10);
                y = r.nextDouble(10);
            }
        }
        Path f = dir.resolve(name);
        Files.writeString(f, s.toString());
        return f;
    }

    private static void assertOneLineError(CliHarness.Result r, String... parts) {
        assertEquals(Cli.BAD_INPUT, r.status(), r.out() + r.err());
        String e = r.err().strip();
        assertFalse(e.contains("\n"), e);
        assertTrue(e.startsWith("qualmdp: "), e);
        for (String p : parts) {
            assertTrue(e.contains(p), p + " not in: " + e);
        }
    }

    @Test
    void learnsFromARobotsCsvWithItsOwnColumnNames() throws IOException {
        Path log = robotLog("robot.csv", ';', 3000);
        Path out = dir.resolve("out");
        CliHarness.Result bad = CliHarness.run("learn", "--data", log.toString(), "--out", out.toString());
        assertOneLineError(bad, "robot.csv", "'action'", "--action-col");
        CliHarness.Result r = CliHarness.run("learn", "--data", log.toString(), "--out", out.toString(), "--action-col",
                "cmd", "--reward-col", "r", "--ignore-cols", "stamp,run id", "--no-grid");
        assertEquals(0, r.status(), r.err());
        assertTrue(r.out().contains("reward tree: J48 on every row, agrees with"), r.out());
        JsonNode model = new ObjectMapper().readTree(out.resolve("model.json").toFile());
        JsonNode rt = model.path("provenance").path("rewardTree");
        assertEquals(3000, rt.path("rows").asInt(), model.path("provenance").toString());
        assertEquals(3000, rt.path("sampleRows").asInt());
        assertTrue(rt.path("agreement").asDouble() > 0.99, rt.toString());
        assertTrue(Files.isRegularFile(out.resolve("reward.arff")));
        // the same log, tab-separated, detected; and abstract takes the same flags
        Path tab = robotLog("robot.tsv", '\t', 3000);
        Path out2 = dir.resolve("out2");
        CliHarness.Result a = CliHarness.run("abstract", "--data", tab.toString(), "--out", out2.toString(),
                "--action-col", "cmd", "--reward-col", "r", "--ignore-cols", "stamp,run id");
        assertEquals(0, a.status(), a.err());
        assertEquals(Files.readString(out.resolve("qtree.json")), Files.readString(out2.resolve("qtree.json")));
        CliHarness.Result wrong = CliHarness.run("abstract", "--data", tab.toString(), "--out", dir.resolve("o3").toString(),
                "--action-col", "cmd", "--reward-col", "r", "--ignore-cols", "stamp,run id", "--delimiter", ";");
        assertOneLineError(wrong, "robot.tsv", "--delimiter");
    }

    @Test
    void learnSaysWhichColumnsItTookAsWhat() throws IOException {
        Path log = robotLog("said.csv", ',', 1000);
        String[] flags = {"--action-col", "cmd", "--reward-col", "r", "--ignore-cols", "stamp,run id", "--no-grid"};
        CliHarness.Result r = CliHarness.run(Stream.concat(Stream.of("learn", "--data", log.toString(), "--out",
                dir.resolve("said").toString()), Stream.of(flags)).toArray(String[]::new));
        assertEquals(0, r.status(), r.err());
        String read = r.err().lines().filter(l -> l.startsWith("qualmdp: read ")).findFirst().orElse(r.err());
        assertTrue(read.contains("said.csv: 1,000 transitions; state px (numeric), py (numeric); action cmd (")
                && read.contains("; reward r; ignored stamp, run id"), read);
        for (String a : List.of("fwd", "back", "left", "right")) {
            assertTrue(read.contains(a), read);
        }
        CliHarness.Result q = CliHarness.run(Stream.concat(Stream.of("learn", "--data", log.toString(), "--out",
                dir.resolve("said-quiet").toString(), "--quiet"), Stream.of(flags)).toArray(String[]::new));
        assertEquals(0, q.status(), q.err());
        assertFalse(q.err().contains("qualmdp: read "), q.err());
    }

    @Test
    void skipIncompleteLearnsFromTheCompleteRowsAndWarns() throws IOException {
        Path log = robotLog("gaps.csv", ',', 1000);
        List<String> lines = new ArrayList<>(Files.readAllLines(log));
        lines.set(5, lines.get(5).replaceFirst(",(fwd|back|left|right),[^,]*,", ",$1,NaN,")); // px_t1 of a dropout
        Files.write(log, lines);
        String[] flags = {"--action-col", "cmd", "--reward-col", "r", "--ignore-cols", "stamp,run id", "--no-grid"};
        CliHarness.Result refused = CliHarness.run(Stream.concat(Stream.of("learn", "--data", log.toString(), "--out",
                dir.resolve("gaps0").toString()), Stream.of(flags)).toArray(String[]::new));
        assertOneLineError(refused, "gaps.csv:6:", "'px_t1'", "missing value 'NaN'");
        CliHarness.Result j = CliHarness.run(Stream.concat(Stream.of("learn", "--data", log.toString(), "--out",
                dir.resolve("gaps").toString(), "--skip-incomplete", "--json", "--quiet"), Stream.of(flags))
                .toArray(String[]::new));
        assertEquals(0, j.status(), j.err());
        JsonNode w = new ObjectMapper().readTree(j.out()).get("warnings");
        assertEquals("skipped 1 of 1,000 rows for a missing value (--skip-incomplete), the first at line 6",
                w.get(0).asText(), w.toString());
        assertEquals(999, new ObjectMapper().readTree(dir.resolve("gaps/model.json").toFile())
                .path("provenance").path("rewardTree").path("rows").asInt());
        // the run's record says how the log was read, so the run can be repeated from it
        String read = new ObjectMapper().readTree(dir.resolve("gaps/run.json").toFile()).path("settings")
                .path("log").asText();
        for (String part : List.of("actionColumn=cmd", "rewardColumn=r", "ignoredColumns=[stamp, run id]",
                "skipIncomplete=true")) {
            assertTrue(read.contains(part), read);
        }
        CliHarness.Result a = CliHarness.run(Stream.concat(Stream.of("abstract", "--data", log.toString(), "--out",
                dir.resolve("gaps-abstract").toString(), "--skip-incomplete"), Stream.of(flags)
                .filter(f -> !f.equals("--no-grid"))).toArray(String[]::new));
        assertEquals(0, a.status(), a.err());
        assertEquals(read, new ObjectMapper().readTree(dir.resolve("gaps-abstract/run.json").toFile())
                .path("settings").path("log").asText());
    }

    @Test
    void anActionOfAFewRowsIsWarnedAboutAndTheRunGoesOn() throws IOException {
        Path log = robotLog("typo.csv", ',', 2000);
        List<String> lines = new ArrayList<>(Files.readAllLines(log));
        // one row's command misspelt: the reader takes it for a fifth action
        lines.set(7, lines.get(7).replaceFirst(",(fwd|back|left|right),", ",rigth,"));
        Files.write(log, lines);
        String[] flags = {"--action-col", "cmd", "--reward-col", "r", "--ignore-cols", "stamp,run id", "--no-grid"};
        CliHarness.Result r = CliHarness.run(Stream.concat(Stream.of("learn", "--data", log.toString(), "--out",
                dir.resolve("typo").toString()), Stream.of(flags)).toArray(String[]::new));
        assertEquals(0, r.status(), r.err());
        List<String> warned = r.err().lines().filter(l -> l.contains("warning")).toList();
        assertEquals(1, warned.size(), r.err());
        assertTrue(warned.get(0).contains("typo.csv") && warned.get(0).contains("'rigth' has 1 of the 2000 rows")
                && warned.get(0).contains("misspelt"), warned.get(0));
        CliHarness.Result j = CliHarness.run(Stream.concat(Stream.of("learn", "--data", log.toString(), "--out",
                dir.resolve("typo-json").toString(), "--json", "--quiet"), Stream.of(flags)).toArray(String[]::new));
        assertEquals(0, j.status(), j.err());
        JsonNode w = new ObjectMapper().readTree(j.out()).get("warnings");
        assertEquals(1, w.size(), j.out());
        assertTrue(w.get(0).asText().startsWith("action 'rigth' has 1 of the 2000 rows"), w.toString());
        // the log as it was: four actions of about a quarter each, nothing to warn about
        Path clean = robotLog("clean.csv", ',', 2000);
        CliHarness.Result c = CliHarness.run(Stream.concat(Stream.of("learn", "--data", clean.toString(), "--out",
                dir.resolve("clean").toString()), Stream.of(flags)).toArray(String[]::new));
        assertEquals(0, c.status(), c.err());
        assertFalse(c.err().contains("warning"), c.err());
    }

    @Test
    void inputFaultsAreExitTwoWithLineAndColumn() throws IOException {
        Path out = dir.resolve("o");
        assertOneLineError(CliHarness.run("learn", "--data", dir.toString(), "--out", out.toString()), "is a folder");
        Path cell = dir.resolve("cell.csv");
        StringBuilder s = new StringBuilder("x_t,action,x_t1,reward\n");
        for (int i = 0; i < 2000; i++) {
            s.append(i % 10).append(".25,go,").append(i % 10 + 1).append(".5,").append(i % 10 > 7 ? 1 : 0).append('\n');
        }
        s.append("3,go,x,0\n");
        Files.writeString(cell, s.toString());
        assertOneLineError(CliHarness.run("learn", "--data", cell.toString(), "--out", out.toString()),
                "cell.csv:2002:", "'x_t1'", "'x'");
        Path trunc = dir.resolve("trunc.arff");
        Files.writeString(trunc, "@relation r\n@attribute action {right,");
        assertOneLineError(CliHarness.run("learn", "--data", trunc.toString(), "--out", out.toString()), "trunc.arff:2:");
        assertOneLineError(CliHarness.run("learn", "--data", cell.toString(), "--out", out.toString(), "--delimiter",
                "ab"), "--delimiter");
        assertOneLineError(CliHarness.run("learn", "--data", cell.toString(), "--out", out.toString(), "--j48-sample",
                "-1"), "sample");
        assertFalse(Files.exists(out.resolve("model.json")));
    }

    @Test
    void exploreWritesCsvThatLearnReadsToTheSameModelAsTheArff() throws IOException {
        Path csv = dir.resolve("e.csv");
        Path arff = dir.resolve("e.arff");
        for (Path p : List.of(csv, arff)) {
            OneGoalLog.explore(p, 3000);
        }
        assertTrue(Files.readString(csv).startsWith("x_t,y_t,boundX_t,boundY_t,action,x_t1,y_t1,boundX_t1,boundY_t1,reward\n"));
        assertTrue(Files.readString(arff).startsWith("@relation one-goal"));
        Path a = dir.resolve("la");
        Path c = dir.resolve("lc");
        assertEquals(0, CliHarness.run("learn", "--data", arff.toString(), "--out", a.toString(), "--no-exports").status());
        CliHarness.Result rc = CliHarness.run("learn", "--data", csv.toString(), "--out", c.toString());
        assertEquals(0, rc.status(), rc.err());
        assertEquals(Files.readString(a.resolve("qtree.json")), Files.readString(c.resolve("qtree.json")));
        assertFalse(Files.exists(a.resolve("reward.arff")) || Files.exists(a.resolve("qualified.arff")));
        assertTrue(Files.exists(c.resolve("reward.arff")) && Files.exists(c.resolve("qualified.arff")));
    }

    @Test
    void aModelLearnedFromACsvLogIsScoredByItsNamesNotTheLogsOrder() throws IOException {
        // a CSV orders nominal values and actions as the log first shows them (here boundX: high, none,
        // low; actions down, left, ...), the ARFF as the simulator does: both must score alike
        Path csv = dir.resolve("e.csv");
        Path arff = dir.resolve("e.arff");
        for (Path p : List.of(csv, arff)) {
            assertEquals(0, CliHarness.run("explore", "u-trap", "--transitions", "3000", "--seed", "4", "--out",
                    p.toString()).status());
        }
        ObjectMapper json = new ObjectMapper();
        double[] j = new double[2];
        Path[] logs = {csv, arff};
        for (int i = 0; i < 2; i++) {
            Path out = dir.resolve("m" + i);
            assertEquals(0, CliHarness.run("learn", "--data", logs[i].toString(), "--out", out.toString(), "--no-grid",
                    "--no-exports", "--quiet").status());
            CliHarness.Result e = CliHarness.run("evaluate", "--model", out.resolve("model.json").toString(), "u-trap",
                    "--json", "--eval-episodes", "200", "--oracle-cell", "0.1", "--oracle-samples", "16");
            assertEquals(0, e.status(), e.err());
            j[i] = json.readTree(e.out()).path("j").asDouble();
        }
        JsonNode csvModel = json.readTree(dir.resolve("m0").resolve("model.json").toFile());
        assertTrue(!csvModel.path("schema").path("actions").get(0).asText().equals("right"),
                "the CSV's first action is not the simulator's: " + csvModel.path("schema").path("actions"));
        assertEquals(j[1], j[0], 0.05, "the same decisions by name");
        // a log of other variables is still refused
        Path robot = robotLog("robot.csv", ',', 2000);
        Path out = dir.resolve("robot");
        assertEquals(0, CliHarness.run("learn", "--data", robot.toString(), "--out", out.toString(), "--action-col",
                "cmd", "--reward-col", "r", "--ignore-cols", "stamp,run id", "--no-grid", "--quiet").status());
        assertOneLineError(CliHarness.run("evaluate", "--model", out.resolve("model.json").toString(), "one-goal"),
                "are not those of scenario one-goal");
    }

    @Test
    void learnRefinesALogsQStatesWithoutASimulatorAndTheRefinedPolicyScoresAboveThePapersModel() throws IOException {
        Path log = OneGoalLog.explore(dir.resolve("e.arff"), 5000);
        Path out = dir.resolve("refined");
        CliHarness.Result r = CliHarness.run("learn", "--data", log.toString(), "--out", out.toString(), "--refine",
                "--refine-budget", "40", "--no-exports");
        assertEquals(0, r.status(), r.err());
        assertTrue(r.out().lines().anyMatch(l -> l.startsWith("refined ") && l.contains(" 40 q-states")), r.out());
        ObjectMapper json = new ObjectMapper();
        JsonNode refined = json.readTree(out.resolve("refined-model.json").toFile());
        assertEquals("refined", refined.path("kind").asText());
        assertEquals(40, refined.path("qstates").size());
        assertTrue(refined.path("refinements").size() > 0, "every split is recorded with its criterion");
        assertTrue(json.readTree(out.resolve("model.json").toFile()).path("qstates").size() < 40);
        JsonNode record = json.readTree(out.resolve("run.json").toFile());
        assertTrue(record.path("settings").path("refine").asText().contains("40"), record.path("settings").toString());
        List<String> listed = new ArrayList<>();
        record.path("files").forEach(f -> listed.add(f.path("name").asText()));
        assertTrue(listed.containsAll(List.of("refined-model.json", "partition-refined.png", "policy-refined.png",
                "values-refined.png")), listed.toString());
        assertTrue(Files.readString(out.resolve("report.md")).contains("| refined | 40 |"));
        io.github.qualmdp.chart.RunData folder = io.github.qualmdp.chart.RunData.load(out);
        assertEquals(io.github.qualmdp.chart.Figures.runFigures(folder).stream()
                .map(io.github.qualmdp.chart.Figure::file).toList(), io.github.qualmdp.chart.Figures.runFigureFiles(folder),
                "a log's folder: the files named without drawing are the figures drawn");
        // the same log and flags give the same refined model, byte for byte
        Path again = dir.resolve("again");
        assertEquals(0, CliHarness.run("learn", "--data", log.toString(), "--out", again.toString(), "--refine",
                "--refine-budget", "40", "--no-exports").status());
        assertArrayEquals(Files.readAllBytes(out.resolve("refined-model.json")),
                Files.readAllBytes(again.resolve("refined-model.json")));
        // scored in the simulator the log was drawn from, the refined policy beats the paper's model
        double[] score = new double[2];
        String[] files = {"model.json", "refined-model.json"};
        for (int i = 0; i < 2; i++) {
            CliHarness.Result e = CliHarness.run("evaluate", "--model", out.resolve(files[i]).toString(), "one-goal",
                    "--json", "--eval-episodes", "300", "--oracle-cell", "0.1", "--oracle-samples", "16");
            assertEquals(0, e.status(), e.err());
            score[i] = json.readTree(e.out()).path("score").asDouble();
        }
        assertTrue(score[1] > score[0] + 0.2 && score[1] > 0.8, "refined " + score[1] + ", qualitative " + score[0]);
    }

    @Test
    void refiningALogRefusesWhatItCannotDoInOneLine() throws IOException {
        Path log = OneGoalLog.explore(dir.resolve("e.arff"), 2000);
        Path out = dir.resolve("o");
        assertOneLineError(CliHarness.run("learn", "--data", log.toString(), "--out", out.toString(), "--refine",
                "--reward-of", "t1"), "--refine", "--reward-of t");
        // --ablation scores against the oracle: learn, which has none, does not offer it
        CliHarness.Result ab = CliHarness.run("learn", "--data", log.toString(), "--out", out.toString(), "--ablation",
                "--refine");
        assertEquals(Cli.BAD_INPUT, ab.status(), ab.err());
        assertTrue(ab.err().contains("Unknown option: '--ablation'"), ab.err());
        assertFalse(CliHarness.run("learn", "--help").out().contains("--ablation"));
        assertTrue(CliHarness.run("run", "--help").out().contains("--ablation"));
        assertOneLineError(CliHarness.run("learn", "--data", log.toString(), "--out", out.toString(), "--refine",
                "nonsense"), "--refine");
        // three numeric variables: the refinement's quarter-step reference grid would have 64,000 cells;
        // it used to refuse the run, and now takes the finest grid within --limit qstates (512 here)
        StringBuilder cube = new StringBuilder("x_t,y_t,z_t,action,x_t1,y_t1,z_t1,reward\n");
        SplittableRandom rnd = new SplittableRandom(5);
        double[] p = {5, 5, 5};
        for (int i = 0; i < 3000; i++) {
            int a = rnd.nextInt(6);
            double[] q = p.clone();
            q[a / 2] = Math.min(10, Math.max(0, q[a / 2] + (a % 2 == 0 ? -0.5 : 0.5)));
            cube.append(p[0]).append(',').append(p[1]).append(',').append(p[2]).append(",a").append(a).append(',')
                    .append(q[0]).append(',').append(q[1]).append(',').append(q[2]).append(',')
                    .append(p[0] > 8 && p[1] > 8 ? 1 : 0).append('\n');
            p = q;
        }
        Path cubeLog = Files.writeString(dir.resolve("cube.csv"), cube.toString());
        assertFalse(Files.exists(out), "refused before any file is written");
        Path cubeOut = dir.resolve("cube");
        CliHarness.Result c = CliHarness.run("learn", "--data", cubeLog.toString(), "--out", cubeOut.toString(),
                "--refine", "--no-grid", "--quiet", "--limit", "qstates=512");
        assertEquals(0, c.status(), c.err());
        assertTrue(Files.isRegularFile(cubeOut.resolve("refined-model.json")), "the refined model is written");
    }

    @Test
    void everyArffThatLearnWritesIsWhatWekasSaverWritesAndReadsBack() throws Exception {
        Path arff = dir.resolve("e.arff");
        assertEquals(0, CliHarness.run("explore", "mixed", "--transitions", "2000", "--out", arff.toString()).status());
        Path out = dir.resolve("l");
        CliHarness.Result r = CliHarness.run("learn", "--data", arff.toString(), "--out", out.toString());
        assertEquals(0, r.status(), r.err());
        List<Path> files = new ArrayList<>(List.of(arff));
        try (Stream<Path> s = Files.list(out)) {
            s.filter(p -> p.toString().endsWith(".arff")).forEach(files::add);
        }
        assertTrue(files.size() >= 7, files.toString()); // exploration, reward, qualified and four per action
        WekaSupport.init();
        for (Path f : files) {
            byte[] ours = Files.readAllBytes(f);
            Instances read = load(ours);
            ArffSaver saver = new ArffSaver();
            saver.setMaxDecimalPlaces(340);
            saver.setInstances(read);
            ByteArrayOutputStream theirs = new ByteArrayOutputStream();
            saver.setDestination(theirs);
            saver.writeBatch();
            Instances again = load(theirs.toByteArray());
            assertTrue(read.equalHeaders(again), f + ": " + read.equalHeadersMsg(again));
            assertEquals(read.numInstances(), again.numInstances(), f.toString());
            for (int i = 0; i < read.numInstances(); i++) {
                assertArrayEquals(read.instance(i).toDoubleArray(), again.instance(i).toDoubleArray(), f + " row " + i);
                assertEquals(read.instance(i).weight(), again.instance(i).weight());
            }
            // the saver's text and ours differ at most in numbers that Java 17 prints one digit longer
            String[] a = new String(ours, StandardCharsets.UTF_8).split("\n");
            String[] b = theirs.toString(StandardCharsets.UTF_8).split("\n");
            assertEquals(b.length, a.length, f.toString());
            int differ = 0;
            for (int i = 0; i < a.length; i++) {
                differ += a[i].equals(b[i]) ? 0 : 1;
            }
            assertTrue(differ <= a.length / 100, f + ": " + differ + " lines differ");
        }
    }

    @Test
    void aLogTooLargeForTheHeapIsRefusedBeforeItIsReadNamingSizeAndRemedy() throws Exception {
        Path big = dir.resolve("big.csv");
        try (var w = Files.newBufferedWriter(big)) {
            w.write("x_t,action,x_t1,reward\n");
            for (int i = 0; i < 1_000_000; i++) {
                w.write(i % 1000 / 100.0 + ",go," + (i % 1000 + 1) / 100.0 + ",0\n");
            }
        }
        List<String> cmd = ChildRun.self(List.of("-Xmx32m"), List.of("learn", "--data", big.toString(), "--out",
                dir.resolve("o").toString()));
        ChildRun.Result r = ChildRun.run(cmd, dir.resolve("child"));
        assertEquals(Cli.BAD_INPUT, r.status(), r.out() + r.err());
        String e = r.err().strip();
        assertFalse(e.contains("\n") || e.contains("OutOfMemoryError"), e);
        assertTrue(e.contains("big.csv") && e.contains(" rows (") && e.contains("-Xmx") && e.contains("MB"), e);
    }

    /**
     * {@code learn --steps} on a log of one row per step learns what {@code learn} learns from the same
     * steps paired as docs/logs.md's script pairs them: the model files are the same but for the
     * input's digest.
     */
    @Test
    void learnStepsWritesTheModelsOfTheSameStepsPairedIntoTransitions() throws IOException {
        // enough rows that the walk from the centre reaches the rewarded corner (one reward throughout is refused)
        Path pairs = robotLog("pairs.csv", ',', 3000);
        List<String> lines = Files.readAllLines(pairs);
        StringBuilder steps = new StringBuilder("stamp,episode,px,py,cmd,r\n");
        StringBuilder paired = new StringBuilder("px_t,py_t,cmd,px_t1,py_t1,r\n");
        for (int i = 1; i < lines.size(); i++) {
            String[] f = lines.get(i).split(",");
            steps.append(i).append(",ep").append((i - 1) / 50).append(',').append(f[1]).append(',').append(f[2])
                    .append(',').append(f[3]).append(',').append(f[7]).append('\n');
            if (i % 50 == 0) { // the episode's last step: its state, and an action and reward no transition takes
                steps.append(i).append(",ep").append((i - 1) / 50).append(',').append(f[4]).append(',').append(f[5])
                        .append(",,\n");
            }
            paired.append(f[1]).append(',').append(f[2]).append(',').append(f[3]).append(',').append(f[4]).append(',')
                    .append(f[5]).append(',').append(f[7]).append('\n');
        }
        Files.writeString(dir.resolve("steps.csv"), steps);
        Files.writeString(dir.resolve("paired.csv"), paired);
        CliHarness.Result a = CliHarness.run("learn", "--data", dir.resolve("paired.csv").toString(), "--out",
                dir.resolve("a").toString(), "--action-col", "cmd", "--reward-col", "r", "--quiet");
        assertEquals(0, a.status(), a.err());
        CliHarness.Result b = CliHarness.run("learn", "--data", dir.resolve("steps.csv").toString(), "--out",
                dir.resolve("b").toString(), "--action-col", "cmd", "--reward-col", "r", "--ignore-cols", "stamp",
                "--steps", "--episode-col", "episode", "--quiet");
        assertEquals(0, b.status(), b.err());
        for (String m : List.of("model.json", "grid-model.json")) {
            String x = Files.readString(dir.resolve("a").resolve(m));
            String y = Files.readString(dir.resolve("b").resolve(m));
            assertEquals(x.replaceAll("\"sha256\" : \"[0-9a-f]+\"", "SHA"), y.replaceAll("\"sha256\" : \"[0-9a-f]+\"", "SHA"), m);
        }
        // without the episode column the file is one episode: the first episode's last row starts a transition
        CliHarness.Result c = CliHarness.run("learn", "--data", dir.resolve("steps.csv").toString(), "--out",
                dir.resolve("c").toString(), "--action-col", "cmd", "--reward-col", "r", "--ignore-cols", "stamp,episode",
                "--steps", "--no-grid", "--json", "--quiet");
        assertOneLineError(c, "steps.csv:52: column 'cmd': missing value");
        CliHarness.Result d = CliHarness.run("learn", "--data", dir.resolve("steps.csv").toString(), "--out",
                dir.resolve("d").toString(), "--action-col", "cmd", "--reward-col", "r", "--episode-col", "episode");
        assertOneLineError(d, "--episode-col", "give --steps too");
    }

    private static Instances load(byte[] arff) throws IOException {
        ArffLoader l = new ArffLoader();
        l.setSource(new ByteArrayInputStream(arff));
        return l.getDataSet();
    }
}
