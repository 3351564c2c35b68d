package io.github.qualmdp.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class BenchExploreCommandTest {
    /** The children write into a folder of the bench's own: the user's files in --work are never replaced. */
    @Test
    void theChildRunsNeverTouchTheUsersFilesInTheWorkFolder(@TempDir Path tmp) throws IOException {
        Path work = Files.createDirectories(tmp.resolve("work"));
        Files.writeString(work.resolve("this.arff"), "my log\n");
        Files.writeString(work.resolve("baseline.arff"), "my other log\n");
        Path jar = Files.writeString(tmp.resolve("not-a.jar"), "no jar: its child fails"); // this build's still runs
        BenchHarness.Result r = BenchHarness.run("explore", "one-goal", "--transitions", "200", "--repeat", "1",
                "--no-write", "--baseline-jar", jar.toString(), "--work", work.toString());
        assertEquals(1, r.status(), r.out() + r.err());
        assertTrue(r.out().contains("explore this     run 1:") && r.out().contains("exit 0"), r.out());
        assertTrue(r.out().contains("the two files are different"), r.out());
        assertEquals("my log\n", Files.readString(work.resolve("this.arff")));
        assertEquals("my other log\n", Files.readString(work.resolve("baseline.arff")));
        try (var s = Files.list(work)) {
            assertEquals(List.of("baseline.arff", "this.arff"), s.map(p -> p.getFileName().toString()).sorted().toList(),
                    "the bench's own folder and files are gone");
        }
    }
}
