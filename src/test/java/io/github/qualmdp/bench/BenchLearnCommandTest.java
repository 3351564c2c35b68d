package io.github.qualmdp.bench;

import io.github.qualmdp.cli.Cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code BenchMain learn} explores a log once and runs learn on it in a child JVM (no timing asserted). */
class BenchLearnCommandTest {
    @Test
    void exploresOnceAndMeasuresLearnInAChildJvm(@TempDir Path dir) {
        BenchHarness.Result r = BenchHarness.run("learn", "one-goal", "--transitions", "2000", "--format", "csv",
                "--repeat", "1", "--work", dir.toString(), "--learn-args", "--no-grid");
        assertEquals(0, r.status(), r.out() + r.err());
        assertTrue(r.out().contains("exploring one-goal: 2,000 transitions"), r.out());
        assertTrue(r.out().matches("(?s).*this +run 1: cpu +[0-9.]+ s +wall +[0-9.]+ s .*exit 0.*"), r.out());
        assertTrue(r.out().contains("reward tree: J48 on every row"), r.out());
        assertTrue(r.out().contains("this build median cpu"), r.out());
        assertTrue(Files.isRegularFile(dir.resolve("one-goal-2000.csv")));
        BenchHarness.Result again = BenchHarness.run("learn", "one-goal", "--transitions", "2000", "--format",
                "csv", "--repeat", "1", "--work", dir.toString(), "--baseline-jar", dir.resolve("none.jar").toString());
        assertEquals(Cli.BAD_INPUT, again.status(), again.out());
        assertTrue(again.err().contains("none.jar"), again.err());
    }

    /** The runs' folders are learn's: a rerun clears its own, a folder of the user's is never deleted. */
    @Test
    void aRerunReusesItsOwnRunFolderAndNeverDeletesAUsersFolder(@TempDir Path dir) throws Exception {
        String[] bench = {"learn", "one-goal", "--transitions", "2000", "--format", "csv", "--repeat", "1",
            "--work", dir.toString(), "--learn-args", "--no-grid"};
        assertEquals(0, BenchHarness.run(bench).status());
        BenchHarness.Result rerun = BenchHarness.run(bench);
        assertEquals(0, rerun.status(), rerun.out() + rerun.err());
        Path theirs = dir.resolve("run-this");
        for (Path p : Files.list(theirs).toList()) {
            Files.walk(p).sorted(java.util.Comparator.reverseOrder()).forEach(q -> q.toFile().delete());
        }
        Files.writeString(theirs.resolve("notes.txt"), "mine");
        BenchHarness.Result refused = BenchHarness.run(bench);
        assertTrue(refused.status() != 0, refused.out());
        assertEquals("mine", Files.readString(theirs.resolve("notes.txt")));
        assertTrue(refused.out().contains("not qualmdp's") || refused.out().contains("--force"), refused.out());
    }
}
