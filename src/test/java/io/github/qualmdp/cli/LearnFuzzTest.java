package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.data.LogReaderFuzzTest;
import io.github.qualmdp.data.TransitionIO;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Comparator;
import java.util.stream.Stream;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.lifecycle.AfterContainer;
import net.jqwik.api.lifecycle.BeforeContainer;

/**
 * Malformed logs through the command line ({@code learn}): every run ends in exit 0 (the variant
 * was still a log) or exit 2 with one line naming the file; never exit 1, a trace or a hang.
 */
class LearnFuzzTest {
    private static Path dir;
    private static byte[] arff;
    private static byte[] csv;

    @BeforeContainer
    static void logs() throws IOException {
        dir = Files.createTempDirectory("qualmdp-learnfuzz");
        var d = Explorer.explore(new World(Scenarios.load("goals-and-pits")), 60, 40, 2, null);
        TransitionIO.writeArff(d, "g", dir.resolve("base.arff"), false);
        TransitionIO.writeCsv(d, dir.resolve("base.csv"), false);
        arff = Files.readAllBytes(dir.resolve("base.arff"));
        csv = Files.readAllBytes(dir.resolve("base.csv"));
    }

    @AfterContainer
    static void clean() throws IOException {
        try (Stream<Path> s = Files.walk(dir)) {
            for (Path p : s.sorted(Comparator.reverseOrder()).toList()) {
                Files.delete(p);
            }
        }
    }

    @Property(tries = 200, seed = "21")
    void learnOnAMalformedLogExitsZeroOrTwoWithOneLine(@ForAll long seed) throws IOException {
        boolean isCsv = (seed & 1) == 0;
        Path f = dir.resolve(isCsv ? "v.csv" : "v.arff");
        Files.write(f, LogReaderFuzzTest.mutate(isCsv ? csv : arff, seed, isCsv));
        Path out = dir.resolve("out");
        CliHarness.Result r = assertTimeoutPreemptively(Duration.ofSeconds(10), () -> CliHarness.run("learn", "--data",
                f.toString(), "--out", out.toString(), "--force", "--no-grid", "--no-exports"));
        String err = r.err().strip();
        assertTrue(r.status() == 0 || r.status() == Cli.BAD_INPUT, "exit " + r.status() + ": " + err);
        if (r.status() == Cli.BAD_INPUT) {
            assertTrue(!err.contains("\n") && err.startsWith("qualmdp: " + f), err);
        }
    }
}
