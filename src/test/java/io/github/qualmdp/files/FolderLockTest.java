package io.github.qualmdp.files;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class FolderLockTest {
    @TempDir
    Path tmp;

    /** A folder {@code d} and a file outside it that a planted lock file tries to reach. */
    private Path folderBeside(Path victim) throws IOException {
        Files.writeString(victim, "the user's text\n");
        return Files.createDirectories(tmp.resolve("d"));
    }

    @Test
    void aLockFileThatIsALinkToAnotherFileIsRefusedAndTheOtherFileKept() throws IOException {
        for (boolean symbolic : new boolean[] {true, false}) {
            Path victim = tmp.resolve("victim-" + symbolic + ".txt");
            Path dir = folderBeside(victim);
            Path lock = dir.resolve(RunLayout.LOCK);
            Files.deleteIfExists(lock);
            if (symbolic) {
                Files.createSymbolicLink(lock, victim);
            } else {
                Files.createLink(lock, victim);
            }
            InvalidInputException e = assertThrows(InvalidInputException.class, () -> FolderLock.acquire(dir, "run"));
            assertTrue(e.getMessage().startsWith(lock + ": " + (symbolic ? "is a symbolic link" : "has other hard links")),
                    e.getMessage());
            assertEquals("the user's text\n", Files.readString(victim));
            assertEquals(symbolic, Files.isSymbolicLink(lock), "the link is left as it was");
        }
    }

    @Test
    void aUsersFileOfTheLockFilesNameIsRefusedAndKept() throws IOException {
        Path dir = folderBeside(tmp.resolve("victim.txt"));
        Files.writeString(dir.resolve(RunLayout.LOCK), "my notes\n");
        InvalidInputException e = assertThrows(InvalidInputException.class, () -> FolderLock.acquire(dir, "run"));
        assertTrue(e.getMessage().contains("does not hold a qualmdp lock"), e.getMessage());
        assertEquals("my notes\n", Files.readString(dir.resolve(RunLayout.LOCK)));
    }

    @Test
    void anEmptyOrStaleLockFileIsTakenOver() throws IOException {
        Path dir = folderBeside(tmp.resolve("victim.txt"));
        Files.writeString(dir.resolve(RunLayout.LOCK), "");
        FolderLock.acquire(dir, "run").close();
        Files.writeString(dir.resolve(RunLayout.LOCK), "qualmdp run (pid 99999, started 2026-01-01T00:00:00Z)\n");
        try (FolderLock l = FolderLock.acquire(dir, "learn")) {
            assertEquals(l.owner() + "\n", Files.readString(dir.resolve(RunLayout.LOCK)));
        }
    }
}
