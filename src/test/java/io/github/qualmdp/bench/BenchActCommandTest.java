package io.github.qualmdp.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code BenchMain act} answers its random states (every one inside the domain) and prints its figures. */
class BenchActCommandTest {
    @Test
    void aSmallBenchAnswersEveryState(@TempDir Path dir) {
        Path log = dir.resolve("e.arff");
        assertEquals(0, BenchHarness.qualmdp("explore", "one-goal", "--transitions", "1000", "--out", log.toString()).status());
        assertEquals(0, BenchHarness.qualmdp("learn", "--data", log.toString(), "--out", dir.resolve("m").toString(),
                "--no-grid").status());
        BenchHarness.Result r = BenchHarness.run("act", "--model", dir.resolve("m/model.json").toString(),
                "--rows", "2000", "--repeat", "1", "--calls", "1", "--round-trips", "20");
        assertEquals(0, r.status(), r.err());
        assertTrue(r.out().contains("answer 2,000 states") && r.out().contains("answering / reading"), r.out());
        assertTrue(r.out().contains("today's act --state (a JVM a call)"), r.out());
        assertTrue(r.out().contains("today's act --states on 2,000 states"), r.out());
        assertTrue(r.out().contains("2,000 states piped in batch") && r.out().contains("over 20"), r.out());
    }
}
