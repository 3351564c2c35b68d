package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;

import io.github.qualmdp.files.Hashes;
import io.github.qualmdp.scenario.ScenarioWriter;
import io.github.qualmdp.scenario.Scenarios;

import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The scenario digest that run.json and model.json record is over the scenario's canonical JSON; a
 * model file of the previous version, whose digest is over the record's toString(), is still
 * evaluated in its scenario without naming it.
 */
class ScenarioDigestTest {
    @Test
    void aRunRecordsTheCanonicalDigestAndAPreviousModelStillFindsItsScenario(@TempDir Path tmp) throws Exception {
        Path run = tmp.resolve("run");
        CliHarness.Result r = CliHarness.run("run", "one-goal", "--transitions", "1500", "--eval-episodes", "20",
                "--repeat", "1", "--out=" + run, "--quiet");
        assertEquals(0, r.status(), r.err());
        ObjectMapper json = new ObjectMapper();
        String canonical = ScenarioWriter.digest(Scenarios.load("one-goal"));
        String previous = Hashes.sha256(Scenarios.load("one-goal").toString());
        assertNotEquals(previous, canonical);
        JsonNode record = json.readTree(run.resolve("run.json").toFile());
        assertEquals(canonical, record.get("inputs").get(0).get("sha256").asText());
        ObjectNode model = (ObjectNode) json.readTree(run.resolve("model.json").toFile());
        assertEquals(canonical, model.get("provenance").get("scenario").get("sha256").asText());
        // the model file as the previous version wrote it, in a folder of its own (no scenario.json beside it)
        ((ObjectNode) model.get("provenance").get("scenario")).put("sha256", previous);
        Path old = tmp.resolve("old");
        Files.createDirectories(old);
        json.writeValue(old.resolve("model.json").toFile(), model);
        CliHarness.Result e = CliHarness.run("evaluate", "--model=" + old.resolve("model.json"), "--eval-episodes",
                "20", "--quiet");
        assertEquals(0, e.status(), e.err());
        assertTrue(e.out().contains("score"), e.out());
    }
}
