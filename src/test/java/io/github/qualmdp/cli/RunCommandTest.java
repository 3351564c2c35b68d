package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.learn.CompiledPolicy;
import io.github.qualmdp.learn.ModelJson;
import io.github.qualmdp.sim.World;
import io.github.qualmdp.scenario.Scenarios;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.SplittableRandom;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class RunCommandTest {
    static final String[] FAST = {"--eval-episodes", "200", "--repeat", "1", "--oracle-cell", "0.1", "--oracle-samples", "16"};

    @TempDir
    static Path tmp;
    static Path first;

    static CliHarness.Result run(Path dir, String... extra) {
        String[] args = new String[3 + FAST.length + extra.length];
        args[0] = "run";
        args[1] = "one-goal";
        args[2] = "--out=" + dir;
        System.arraycopy(FAST, 0, args, 3, FAST.length);
        System.arraycopy(extra, 0, args, 3 + FAST.length, extra.length);
        return CliHarness.run(args);
    }

    @BeforeAll
    static void runOnce() {
        first = tmp.resolve("first");
        CliHarness.Result r = run(first);
        assertEquals(0, r.status(), r.err());
    }

    @Test
    void aRunWritesEveryFile() {
        for (String f : List.of("exploration.arff", "reward.arff", "qualified.arff", "qualified-right.arff",
                "qualified-down.arff", "qtree.txt", "qtree.json", "dbn-right.xml", "dbn-left.xml", "dbn-up.xml",
                "dbn-down.xml", "model.json", "grid-model.json", "report.md", "run.json", "oracle.bin")) {
            assertTrue(Files.isRegularFile(first.resolve(f)), f);
        }
    }

    @Test
    void runJsonTimesEveryStageFiguresAndExportsIncluded() throws IOException {
        com.fasterxml.jackson.databind.JsonNode t = new com.fasterxml.jackson.databind.ObjectMapper()
                .readTree(first.resolve("run.json").toFile()).get("timingsMillis");
        for (String stage : List.of("explore", "learnQualitative", "learnGrid", "oracle", "evaluate", "exports",
                "report", "figures")) {
            assertTrue(t.has(stage) && t.get(stage).isIntegralNumber() && t.get(stage).asLong() >= 0, stage + " in " + t);
        }
        assertTrue(t.get("figures").asLong() > 0, "drawing ten figures takes time: " + t);
    }

    @Test
    void theSameSeedGivesTheSameModelAndReportBytes() throws IOException {
        Path second = tmp.resolve("second");
        assertEquals(0, run(second).status());
        for (String f : List.of("model.json", "grid-model.json", "report.md", "exploration.arff", "qtree.json")) {
            assertEquals(Files.readString(first.resolve(f)), Files.readString(second.resolve(f)), f);
        }
        Path other = tmp.resolve("other-seed");
        assertEquals(0, run(other, "--seed", "2").status());
        assertTrue(!Files.readString(first.resolve("model.json")).equals(Files.readString(other.resolve("model.json"))));
    }

    @Test
    void aRunReplacesItsOwnFolderButNotAForeignOne() throws IOException {
        Path again = tmp.resolve("again");
        assertEquals(0, run(again).status());
        assertEquals(0, run(again).status(), "its own folder is replaced");
        Path foreign = tmp.resolve("foreign");
        Files.createDirectories(foreign);
        Files.writeString(foreign.resolve("notes.txt"), "mine");
        CliHarness.Result r = run(foreign);
        assertEquals(2, r.status());
        assertTrue(r.err().contains("run.json") && r.err().contains("--force"), r.err());
        assertEquals("mine", Files.readString(foreign.resolve("notes.txt")));
    }

    @Test
    void learnOnTheExploredLogGivesTheSameModelAsRun() throws IOException {
        Path learned = tmp.resolve("learned");
        CliHarness.Result r = CliHarness.run("learn", "--data", first.resolve("exploration.arff").toString(),
                "--out", learned.toString(), "--seed", "1");
        assertEquals(0, r.status(), r.err());
        for (String f : List.of("model.json", "grid-model.json")) {
            JsonNode a = ModelJson.readTree(first.resolve(f));
            JsonNode b = ModelJson.readTree(learned.resolve(f));
            ((ObjectNode) a).remove("provenance");
            ((ObjectNode) b).remove("provenance");
            assertEquals(a, b, f);
        }
        ObjectNode ran = (ObjectNode) ModelJson.readTree(first.resolve("model.json")).get("provenance");
        ObjectNode fromLog = (ObjectNode) ModelJson.readTree(learned.resolve("model.json")).get("provenance");
        assertEquals("one-goal", ran.get("scenario").get("name").asText(), "run records its scenario");
        assertTrue(fromLog.get("scenario").isNull(), "a log has no scenario");
        ran.remove("scenario");
        fromLog.remove("scenario");
        assertEquals(ran, fromLog, "same data digest, seed, options and versions");
    }

    @Test
    void actAnswersWhatTheModelFilePolicyGives() throws IOException {
        Path model = first.resolve("model.json");
        CompiledPolicy p = ModelJson.readPolicy(model);
        World world = new World(Scenarios.load("one-goal"));
        SplittableRandom rng = new SplittableRandom(11);
        StringBuilder csv = new StringBuilder("boundY,note,y,x,boundX\n");
        int n = 10_000;
        double[][] states = new double[n][];
        for (int i = 0; i < n; i++) {
            double x = rng.nextDouble() * 10;
            double y = rng.nextDouble() * 10;
            states[i] = new double[] {x, y, world.boundX(x), world.boundY(y)};
            csv.append(World.BOUND_VALUES.get(world.boundY(y))).append(",n").append(i).append(',')
                    .append(y).append(',').append(x).append(',').append(World.BOUND_VALUES.get(world.boundX(x)))
                    .append('\n');
        }
        Path in = tmp.resolve("states.csv");
        Path out = tmp.resolve("actions.csv");
        Files.writeString(in, csv);
        CliHarness.Result r = CliHarness.run("act", "--model", model.toString(), "--states", in.toString(),
                "--out", out.toString());
        assertEquals(0, r.status(), r.err());
        List<String> lines = Files.readAllLines(out);
        assertEquals("boundY,note,y,x,boundX,action", lines.get(0));
        assertEquals(n + 1, lines.size());
        for (int i = 0; i < n; i++) {
            String line = lines.get(i + 1);
            String action = line.substring(line.lastIndexOf(',') + 1);
            assertEquals(p.actionNames().get(p.act(states[i])), action, "row " + (i + 1));
        }
        CliHarness.Result again = CliHarness.run("act", "--model", model.toString(), "--states", in.toString(),
                "--out", out.toString());
        assertEquals(2, again.status(), "no overwrite without --force");
        CliHarness.Result one = CliHarness.run("act", "--model", model.toString(),
                "--state", String.format(Locale.ROOT, "x=%s,y=%s,boundX=%s,boundY=%s", states[0][0], states[0][1],
                        World.BOUND_VALUES.get((int) states[0][2]), World.BOUND_VALUES.get((int) states[0][3])));
        assertEquals(0, one.status(), one.err());
        assertEquals(p.actionNames().get(p.act(states[0])), one.out().trim());
    }

    @Test
    void actNamesTheRowOfBadInput() throws IOException {
        Path model = first.resolve("model.json");
        Path missing = tmp.resolve("missing.csv");
        Files.writeString(missing, "x,y,boundX\n1,2,none\n");
        CliHarness.Result r = CliHarness.run("act", "--model", model.toString(), "--states", missing.toString());
        assertEquals(2, r.status());
        assertTrue(r.err().contains("boundY"), r.err());
        Path nonNumeric = tmp.resolve("non-numeric.csv");
        Files.writeString(nonNumeric, "x,y,boundX,boundY\n1,2,none,none\n1,abc,none,none\n");
        r = CliHarness.run("act", "--model", model.toString(), "--states", nonNumeric.toString());
        assertEquals(2, r.status());
        assertTrue(r.err().contains("non-numeric.csv:3") && r.err().contains("abc"), r.err());
        Path unknown = tmp.resolve("unknown.csv");
        Files.writeString(unknown, "x,y,boundX,boundY\n1,2,none,sideways\n");
        r = CliHarness.run("act", "--model", model.toString(), "--states", unknown.toString());
        assertEquals(2, r.status());
        assertTrue(r.err().contains("unknown.csv:2") && r.err().contains("sideways"), r.err());
        Path corrupt = tmp.resolve("corrupt.json");
        Files.writeString(corrupt, "{\"format\": \"qualmdp-model/1\", \"schema\": ");
        r = CliHarness.run("act", "--model", corrupt.toString(), "--state", "x=1,y=1,boundX=none,boundY=none");
        assertEquals(2, r.status());
        assertTrue(r.err().contains("corrupt.json"), r.err());
    }

    @Test
    void evaluateScoresAModelFile() {
        CliHarness.Result r = CliHarness.run("evaluate", "--model", first.resolve("model.json").toString(),
                 "one-goal", "--eval-episodes", "200", "--oracle-cell", "0.1", "--oracle-samples", "16");
        assertEquals(0, r.status(), r.err());
        assertTrue(r.out().contains("normalized score") && r.out().contains("oracle J"), r.out());
    }
}
