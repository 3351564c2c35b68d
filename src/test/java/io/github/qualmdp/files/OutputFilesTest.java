package io.github.qualmdp.files;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermission;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.List;
import java.util.Set;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class OutputFilesTest {
    @TempDir
    Path tmp;

    static boolean posix() {
        return java.nio.file.FileSystems.getDefault().supportedFileAttributeViews().contains("posix");
    }

    @Test
    void aWrittenFileHasTheModeOfAnyNewFileNotAlways0600() throws IOException {
        assumeTrue(posix());
        // an independent reference: the mode the file system gives a plain new file under this umask
        Path reference = Files.createFile(tmp.resolve("reference"));
        Set<PosixFilePermission> expected = Files.getPosixFilePermissions(reference);
        Path f = tmp.resolve("out.txt");
        OutputFiles.writeString(f, false, "x");
        assertEquals(PosixFilePermissions.toString(expected), PosixFilePermissions.toString(
                Files.getPosixFilePermissions(f)));
        assumeTrue(expected.contains(PosixFilePermission.OTHERS_READ), "umask 0022 or looser");
        assertTrue(Files.getPosixFilePermissions(f).contains(PosixFilePermission.OTHERS_READ));
    }

    @Test
    void namesUpTo255BytesCanBeWrittenTheirTemporariesStayWithinTheLimit() throws IOException {
        for (String name : List.of("a".repeat(230), "b".repeat(250), "c".repeat(255),
                "é".repeat(127), "x".repeat(200) + "€".repeat(18))) {
            assertTrue(name.getBytes(StandardCharsets.UTF_8).length <= 255, name);
            Path f = tmp.resolve(name);
            OutputFiles.writeString(f, false, "ok");
            assertEquals("ok", Files.readString(f));
            String prefix = OutputFiles.temporaryPrefix(name);
            assertTrue((prefix + Long.toUnsignedString(-1L) + ".tmp").getBytes(StandardCharsets.UTF_8).length <= 255,
                    prefix);
            assertTrue(OutputFiles.isTemporaryOf(prefix + "123.tmp", name));
        }
        assertThrows(InvalidInputException.class, () -> OutputFiles.writeString(tmp.resolve("d".repeat(256)), false, "x"));
        assertTrue(!OutputFiles.temporaryPrefix("a".repeat(230)).equals(OutputFiles.temporaryPrefix("a".repeat(231))),
                "two long names that share their start have different temporaries");
    }

    @Test
    void aDanglingSymlinkIsNotReplacedWithoutForceAndNeverFollowed() throws IOException {
        Path target = tmp.resolve("elsewhere/target.txt");
        Path link = tmp.resolve("link.txt");
        Files.createSymbolicLink(link, target);
        InvalidInputException e = assertThrows(InvalidInputException.class,
                () -> OutputFiles.writeString(link, false, "x"));
        assertTrue(e.getMessage().contains("symbolic link") && e.getMessage().contains("--force"), e.getMessage());
        assertTrue(Files.isSymbolicLink(link));
        OutputFiles.writeString(link, true, "x");
        assertFalse(Files.isSymbolicLink(link), "the link itself is replaced");
        assertEquals("x", Files.readString(link));
        assertFalse(Files.exists(target.getParent()), "nothing written where it pointed");
        // a live link: also replaced, its target untouched
        Path real = Files.writeString(tmp.resolve("real.txt"), "keep");
        Path live = Files.createSymbolicLink(tmp.resolve("live.txt"), real);
        assertThrows(InvalidInputException.class, () -> OutputFiles.writeString(live, false, "x"));
        OutputFiles.writeString(live, true, "new");
        assertEquals("keep", Files.readString(real));
        assertFalse(Files.isSymbolicLink(live), "the link itself is replaced");
    }

    @Test
    void aParentThatIsAFileIsNamedAsTheReason() throws IOException {
        Path file = Files.writeString(tmp.resolve("file"), "x");
        InvalidInputException e = assertThrows(InvalidInputException.class,
                () -> OutputFiles.writeString(file.resolve("x.arff"), false, "y"));
        assertTrue(e.getMessage().contains(file + " is a file, not a folder"), e.getMessage());
        e = assertThrows(InvalidInputException.class, () -> OutputFiles.checkFolder(file.resolve("a/b")));
        assertTrue(e.getMessage().contains("is a file"), e.getMessage());
    }

    @Test
    void aReadOnlyFolderIsRefusedBeforeAnyWork() throws IOException {
        assumeTrue(posix());
        Path ro = Files.createDirectory(tmp.resolve("ro"));
        Files.setPosixFilePermissions(ro, PosixFilePermissions.fromString("r-xr-xr-x"));
        try {
            assumeTrue(!Files.isWritable(ro), "root writes anywhere");
            InvalidInputException e = assertThrows(InvalidInputException.class,
                    () -> OutputFiles.checkFolder(ro.resolve("out")));
            assertTrue(e.getMessage().contains("not writable"), e.getMessage());
        } finally {
            Files.setPosixFilePermissions(ro, PosixFilePermissions.fromString("rwxr-xr-x"));
        }
    }

    @Test
    void temporariesOfListsOnlyTheTemporaryNamesOfTheFileAndDeletesNothing() throws IOException {
        List<String> all = List.of(".a.arff.1.tmp", ".a.arff.18446744073709551615.tmp", ".a.arff.x.tmp",
                ".b.arff.1.tmp", "a.arff", ".a.arff.1.tmp.keep");
        for (String n : all) {
            Files.writeString(tmp.resolve(n), n);
        }
        assertEquals(List.of(".a.arff.1.tmp", ".a.arff.18446744073709551615.tmp"),
                OutputFiles.temporariesOf(tmp, "a.arff"));
        try (Stream<Path> s = Files.list(tmp)) {
            assertEquals(Set.copyOf(all), Set.copyOf(s.map(p -> p.getFileName().toString()).toList()));
        }
    }

    @Test
    void aTemporaryThatAWriteHoldsIsNotRemoved() throws Exception {
        Path f = tmp.resolve("slow.arff");
        java.util.concurrent.CountDownLatch started = new java.util.concurrent.CountDownLatch(1);
        java.util.concurrent.CountDownLatch go = new java.util.concurrent.CountDownLatch(1);
        Thread writer = new Thread(() -> OutputFiles.write(f, false, out -> {
            out.write(new byte[100]);
            started.countDown();
            try {
                go.await();
            } catch (InterruptedException e) {
                throw new IOException(e);
            }
            out.write(new byte[100]);
        }));
        writer.start();
        started.await();
        List<String> held = OutputFiles.temporariesOf(tmp, "slow.arff");
        assertEquals(1, held.size());
        assertFalse(OutputFiles.deleteIfStale(tmp.resolve(held.get(0))), "in use");
        assertTrue(Files.exists(tmp.resolve(held.get(0))));
        go.countDown();
        writer.join();
        assertEquals(200, Files.size(f));
    }

    @Test
    void aFailedWriteLeavesNeitherTheFileNorATemporary() throws IOException {
        Path f = tmp.resolve("f.txt");
        assertThrows(java.io.UncheckedIOException.class, () -> OutputFiles.write(f, false, out -> {
            out.write(1);
            throw new IOException("No space left on device");
        }));
        try (Stream<Path> s = Files.list(tmp)) {
            assertEquals(0, s.count());
        }
    }
}
