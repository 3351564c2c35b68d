package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code run --system} and {@code explore --system}: a control system goes through the same run and
 * exploration as a robot world, and its results agree with {@code compare --generated}'s, which
 * measures it by another command.
 */
class RunSystemTest {
    private static final String[] SMALL = {"--transitions", "2500", "--eval-episodes", "40", "--repeat", "1"};

    private static CliHarness.Result run(String... args) {
        return CliHarness.run(args);
    }

    private static String[] with(String[] head, String... tail) {
        String[] all = new String[head.length + tail.length];
        System.arraycopy(head, 0, all, 0, head.length);
        System.arraycopy(tail, 0, all, head.length, tail.length);
        return all;
    }

    @Test
    void aRunOfAControlSystemWritesItsFolderAndTheScoresThatCompareMeasures(@TempDir Path tmp) throws Exception {
        Path out = tmp.resolve("pend");
        CliHarness.Result r = run(with(new String[] {"run", "--system", "pendulum:4", "--out=" + out, "--quiet"}, SMALL));
        assertEquals(0, r.status(), r.err());
        assertTrue(r.out().startsWith("oracle J = "), r.out());
        JsonNode record = new ObjectMapper().readTree(out.resolve("run.json").toFile());
        // the manifest lists exactly the files of the folder (the record itself aside)
        TreeSet<String> listed = new TreeSet<>();
        record.get("files").forEach(f -> listed.add(f.get("name").asText()));
        TreeSet<String> present = new TreeSet<>();
        try (var s = Files.list(out)) {
            s.map(p -> p.getFileName().toString()).filter(n -> !n.equals("run.json") && !n.startsWith("."))
                    .forEach(present::add);
        }
        assertEquals(present, listed);
        assertTrue(listed.containsAll(List.of("exploration.arff", "model.json", "grid-model.json", "report.md",
                "diagnostics.json", "dbn-left.xml", "dbn-none.xml", "dbn-right.xml")), listed.toString());
        assertFalse(listed.contains("scenario.json"), "a control system has no scenario file");
        assertEquals("pendulum-4", record.get("inputs").get(0).get("name").asText());
        // every score is (J - J_random) / (J_oracle - J_random) of the returns the record holds
        JsonNode res = record.get("results");
        double jo = res.get("oracleJ").asDouble();
        double jr = res.get("randomJ").asDouble();
        Map<String, Double> scores = new TreeMap<>();
        res.get("models").fields().forEachRemaining(e -> {
            double j = e.getValue().get("J").asDouble();
            assertEquals((j - jr) / (jo - jr), e.getValue().get("score").asDouble(), 1e-9, e.getKey());
            scores.put(e.getKey(), e.getValue().get("score").asDouble());
        });
        assertEquals(Set.of("grid", "qualitative"), scores.keySet());
        // compare --generated measures the same system with the same seed through its own command
        Path cmp = tmp.resolve("cmp");
        CliHarness.Result c = run(with(new String[] {"compare", "--generated", "pendulum:4", "--no-refine",
            "--out=" + cmp, "--quiet"}, SMALL));
        assertEquals(0, c.status(), c.err());
        for (String row : Files.readAllLines(cmp.resolve("table.csv")).subList(1, 3)) {
            String[] f = row.split(",");
            assertEquals(scores.get(f[1]), Double.parseDouble(f[8]), 1e-12, row);
        }
    }

    @Test
    void anExplorationOfAControlSystemIsTheRunsAndLearnReadsItBack(@TempDir Path tmp) throws Exception {
        Path log = tmp.resolve("log.csv");
        CliHarness.Result e = run("explore", "--system", "double-integrator:2", "--transitions", "1500", "--seed", "9",
                "--out=" + log, "--quiet");
        assertEquals(0, e.status(), e.err());
        assertTrue(e.out().startsWith("explored double-integrator-2: 1500 transitions"), e.out());
        List<String> rows = Files.readAllLines(log);
        assertEquals(1501, rows.size());
        assertEquals("position_t,velocity_t,action,position_t1,velocity_t1,reward", rows.get(0));
        Path learned = tmp.resolve("learned");
        CliHarness.Result l = run("learn", "--data=" + log, "--out=" + learned, "--no-grid", "--quiet");
        assertEquals(0, l.status(), l.err());
        JsonNode model = new ObjectMapper().readTree(learned.resolve("model.json").toFile());
        assertEquals(1500, model.get("provenance").get("data").get("rows").asInt());
        // the same system and seed explored by run give the same transitions, read from its ARFF
        Path arff = tmp.resolve("log.arff");
        assertEquals(0, run("explore", "--system", "double-integrator:2", "--transitions", "1500", "--seed", "9",
                "--out=" + arff, "--quiet").status());
        Path folder = tmp.resolve("run");
        assertEquals(0, run("run", "--system", "double-integrator:2", "--transitions", "1500", "--seed", "9",
                "--eval-episodes", "5", "--repeat", "1", "--out=" + folder, "--quiet").status());
        assertArrayEquals(Files.readAllBytes(arff), Files.readAllBytes(folder.resolve("exploration.arff")));
    }

    @Test
    void aSystemAndAScenarioTogetherOrAnUnknownFamilyAreRefused(@TempDir Path tmp) {
        CliHarness.Result both = run("run", "one-goal", "--system", "pendulum:1", "--out=" + tmp.resolve("a"));
        assertEquals(2, both.status());
        assertTrue(both.err().contains("not both"), both.err());
        CliHarness.Result unknown = run("explore", "--system", "pendulm:1", "--out=" + tmp.resolve("b.csv"));
        assertEquals(2, unknown.status());
        assertTrue(unknown.err().contains("pendulum, mountain-car, double-integrator, cart-pole"), unknown.err());
        assertFalse(Files.exists(tmp.resolve("a")) || Files.exists(tmp.resolve("b.csv")), "nothing written");
        String help = run("run", "--help").out();
        assertTrue(help.replaceAll("\\s+", " ").contains("pendulum, mountain-car, double-integrator, cart-pole"), help);
    }
}
