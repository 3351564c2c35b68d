package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;

/**
 * Issue 14: {@code --json} on run, evaluate and compare prints one strict JSON document holding
 * what the text holds (the same numbers, to the text's decimals); {@code evaluate} names the
 * scenario it used, takes the one the model records, and refuses one that does not fit.
 */
class JsonAndScenarioTest {
    @TempDir
    static Path tmp;
    static Path text;
    static CliHarness.Result ranText;

    static final String[] FAST = {"--transitions", "3000", "--eval-episodes", "100", "--repeat", "1", "--oracle-cell",
        "0.25", "--oracle-samples", "8"};

    static String[] args(String... head) {
        List<String> a = new ArrayList<>(List.of(head));
        a.addAll(List.of(FAST));
        return a.toArray(String[]::new);
    }

    static final ObjectMapper JSON = new ObjectMapper();

    @BeforeAll
    static void runOnce() {
        text = tmp.resolve("text");
        ranText = CliHarness.run(args("run", "one-goal", "--out", text.toString()));
        assertEquals(0, ranText.status(), ranText.err());
    }

    static String f3(double v) {
        return String.format(Locale.ROOT, "%.3f", v);
    }

    @Test
    void runJsonHoldsTheTextsScores() throws IOException {
        Path j = tmp.resolve("json");
        CliHarness.Result r = CliHarness.run(args("run", "one-goal", "--out", j.toString(), "--json", "--quiet"));
        assertEquals(0, r.status(), r.err());
        assertEquals("", r.err());
        JsonNode doc = JSON.readTree(r.out());
        JsonNode res = doc.get("record").get("results");
        assertTrue(ranText.out().contains("oracle J = " + f3(res.get("oracleJ").asDouble()) + ", random J = "
                + f3(res.get("randomJ").asDouble())), ranText.out());
        Matcher m = Pattern.compile("(\\w+)\\s+(\\d+) q-states\\s+(\\d+) states\\s+(\\d+) transitions .* J = "
                + "(-?[0-9.]+)\\s+score = (-?[0-9.]+)").matcher(ranText.out());
        int rows = 0;
        while (m.find()) {
            JsonNode x = res.get("models").get(m.group(1));
            assertEquals(Integer.parseInt(m.group(2)), x.get("qStates").asInt());
            assertEquals(Integer.parseInt(m.group(3)), x.get("states").asInt());
            assertEquals(Long.parseLong(m.group(4)), x.get("nonZeros").asLong());
            assertEquals(m.group(5), f3(x.get("J").asDouble()));
            assertEquals(m.group(6), f3(x.get("score").asDouble()));
            rows++;
        }
        assertEquals(2, rows, ranText.out());
        assertEquals(j.toString(), doc.get("folder").asText());
    }

    @Test
    void evaluateNamesTheScenarioTheModelWasLearnedInAndItsJsonHoldsTheText() throws IOException {
        String model = text.resolve("model.json").toString();
        CliHarness.Result r = CliHarness.run("evaluate", "--model", model, "--eval-episodes", "100", "--oracle-cell",
                "0.25", "--oracle-samples", "8");
        assertEquals(0, r.status(), r.err());
        assertTrue(r.out().startsWith("scenario one-goal (" + text.resolve("scenario.json")), r.out());
        assertTrue(r.out().contains("the model was learned in it"), r.out());
        CliHarness.Result js = CliHarness.run("evaluate", "--model", model, "--eval-episodes", "100", "--oracle-cell",
                "0.25", "--oracle-samples", "8", "--json");
        assertEquals(0, js.status(), js.err());
        JsonNode doc = JSON.readTree(js.out());
        assertEquals("one-goal", doc.get("scenario").asText());
        assertEquals("one-goal", doc.get("learnedIn").asText());
        assertTrue(r.out().contains(String.format(Locale.ROOT, "J = %.4f ± %.4f   normalized score = %.4f",
                doc.get("j").asDouble(), doc.get("jStandardError").asDouble(), doc.get("score").asDouble())), r.out());
        assertTrue(r.out().contains(String.format(Locale.ROOT, "(%d episodes, horizon %d)", doc.get("episodes").asInt(),
                doc.get("horizon").asInt())), r.out());
        // a copy of the model alone: the bundled scenario of the recorded digest
        Path alone = Files.createDirectories(tmp.resolve("alone")).resolve("model.json");
        Files.copy(text.resolve("model.json"), alone);
        r = CliHarness.run("evaluate", "--model", alone.toString(), "--eval-episodes", "50", "--oracle-cell", "0.25",
                "--oracle-samples", "8");
        assertEquals(0, r.status(), r.err());
        assertTrue(r.out().startsWith("scenario one-goal (bundled"), r.out());
        // another scenario of the same variables and area is named as such
        r = CliHarness.run("evaluate", "--model", alone.toString(), "mixed", "--eval-episodes", "50", "--oracle-cell",
                "0.25", "--oracle-samples", "8");
        assertEquals(0, r.status(), r.err());
        assertTrue(r.out().startsWith("scenario mixed (given; the model was learned in one-goal)"), r.out());
    }

