package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.files.RunStatus;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Issue 13 item 8: running out of memory is one line naming the request and the remedy, exit 1. */
class MemoryTest {
    @TempDir
    Path tmp;

    @Test
    void anOutOfMemoryIsOneLineWithTheRemedyAndTheFolderSaysIncomplete() throws Exception {
        Path log = OneGoalLog.explore(tmp.resolve("log.arff"), 20000);
        Path out = tmp.resolve("out");
        ChildJvm.Result r = ChildJvm.run(tmp.resolve("learn.log"), 120, List.of("-Xmx8m"), "learn", "--data",
                log.toString(), "--out", out.toString());
        assertEquals(1, r.status(), r.output());
        String err = r.output().strip();
        assertFalse(err.contains("Exception") || err.contains("\tat "), err);
        String last = err.lines().reduce((a, b) -> b).orElse("");
        assertTrue(last.startsWith("qualmdp: out of memory: 'qualmdp learn --data " + log) && last.contains("-Xmx")
                && last.contains("--grid-cell"), last);
        assertTrue(err.lines().filter(l -> l.startsWith("qualmdp:")).count() == 1, err);
        assertTrue(!Files.exists(out) || RunStatus.status(out).state() == RunStatus.State.INCOMPLETE,
                "no folder, or one that says it is incomplete");
    }
}
