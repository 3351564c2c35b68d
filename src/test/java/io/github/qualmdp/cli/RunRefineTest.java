package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.learn.ModelJson;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code run --refine}: the refined model file, its rows in the report and run.json, bad criteria. */
class RunRefineTest {
    @TempDir
    Path tmp;

    @Test
    void runRefineWritesTheRefinedModelAndReportsIt() throws IOException {
        Path dir = tmp.resolve("r");
        CliHarness.Result r = CliHarness.run("run", "one-goal", "--out=" + dir, "--eval-episodes", "100", "--repeat", "1",
                "--oracle-cell", "0.25", "--oracle-samples", "8", "--refine", "reward-size", "--ablation");
        assertEquals(0, r.status(), r.err());
        assertTrue(r.out().contains("refined"), r.out());
        JsonNode m = ModelJson.readTree(dir.resolve("refined-model.json"));
        assertEquals("refined", m.get("kind").asText());
        assertTrue(m.get("refinements").size() > 0);
        assertEquals("reward-size", m.get("refinements").get(0).get("criterion").asText());
        assertTrue(!ModelJson.readTree(dir.resolve("model.json")).has("refinements"));
        String report = Files.readString(dir.resolve("report.md"));
        assertTrue(report.contains("## Refinement") && report.contains("| refined |")
                && report.contains("## Refinement ablation") && report.contains("| size-cap |"), report);
        JsonNode run = new ObjectMapper().readTree(dir.resolve("run.json").toFile());
        assertTrue(run.get("results").get("models").has("refined"));
        // the refined model answers act queries like any other model
        Path states = tmp.resolve("states.csv");
        Files.writeString(states, "x,y,boundX,boundY\n8.2,8.5,none,none\n0.1,0.1,low,low\n");
        CliHarness.Result a = CliHarness.run("act", "--model", dir.resolve("refined-model.json").toString(),
                "--states", states.toString(), "--out", tmp.resolve("actions.csv").toString());
        assertEquals(0, a.status(), a.err());
        assertEquals(3, Files.readAllLines(tmp.resolve("actions.csv")).size());
    }

    @Test
    void anUnknownCriterionIsABadInput() {
        CliHarness.Result r = CliHarness.run("run", "one-goal", "--out=" + tmp.resolve("bad"), "--refine", "nope");
        assertEquals(2, r.status());
        assertTrue(r.err().contains("nope"), r.err());
    }
}
