package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code qualmdp bench learn} explores a log once and runs learn on it in a child JVM (no timing asserted). */
class BenchLearnCommandTest {
    @Test
    void exploresOnceAndMeasuresLearnInAChildJvm(@TempDir Path dir) {
        CliHarness.Result r = CliHarness.run("bench", "learn", "one-goal", "--transitions", "2000", "--format", "csv",
                "--repeat", "1", "--work", dir.toString(), "--learn-args", "--no-grid");
        assertEquals(0, r.status(), r.out() + r.err());
        assertTrue(r.out().contains("exploring one-goal: 2,000 transitions"), r.out());
        assertTrue(r.out().matches("(?s).*this +run 1: cpu +[0-9.]+ s +wall +[0-9.]+ s .*exit 0.*"), r.out());
        assertTrue(r.out().contains("reward tree: J48 on every row"), r.out());
        assertTrue(r.out().contains("this build median cpu"), r.out());
        assertTrue(Files.isRegularFile(dir.resolve("one-goal-2000.csv")));
        CliHarness.Result again = CliHarness.run("bench", "learn", "one-goal", "--transitions", "2000", "--format",
                "csv", "--repeat", "1", "--work", dir.toString(), "--baseline-jar", dir.resolve("none.jar").toString());
        assertEquals(Cli.BAD_INPUT, again.status(), again.out());
        assertTrue(again.err().contains("none.jar"), again.err());
    }
}
