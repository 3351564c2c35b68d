package io.github.qualmdp.files;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.stream.Collectors;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class RunFolderTest {
    @TempDir
    Path tmp;

    static final List<String> FILES = List.of("model.json", "report.md", "oracle.bin", "refined-model.json");

    static RunRecord record() {
        return RunRecord.of("run", List.of(), 1L, null, null, null, null);
    }

    /** A finished run into {@code dir} that writes {@code names} with {@code content}. */
    static RunRecord run(Path dir, List<String> names, String content, boolean force) {
        try (RunFolder.Session s = RunFolder.open(dir, "run", RunLayout.RECORD, FILES, force)) {
            for (String n : names) {
                OutputFiles.writeString(s.file(n), true, content + " " + n);
            }
            return s.commit(record());
        }
    }

    /** The folder's files but the lock file, which stays in a folder qualmdp wrote. */
    static Set<String> names(Path dir) throws IOException {
        Set<String> n = allNames(dir);
        n.remove(RunLayout.LOCK);
        return n;
    }

    static Set<String> allNames(Path dir) throws IOException {
        try (Stream<Path> s = Files.list(dir)) {
            return s.map(p -> p.getFileName().toString()).collect(Collectors.toCollection(TreeSet::new));
        }
    }

    @Test
    void aFinishedRunListsEveryFileWithItsDigestLeavesNoMarkerAndFreesTheLock() throws IOException {
        Path dir = tmp.resolve("d");
        RunRecord r = run(dir, List.of("model.json", "report.md"), "a", false);
        assertEquals(Set.of("model.json", "report.md", "run.json"), names(dir));
        assertEquals(List.of("model.json", "report.md"), r.files().stream().map(RunRecord.FileEntry::name).toList());
        for (RunRecord.FileEntry f : r.files()) {
            assertEquals(Hashes.sha256(dir.resolve(f.name())), f.sha256());
            assertEquals(Files.size(dir.resolve(f.name())), f.bytes());
        }
        RunRecord read = RunStatus.readRecord(dir.resolve(RunLayout.RECORD));
        assertEquals(r, read, "the record reads back as written");
        assertEquals(RunStatus.State.COMPLETE, RunStatus.status(dir).state());
        FolderLock.acquire(dir, "test").close();
    }

    @Test
    void aRerunReplacesItsOwnFilesAndRemovesThoseItDoesNotWrite() throws IOException {
        Path dir = tmp.resolve("d");
        run(dir, List.of("model.json", "report.md", "refined-model.json"), "first", false);
        run(dir, List.of("model.json", "report.md"), "second", false);
        assertEquals(Set.of("model.json", "report.md", "run.json"), names(dir), "refined-model.json of the first run goes");
        assertEquals("second model.json", Files.readString(dir.resolve("model.json")));
        assertEquals(RunStatus.State.COMPLETE, RunStatus.status(dir).state());
    }

    @Test
    void aFolderWithAForeignRunJsonIsNotOursAndForceNeverDeletesAUsersFile() throws IOException {
        Path dir = tmp.resolve("d");
        Files.createDirectories(dir);
        Files.writeString(dir.resolve("run.json"), "other tool log");
        Files.writeString(dir.resolve("report.md"), "notes");
        Files.writeString(dir.resolve("mine.txt"), "mine");
        InvalidInputException e = assertThrows(InvalidInputException.class,
                () -> run(dir, List.of("model.json", "report.md"), "a", false));
        assertTrue(e.getMessage().contains("run.json is not one") && e.getMessage().contains("--force"), e.getMessage());
        assertEquals("notes", Files.readString(dir.resolve("report.md")));
        assertEquals("other tool log", Files.readString(dir.resolve("run.json")));
        assertEquals(Set.of("mine.txt", "report.md", "run.json"), allNames(dir), "no lock or marker left behind");

        run(dir, List.of("model.json", "report.md"), "forced", true);
        assertEquals("forced report.md", Files.readString(dir.resolve("report.md")), "--force overwrites");
        assertEquals("mine", Files.readString(dir.resolve("mine.txt")));
        // the next run may replace what qualmdp wrote, but still not mine.txt
        run(dir, List.of("model.json"), "again", false);
        assertEquals(Set.of("mine.txt", "model.json", "run.json"), names(dir));
    }

    @Test
    void aFileNamedLikeTheMarkerThatIsNotOneNeedsForce() throws IOException {
        Path dir = tmp.resolve("d");
        run(dir, List.of("model.json", "report.md"), "a", false);
        Path marker = dir.resolve(RunLayout.IN_PROGRESS);
        Files.writeString(marker, "my notes on the run");
        Map<String, byte[]> before = new TreeMap<>();
        for (String n : names(dir)) {
            before.put(n, Files.readAllBytes(dir.resolve(n)));
        }
        InvalidInputException e = assertThrows(InvalidInputException.class,
                () -> run(dir, List.of("model.json"), "b", false));
        assertTrue(e.getMessage().contains(RunLayout.IN_PROGRESS) && e.getMessage().contains("not a qualmdp")
                && e.getMessage().contains("--force"), e.getMessage());
        assertUnchanged(dir, before, "a refused run");
        assertEquals(before.keySet(), names(dir), "a refused run adds nothing");
        e = assertThrows(InvalidInputException.class, () -> RunAmendment.amend(dir, "figures", List.of("report.md"),
                List.of("report.md"), false, () -> List.of()));
        assertTrue(e.getMessage().contains("--force"), e.getMessage());
        assertUnchanged(dir, before, "a refused amend");
        assertEquals(before.keySet(), names(dir), "a refused amend adds nothing");

        Path alone = tmp.resolve("alone");
        Files.createDirectories(alone);
        Files.writeString(alone.resolve(RunLayout.IN_PROGRESS), "{}");
        assertThrows(InvalidInputException.class, () -> run(alone, List.of("model.json"), "c", false));
        assertEquals("{}", Files.readString(alone.resolve(RunLayout.IN_PROGRESS)));

        run(dir, List.of("model.json"), "forced", true);
        assertEquals(Set.of("model.json", "run.json"), names(dir), "--force replaces it, and the run ends clean");
    }

    @Test
    void redrawingRefusesAUsersFileOfANewFiguresNameAndForceReplacesOnlyWhatItDraws() throws IOException {
        // a figure an older version did not draw (loss.png): the record does not list it, so the file is a user's
        Path dir = tmp.resolve("d");
        run(dir, List.of("model.json", "report.md"), "a", false);
        Files.writeString(dir.resolve("loss.png"), "my own figure");
        Files.writeString(dir.resolve("values-refined.png"), "another of mine");
        Map<String, byte[]> before = new TreeMap<>();
        for (String n : names(dir)) {
            before.put(n, Files.readAllBytes(dir.resolve(n)));
        }
        List<String> names = List.of("report.md", "loss.png", "values-refined.png");
        List<String> draws = List.of("report.md", "loss.png");
        java.util.function.Supplier<List<Path>> writer = () -> {
            for (String n : draws) {
                OutputFiles.write(dir.resolve(n), true, out -> out.write(("drawn " + n).getBytes()));
            }
            return draws.stream().map(dir::resolve).toList();
        };
        InvalidInputException e = assertThrows(InvalidInputException.class,
                () -> RunAmendment.amend(dir, "figures", names, draws, false, writer));
        assertTrue(e.getMessage().contains("loss.png") && e.getMessage().contains("not written by qualmdp")
                && e.getMessage().contains("--force"), e.getMessage());
        assertUnchanged(dir, before, "a refused redraw");
        assertEquals(before.keySet(), names(dir), "a refused redraw adds nothing");

        RunRecord r = RunAmendment.amend(dir, "figures", names, draws, true, writer);
        assertEquals("drawn loss.png", Files.readString(dir.resolve("loss.png")), "--force replaces it");
        assertEquals("another of mine", Files.readString(dir.resolve("values-refined.png")),
                "a user's file of a name it does not draw stays, even with --force");
        assertEquals(List.of("loss.png", "model.json", "report.md"),
                r.files().stream().map(RunRecord.FileEntry::name).toList());
        assertEquals(RunStatus.State.COMPLETE, RunStatus.status(dir).state());
        // now the record lists loss.png: redrawing it needs no --force
        RunAmendment.amend(dir, "figures", names, draws, false, writer);
    }

    @Test
    void aFileChangedSinceTheRunNeedsForceAndIsNeverDeleted() throws IOException {
        Path dir = tmp.resolve("d");
        run(dir, List.of("model.json", "report.md", "refined-model.json"), "a", false);
        Files.writeString(dir.resolve("report.md"), "my edits");
        Files.writeString(dir.resolve("refined-model.json"), "my refined model");
        assertEquals(RunStatus.State.MODIFIED, RunStatus.status(dir).state());
        InvalidInputException e = assertThrows(InvalidInputException.class,
                () -> run(dir, List.of("model.json", "report.md"), "b", false));
        assertTrue(e.getMessage().contains("changed since qualmdp wrote it") && e.getMessage().contains("--force"),
                e.getMessage());
        assertEquals("my edits", Files.readString(dir.resolve("report.md")));
        assertEquals(RunStatus.State.MODIFIED, RunStatus.status(dir).state(), "the refused run touched nothing");
        run(dir, List.of("model.json", "report.md"), "b", true);
        assertEquals("b report.md", Files.readString(dir.resolve("report.md")));
        assertEquals("my refined model", Files.readString(dir.resolve("refined-model.json")),
                "a changed file the run does not write is not deleted");
    }

    @Test
    void anUnfinishedRunIsMarkedAndTheNextClearsExactlyTheFilesItNamed() throws IOException {
        Path dir = tmp.resolve("d");
        Files.createDirectories(dir);
        // what a run killed mid-way leaves: its marker, some of its files, a temporary
        RunStatus.InProgress killed = new RunStatus.InProgress(RunStatus.InProgress.FORMAT, "run", "1-2-3", 99999,
                "2026-01-01T00:00:00Z", List.of("model.json", "refined-model.json", "exploration.arff"));
        Files.writeString(dir.resolve(RunLayout.IN_PROGRESS), RunStatus.json(killed));
        Files.writeString(dir.resolve("refined-model.json"), "half a run");
        Files.writeString(dir.resolve(".exploration.arff.123456.tmp"), "x".repeat(1000));
        Files.writeString(dir.resolve(".notes.txt.1.tmp"), "someone else's temporary");
        Files.writeString(dir.resolve("exploration.arff.tmp"), "not a qualmdp temporary name");
        RunStatus.Status st = RunStatus.status(dir);
        assertEquals(RunStatus.State.INCOMPLETE, st.state());
        assertTrue(st.detail().contains("99999") && st.detail().contains("did not finish"), st.detail());

        run(dir, List.of("model.json"), "next", false);
        assertEquals(Set.of(".notes.txt.1.tmp", "exploration.arff.tmp", "model.json", "run.json"), names(dir));
    }

    @Test
    void aMarkerIsWrittenBeforeTheEarlierRunIsClearedAndNamesBothRunsFiles() throws IOException {
        Path dir = tmp.resolve("d");
        run(dir, List.of("model.json", "refined-model.json"), "a", false);
        try (RunFolder.Session s = RunFolder.open(dir, "run", RunLayout.RECORD, List.of("model.json", "report.md"),
                false)) {
            RunStatus.InProgress m = RunStatus.readMarker(dir.resolve(RunLayout.IN_PROGRESS));
            assertNotNull(m);
            assertEquals(s.marker(), m);
            assertEquals(ProcessHandle.current().pid(), m.pid());
            assertTrue(m.files().containsAll(List.of("model.json", "report.md", "refined-model.json", "run.json")),
                    m.files().toString());
            assertFalse(Files.exists(dir.resolve("run.json")), "the old record goes first");
            assertFalse(Files.exists(dir.resolve("model.json")), "so no two runs' files are ever mixed");
            assertEquals(RunStatus.State.INCOMPLETE, RunStatus.status(dir).state());
            assertTrue(Files.exists(dir.resolve(RunLayout.LOCK)));
            assertThrows(FolderLock.FolderBusyException.class, () -> FolderLock.acquire(dir, "test"));
        }
        assertEquals(Set.of(), names(dir), "a run that wrote nothing removes its marker; the earlier run is gone");
        assertNull(RunStatus.readRecord(dir.resolve(RunLayout.RECORD)));
    }

    /**
     * A run killed after it created its marker's temporary and before it moved it into place: the
     * earlier run is untouched (the marker comes before any deletion), the folder still reads as
     * finished, and the next run removes the temporary, while names that only look like it stay.
     */
    @Test
    void aKillBeforeTheMarkerIsInPlaceLeavesTheEarlierRunWholeAndTheNextRunRemovesTheTemporary()
            throws IOException {
        Path dir = tmp.resolve("d");
        RunRecord first = run(dir, List.of("model.json", "report.md"), "a", false);
        String stray = OutputFiles.temporaryPrefix(RunLayout.IN_PROGRESS) + "8841297746183420011.tmp";
        assertEquals("..qualmdp-in-progress.json.8841297746183420011.tmp", stray, "the name OutputFiles gives it");
        Files.writeString(dir.resolve(stray), "{\n  \"format\" : \"qualmdp-in-progress/1\",\n  \"comm");
        Set<String> lookAlikes = Set.of(".qualmdp-in-progress.json.1.tmp", "..qualmdp-in-progress.json.tmp",
                "..qualmdp-in-progress.json.12a.tmp");
        for (String n : lookAlikes) {
            Files.writeString(dir.resolve(n), "a user's file");
        }
        RunStatus.Status st = RunStatus.status(dir);
        assertEquals(RunStatus.State.COMPLETE, st.state(), st.detail());
        assertEquals(first, st.record(), "nothing of the earlier run changed");

        run(dir, List.of("model.json"), "b", false);
        Set<String> expected = new TreeSet<>(lookAlikes);
        expected.addAll(List.of("model.json", "run.json"));
        assertEquals(expected, names(dir), "the killed start's temporary goes, nothing else that is not the run's");
        for (String n : lookAlikes) {
            assertEquals("a user's file", Files.readString(dir.resolve(n)));
        }
    }

    /**
     * The marker names the record the run writes last, also when no earlier record is there (a fresh
     * folder, or one a killed run had already cleared): a kill while the record is written, or
     * between the record and the marker's removal, leaves only files the marker names and their
     * temporaries.
     */
    @Test
    void theMarkerNamesTheRecordSoAKillWhileItIsWrittenLeavesOnlyNamedFiles() throws IOException {
        Path fresh = tmp.resolve("fresh");
        Path cleared = tmp.resolve("cleared");
        Files.createDirectories(cleared);
        RunStatus.InProgress killed = new RunStatus.InProgress(RunStatus.InProgress.FORMAT, "run", "1-2-3", 99999,
                "2026-01-01T00:00:00Z", List.of("model.json", "run.json"));
        Files.writeString(cleared.resolve(RunLayout.IN_PROGRESS), RunStatus.json(killed));
        for (Path dir : List.of(fresh, cleared)) {
            try (RunFolder.Session s = RunFolder.open(dir, "run", RunLayout.RECORD, FILES, false)) {
                assertTrue(s.marker().files().contains(RunLayout.RECORD), dir + ": " + s.marker().files());
                OutputFiles.writeString(s.file("model.json"), true, "b");
                // what a kill while the record is written leaves: its temporary beside the marker
                Path recordTemp = dir.resolve(OutputFiles.temporaryPrefix(RunLayout.RECORD) + "42.tmp");
                Files.writeString(recordTemp, "{\n  \"format\" : \"qualmdp-ru");
                RunStatus.Status st = RunStatus.status(dir);
                assertEquals(RunStatus.State.INCOMPLETE, st.state(), st.detail());
                for (String n : names(dir)) {
                    assertTrue(n.equals(RunLayout.IN_PROGRESS) || st.marker().files().contains(n)
                            || st.marker().files().stream().anyMatch(f -> OutputFiles.isTemporaryOf(n, f)),
                            dir + ": " + n + " is not named by the marker " + st.marker().files());
                }
                Files.delete(recordTemp);
                s.commit(record());
            }
            assertEquals(Set.of("model.json", "run.json"), names(dir));
            assertEquals(RunStatus.State.COMPLETE, RunStatus.status(dir).state());
        }
    }

    @Test
    void cachesSurviveTheStartOfARunAndGoWhenTheRunDoesNotUseThem() throws IOException {
        Path dir = tmp.resolve("d");
        run(dir, List.of("model.json", "oracle.bin"), "a", false);
        try (RunFolder.Session s = RunFolder.open(dir, "run", RunLayout.RECORD, FILES, false)) {
            assertEquals("a oracle.bin", Files.readString(dir.resolve("oracle.bin")), "kept for the run to check");
            OutputFiles.writeString(s.file("model.json"), true, "b");
            s.commit(record());
        }
        assertEquals(Set.of("model.json", "run.json"), names(dir));
    }

    @Test
    void aFolderOfAPlannedFilesNameIsRefusedBeforeTheEarlierRunIsCleared() throws IOException {
        for (String n : List.of("oracle.bin", "model.json", RunLayout.RECORD)) {
            Path dir = tmp.resolve("dir-" + n);
            run(dir, List.of("model.json", "report.md", "oracle.bin"), "a", false);
            Path in = dir.resolve(n);
            Files.delete(in);
            Files.createDirectories(in.resolve("kept"));
            Set<String> before = names(dir);
            InvalidInputException e = assertThrows(InvalidInputException.class,
                    () -> RunFolder.open(dir, "run", RunLayout.RECORD, FILES, true));
            assertTrue(e.getMessage().startsWith(in + ": is a folder, expected a file"), e.getMessage());
            assertEquals(before, names(dir), n + ": nothing of the earlier run is deleted");
            assertTrue(Files.isDirectory(in.resolve("kept")));
        }
    }

    @Test
    void aMarkerThatListsAUsersFileDoesNotGetItDeleted() throws IOException {
        Path dir = tmp.resolve("d");
        run(dir, List.of("model.json"), "a", false);
        Files.writeString(dir.resolve("notes.txt"), "mine");
        Files.writeString(dir.resolve(RunLayout.IN_PROGRESS), RunStatus.json(new RunStatus.InProgress(
                RunStatus.InProgress.FORMAT, "run", "1", 1, "2026-01-01T00:00:00Z", List.of("notes.txt", "model.json"))));
        assertEquals(RunStatus.State.INCOMPLETE, RunStatus.status(dir).state());
        run(dir, List.of("report.md"), "b", false);
        assertEquals("mine", Files.readString(dir.resolve("notes.txt")), "no qualmdp command writes notes.txt");
        assertEquals(Set.of("notes.txt", "report.md", "run.json"), names(dir), "model.json, a name qualmdp writes, goes");
    }

    @Test
    void everyFileNameOfTheLayoutIsAnOutputName() throws IllegalAccessException {
        for (java.lang.reflect.Field f : RunFolder.class.getFields()) {
            if (f.getType() == String.class && java.lang.reflect.Modifier.isStatic(f.getModifiers())) {
                String n = (String) f.get(null);
                assertEquals(!n.startsWith("."), RunLayout.isOutputName(n), f.getName() + " = " + n);
            }
        }
        assertTrue(RunLayout.isOutputName(RunLayout.qualified("left")) && RunLayout.isOutputName(RunLayout.dbn("left"))
                && RunLayout.isOutputName(RunLayout.compareOracle("mixed")));
        assertFalse(RunLayout.isOutputName("notes.txt"));
    }

    @Test
    void aSecondWriterIsRefusedWithTheFirstsPid() throws IOException {
        Path dir = tmp.resolve("d");
        try (RunFolder.Session first = RunFolder.open(dir, "run", RunLayout.RECORD, FILES, false)) {
            FolderLock.FolderBusyException e = assertThrows(FolderLock.FolderBusyException.class,
                    () -> RunFolder.open(dir, "learn", RunLayout.RECORD, FILES, true));
            assertTrue(e.getMessage().contains("pid " + ProcessHandle.current().pid())
                    && e.getMessage().contains("qualmdp run"), e.getMessage());
            OutputFiles.writeString(first.file("model.json"), true, "first");
            first.commit(record());
        }
        assertEquals(RunStatus.State.COMPLETE, RunStatus.status(dir).state());
        FolderLock.acquire(dir, "test").close(); // free again
    }

    @Test
    void aStaleLockFileOfAKilledRunDoesNotBlock() throws IOException {
        Path dir = tmp.resolve("d");
        Files.createDirectories(dir);
        Files.writeString(dir.resolve(RunLayout.LOCK), "qualmdp run (pid 99999, started 2026-01-01T00:00:00Z)\n");
        run(dir, List.of("model.json"), "a", false);
        assertEquals(Set.of("model.json", "run.json"), names(dir));
    }

    @Test
    void aRunThatFailsBeforeWritingLeavesNoFolderItCreated() {
        Path dir = tmp.resolve("new/d");
        assertThrows(IllegalStateException.class, () -> {
            try (RunFolder.Session s = RunFolder.open(dir, "learn", RunLayout.RECORD, FILES, false)) {
                throw new IllegalStateException("K2 failed");
            }
        });
        assertFalse(Files.exists(dir));
    }

    @Test
    void aRunThatFailsAfterWritingLeavesTheFolderMarkedIncomplete() {
        Path dir = tmp.resolve("d");
        assertThrows(IllegalStateException.class, () -> {
            try (RunFolder.Session s = RunFolder.open(dir, "learn", RunLayout.RECORD, FILES, false)) {
                OutputFiles.writeString(s.file("model.json"), true, "half");
                throw new IllegalStateException("disk full");
            }
        });
        assertEquals(RunStatus.State.INCOMPLETE, RunStatus.status(dir).state());
        run(dir, List.of("report.md"), "next", false);
        assertEquals(RunStatus.State.COMPLETE, RunStatus.status(dir).state());
        assertFalse(Files.exists(dir.resolve("model.json")), "the failed run's file is cleared");
    }

    @Test
    void aRecordWhoseManifestPointsOutsideTheFolderIsNotQualmdps() throws IOException {
        Path dir = tmp.resolve("d");
        Path outside = tmp.resolve("precious.txt");
        Files.writeString(outside, "keep");
        Files.createDirectories(dir);
        for (String name : List.of("../precious.txt", "/etc/passwd", "a/b", "..", "", "x\u0000y", ".qualmdp.lock")) {
            RunRecord r = record().completed("id", "s", "e", List.of(new RunRecord.FileEntry(name, 4,
                    Hashes.sha256("keep"))));
            Files.writeString(dir.resolve("run.json"), RunStatus.json(r));
            assertNull(RunStatus.readRecord(dir.resolve("run.json")), name);
            assertThrows(InvalidInputException.class, () -> run(dir, List.of("model.json"), "a", false), name);
            assertEquals("keep", Files.readString(outside));
        }
        Files.writeString(dir.resolve(RunLayout.IN_PROGRESS), "{\"format\": \"qualmdp-in-progress/1\", "
                + "\"files\": [\"../precious.txt\"]}");
        assertNull(RunStatus.readMarker(dir.resolve(RunLayout.IN_PROGRESS)));
        run(dir, List.of("model.json"), "a", true);
        assertEquals("keep", Files.readString(outside));
    }

    @Test
    void otherFormatTagsAreNotQualmdps() throws IOException {
        Path f = tmp.resolve("run.json");
        Files.writeString(f, "{\"format\": \"qualmdp-run/1\", \"command\": \"run\", \"seed\": 1}");
        assertNull(RunStatus.readRecord(f), "the old untyped record is not read as ours");
        Files.writeString(f, "[1, 2]");
        assertNull(RunStatus.readRecord(f));
        Files.writeString(f, RunStatus.json(record()).replace(RunRecord.FORMAT, "qualmdp-run/3"));
        assertNull(RunStatus.readRecord(f));
        Files.writeString(f, RunStatus.json(record()));
        assertNotNull(RunStatus.readRecord(f));
    }

    /** A user's files named like qualmdp's temporaries, each with content that is not qualmdp's. */
    static Map<String, byte[]> lookAlikeTemporaries(Path dir) throws IOException {
        Map<String, byte[]> files = new TreeMap<>();
        files.put(".model.json.123.tmp", new byte[] {0, 1, 2, (byte) 0xff, '\n'});
        files.put(".report.md.7.tmp", "my draft".getBytes(StandardCharsets.UTF_8));
        files.put("..qualmdp-in-progress.json.77.tmp", "{\"format\" : \"qualmdp-in-progress/1\"}"
                .getBytes(StandardCharsets.UTF_8)); // not as qualmdp writes its marker
        files.put("..qualmdp-in-progress.json.78.tmp", new byte[0]);
        files.put(".run.json.5.tmp", "{\n  \"format\" : \"other-tool/1\"\n}\n"
                .getBytes(StandardCharsets.UTF_8));
        for (var f : files.entrySet()) {
            Files.write(dir.resolve(f.getKey()), f.getValue());
        }
        return files;
    }

    static void assertUnchanged(Path dir, Map<String, byte[]> files, String at) throws IOException {
        for (var f : files.entrySet()) {
            Path p = dir.resolve(f.getKey());
            assertTrue(Files.exists(p), at + ": " + f.getKey() + " was deleted");
            assertArrayEquals(f.getValue(), Files.readAllBytes(p), at + ": " + f.getKey());
        }
    }

    /**
     * --force lets a run write its files into a folder that is not qualmdp's, never delete one that
     * is not provably its own: files named like its temporaries stay byte-identical, through the
     * forced run and the reruns after it (a temporary of a name that only a record lists was not
     * left by qualmdp). A marker temporary whose content is a qualmdp marker's goes.
     */
    @Test
    void aForcedRunIntoAForeignFolderLeavesFilesNamedLikeItsTemporaries() throws IOException {
        Path dir = tmp.resolve("d");
        Files.createDirectories(dir);
        Files.writeString(dir.resolve("mine.txt"), "mine");
        var users = lookAlikeTemporaries(dir);
        String killedStart = "..qualmdp-in-progress.json.88.tmp";
        Files.writeString(dir.resolve(killedStart), RunStatus.json(new RunStatus.InProgress(
                RunStatus.InProgress.FORMAT, "run", "1-2-3", 99999, "2026-01-01T00:00:00Z", List.of("model.json"))));
        assertThrows(InvalidInputException.class, () -> run(dir, List.of("model.json"), "a", false));
        assertUnchanged(dir, users, "refused");

        run(dir, List.of("model.json", "report.md"), "forced", true);
        assertUnchanged(dir, users, "forced run");
        assertFalse(Files.exists(dir.resolve(killedStart)), "a temporary that holds a qualmdp marker is qualmdp's");
        run(dir, List.of("model.json"), "again", false);
        // in a folder that is now qualmdp's an empty marker temporary is what a run stopped at its
        // creation leaves: it goes; every other look-alike stays
        users.remove("..qualmdp-in-progress.json.78.tmp");
        assertUnchanged(dir, users, "rerun");
        Set<String> expected = new TreeSet<>(users.keySet());
        expected.addAll(List.of("mine.txt", "model.json", "run.json"));
        assertEquals(expected, names(dir));
    }

    /** A folder of nothing but files named like qualmdp's temporaries is not qualmdp's: it needs --force, which keeps them. */
    @Test
    void aFolderOfLookAlikeTemporariesIsNotQualmdpsAndKeepsThem() throws IOException {
        Path dir = tmp.resolve("d");
        Files.createDirectories(dir);
        var users = lookAlikeTemporaries(dir);
        assertEquals(RunStatus.State.FOREIGN, RunStatus.status(dir).state());
        InvalidInputException e = assertThrows(InvalidInputException.class,
                () -> run(dir, List.of("model.json", "report.md"), "a", false));
        assertTrue(e.getMessage().contains("--force"), e.getMessage());
        assertUnchanged(dir, users, "refused");
        assertEquals(users.keySet(), allNames(dir), "no lock or marker left behind");

        run(dir, List.of("model.json", "report.md"), "forced", true);
        assertUnchanged(dir, users, "forced run");
    }

    /**
     * A first run stopped at its first write (the marker's temporary, holding a qualmdp marker's
     * start, beside the lock file in the folder it created) leaves a folder that reads as
     * qualmdp's unfinished one; the next run clears it without --force. A marker temporary that
     * does not begin as a marker proves nothing.
     */
    @Test
    void aFirstRunStoppedWhileWritingItsMarkerLeavesAnIncompleteFolder() throws IOException {
        Path dir = tmp.resolve("d");
        Files.createDirectories(dir);
        Files.writeString(dir.resolve(RunLayout.LOCK), "qualmdp run (pid 99999, started 2026-01-01T00:00:00Z)\n");
        String marker = RunStatus.json(new RunStatus.InProgress(RunStatus.InProgress.FORMAT, "run", "1-2-3", 99999,
                "2026-01-01T00:00:00Z", List.of("model.json", "run.json")));
        Path temp = dir.resolve(OutputFiles.temporaryPrefix(RunLayout.IN_PROGRESS) + "4711.tmp");
        Files.writeString(temp, marker.substring(0, marker.indexOf("\"command\"")));
        RunStatus.Status st = RunStatus.status(dir);
        assertEquals(RunStatus.State.INCOMPLETE, st.state(), st.detail());
        assertTrue(st.ours());

        run(dir, List.of("model.json"), "next", false);
        assertEquals(Set.of("model.json", "run.json"), names(dir));

        Path other = tmp.resolve("other");
        Files.createDirectories(other);
        Files.writeString(other.resolve(temp.getFileName().toString()), marker.substring(0, 20));
        assertEquals(RunStatus.State.FOREIGN, RunStatus.status(other).state(), "20 bytes do not reach the format tag");
    }

    /** The start of a run record in a record's temporary proves it qualmdp's in any folder; other content does not. */
    @Test
    void aRecordTemporaryIsQualmdpsByItsContent() throws IOException {
        Path dir = tmp.resolve("d");
        Files.createDirectories(dir);
        Files.writeString(dir.resolve("mine.txt"), "mine");
        String record = RunStatus.json(record());
        String ours = OutputFiles.temporaryPrefix(RunLayout.RECORD) + "9.tmp";
        String theirs = OutputFiles.temporaryPrefix(RunLayout.COMPARE_RECORD) + "9.tmp";
        Files.writeString(dir.resolve(ours), record.substring(0, record.indexOf(RunRecord.FORMAT) + RunRecord.FORMAT.length()));
        Files.writeString(dir.resolve(theirs), record.replace(RunRecord.FORMAT, "qualmdp-run/1"));
        run(dir, List.of("model.json"), "forced", true);
        assertEquals(Set.of("mine.txt", "model.json", "run.json", theirs), names(dir));
    }

    @Test
    void defaultFoldersAreOneCleanLevelUnderOutput() {
        assertEquals(Path.of("output", "one-goal"), RunLayout.defaultFolder("one-goal"));
        assertEquals(Path.of("output", ".._.._esc"), RunLayout.defaultFolder("../../esc"));
        assertEquals(Path.of("output", "_"), RunLayout.defaultFolder(".."));
        assertEquals(Path.of("output", "a_b_c"), RunLayout.defaultFolder("a b\u0000c"));
        for (String n : List.of("../../esc", "..", ".", "a/b", "a\\b", "a\u0000b", "a\nb", "")) {
            assertFalse(RunLayout.isPlainName(n), n);
            assertEquals(1, RunLayout.defaultFolder(n).getNameCount() - 1);
        }
        assertTrue(RunLayout.isPlainName("my world (v2)"));
    }
}