    @Test
    void evaluateRefusesAScenarioThatDoesNotFitAndAModelWithoutOne() throws IOException {
        Path big = Files.writeString(tmp.resolve("big.json"), "{\"name\": \"big\", \"area\": {\"xMin\": 0, \"xMax\": 40, "
                + "\"yMin\": 0, \"yMax\": 40}, \"regions\": [{\"shape\": \"rect\", \"xMin\": 30, \"xMax\": 40, "
                + "\"yMin\": 30, \"yMax\": 40, \"reward\": 1}]}");
        CliHarness.Result r = CliHarness.run("evaluate", "--model", text.resolve("model.json").toString(),
                big.toString());
        assertEquals(2, r.status(), r.err());
        assertTrue(r.err().contains("does not match the area of scenario big") && r.err().lines().count() == 1,
                r.err());
        Path log = tmp.resolve("log");
        assertEquals(0, CliHarness.run("learn", "--data", text.resolve("exploration.arff").toString(), "--out",
                log.toString(), "--no-grid", "--quiet").status());
        r = CliHarness.run("evaluate", "--model", log.resolve("model.json").toString());
        assertEquals(2, r.status(), r.err());
        assertTrue(r.err().contains("records no scenario") && r.err().contains("SCENARIO"), r.err());
        r = CliHarness.run("evaluate", "--model", log.resolve("model.json").toString(), "one-goal", "--eval-episodes",
                "50", "--oracle-cell", "0.25", "--oracle-samples", "8");
        assertEquals(0, r.status(), r.err());
        assertTrue(r.out().startsWith("scenario one-goal (given; the model records none)"), r.out());
    }

    @Test
    void compareJsonHoldsTheTable() throws IOException {
        Path c = tmp.resolve("cmp");
        CliHarness.Result r = CliHarness.run(args("compare", "one-goal", "--seeds", "1", "--no-refine", "--out",
                c.toString(), "--json", "--quiet"));
        assertEquals(0, r.status(), r.err());
        JsonNode doc = JSON.readTree(r.out());
        JsonNode table = doc.get("table");
        assertEquals(2, table.size());
        String md = Files.readString(c.resolve("table.md"));
        for (JsonNode row : table) {
            assertTrue(md.contains("| " + row.get("scenario").asText() + " | " + row.get("model").asText() + " | "
                    + String.format(Locale.ROOT, "%.0f", row.get("qStates").asDouble()) + " |"), md);
            assertTrue(md.contains(f3(row.get("scoreMean").asDouble()) + " ± –"), "one seed has no spread: " + md);
            assertTrue(row.get("scoreSe").isNull(), "no spread is null in JSON");
        }
        assertEquals(1, doc.get("runs").size());
        assertEquals("one-goal", doc.get("runs").get(0).get("scenario").asText());
    }
}
