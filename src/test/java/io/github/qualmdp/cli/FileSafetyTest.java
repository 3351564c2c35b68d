package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.files.FolderLock;
import io.github.qualmdp.files.RunLayout;
import io.github.qualmdp.files.RunRecord;
import io.github.qualmdp.files.RunStatus;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.stream.Collectors;
import java.util.stream.Stream;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The reproductions of issue 13's items 1-6 and 15 through the command line, in-process: nothing
 * a user had is changed, nothing outside the output folder is touched, a folder never mixes two
 * runs.
 */
class FileSafetyTest {
    static final String[] FAST = {"--transitions", "2000", "--eval-episodes", "100", "--repeat", "1", "--oracle-cell",
        "0.25", "--oracle-samples", "8"};

    @TempDir
    static Path tmp;
    static Path log;

    static CliHarness.Result run(Path dir, String... extra) {
        List<String> a = new ArrayList<>(List.of("run", "one-goal", "--out=" + dir));
        a.addAll(Arrays.asList(FAST));
        a.addAll(Arrays.asList(extra));
        return CliHarness.run(a.toArray(String[]::new));
    }

    /** Every file of the folder (the lock file of a folder qualmdp wrote included). */
    static Set<String> names(Path dir) throws IOException {
        try (Stream<Path> s = Files.list(dir)) {
            return s.map(p -> p.getFileName().toString()).collect(Collectors.toCollection(TreeSet::new));
        }
    }

    @BeforeAll
    static void explore() {
        log = OneGoalLog.explore(tmp.resolve("log.arff"), 2000);
    }

    /** Item 1: a run.json of another tool does not make a folder qualmdp's. */
    @Test
    void runLearnAndAbstractRefuseAFolderWithAForeignRecord() throws IOException {
        for (String cmd : List.of("run", "learn", "abstract")) {
            Path d = tmp.resolve("foreign-" + cmd);
            Files.createDirectories(d);
            Files.writeString(d.resolve("report.md"), "notes");
            Files.writeString(d.resolve("model.json"), "{\"mine\":1}");
            Files.writeString(d.resolve("run.json"), "other tool log");
            Files.writeString(d.resolve("qtree.json"), "{\"my\": \"tree\"}");
            CliHarness.Result r = cmd.equals("run") ? run(d)
                    : CliHarness.run(cmd, "--data", log.toString(), "--out", d.toString());
            assertEquals(2, r.status(), cmd + ": " + r.err());
            assertTrue(r.err().contains("run.json is not one") && r.err().contains("--force"), r.err());
            assertEquals("notes", Files.readString(d.resolve("report.md")));
            assertEquals("{\"mine\":1}", Files.readString(d.resolve("model.json")));
            assertEquals("other tool log", Files.readString(d.resolve("run.json")));
            assertEquals("{\"my\": \"tree\"}", Files.readString(d.resolve("qtree.json")));
            assertEquals(Set.of("model.json", "qtree.json", "report.md", "run.json"), names(d));
        }
    }

    /** Item 1, --force: the run writes, but notes.txt (not a file of a run) stays, and so it does on the next run. */
    @Test
    void forceWritesIntoAForeignFolderButNeverDeletesWhatQualmdpDidNotWrite() throws IOException {
        Path d = tmp.resolve("forced");
        Files.createDirectories(d);
        Files.writeString(d.resolve("notes.txt"), "mine");
        Files.writeString(d.resolve("run.json"), "other tool log");
        CliHarness.Result r = CliHarness.run("learn", "--data", log.toString(), "--out", d.toString(), "--force");
        assertEquals(0, r.status(), r.err());
        assertEquals(RunStatus.State.COMPLETE, RunStatus.status(d).state());
        r = CliHarness.run("learn", "--data", log.toString(), "--out", d.toString(), "--no-grid");
        assertEquals(0, r.status(), r.err());
        assertEquals("mine", Files.readString(d.resolve("notes.txt")));
        assertFalse(Files.exists(d.resolve("grid-model.json")), "the earlier learn's grid model goes");
    }

    /**
     * --force writes into a user's folder, never deletes there what qualmdp cannot prove its own:
     * files named like the temporaries of the files learn writes, or of its marker and record, stay
     * byte-identical.
     */
    @Test
    void forceKeepsAUsersFilesNamedLikeQualmdpsTemporaries() throws IOException {
        Path d = tmp.resolve("forced-lookalikes");
        Files.createDirectories(d);
        Map<String, byte[]> users = new TreeMap<>(Map.of(
                ".model.json.123.tmp", "my model draft".getBytes(StandardCharsets.UTF_8),
                "..qualmdp-in-progress.json.123.tmp", "not a marker".getBytes(StandardCharsets.UTF_8),
                ".run.json.123.tmp", new byte[] {1, 2, 3}));
        for (var f : users.entrySet()) {
            Files.write(d.resolve(f.getKey()), f.getValue());
        }
        CliHarness.Result r = CliHarness.run("learn", "--data", log.toString(), "--out", d.toString());
        assertEquals(2, r.status(), "a folder of such files is not qualmdp's: " + r.err());
        r = CliHarness.run("learn", "--data", log.toString(), "--out", d.toString(), "--force");
        assertEquals(0, r.status(), r.err());
        assertEquals(RunStatus.State.COMPLETE, RunStatus.status(d).state());
        for (var f : users.entrySet()) {
            assertTrue(Files.exists(d.resolve(f.getKey())), f.getKey() + " was deleted");
            assertArrayEquals(f.getValue(), Files.readAllBytes(d.resolve(f.getKey())), f.getKey());
        }
    }

    /** abstract and compare folders carry the same record and manifest (compare's is compare.json). */
    @Test
    void abstractAndCompareFoldersHaveAManifestAndReplaceOnlyTheirOwnFiles() throws IOException {
        Path a = tmp.resolve("abstract");
        assertEquals(0, CliHarness.run("abstract", "--data", log.toString(), "--out", a.toString()).status());
        RunStatus.Status st = RunStatus.status(a);
        assertEquals(RunStatus.State.COMPLETE, st.state(), st.detail());
        assertEquals("abstract", st.record().command());
        assertTrue(st.record().files().stream().anyMatch(f -> f.name().equals("qtree.json")));
        Files.writeString(a.resolve("qtree.txt"), "my notes on the tree");
        CliHarness.Result r = CliHarness.run("abstract", "--data", log.toString(), "--out", a.toString());
        assertEquals(2, r.status(), r.err());
        assertTrue(r.err().contains("qtree.txt: changed since qualmdp wrote it"), r.err());

        Path c = tmp.resolve("compare");
        String[] cmp = {"compare", "one-goal", "--seeds", "1", "--transitions", "1500", "--repeat", "1", "--eval-episodes",
            "50", "--oracle-cell", "0.5", "--oracle-samples", "4", "--no-refine", "--out", c.toString()};
        for (int i = 0; i < 2; i++) {
            r = CliHarness.run(cmp);
            assertEquals(0, r.status(), r.err());
            st = RunStatus.status(c);
            assertEquals(RunStatus.State.COMPLETE, st.state(), st.detail());
            assertEquals("compare", st.record().command());
            assertTrue(Files.exists(c.resolve(RunLayout.COMPARE_RECORD)) && !Files.exists(c.resolve(RunLayout.RECORD)));
            Set<String> listed = st.record().files().stream().map(RunRecord.FileEntry::name).collect(Collectors.toSet());
            assertTrue(listed.containsAll(List.of("table.md", "table.csv", "oracle-one-goal.bin",
                    "comparison-score.png")), listed.toString());
        }
    }

    /** Item 2: a scenario name that climbs out of output/ is refused before anything is written. */
    @Test
    void aScenarioNameIsAPlainFileName() throws IOException {
        Path sc = tmp.resolve("esc.json");
        Files.writeString(sc, "{\"name\": \"../../../../esc\", \"area\": {\"xMin\": 0, \"xMax\": 10, \"yMin\": 0, "
                + "\"yMax\": 10}}");
        for (String cmd : List.of("run", "explore")) {
            CliHarness.Result r = CliHarness.run(cmd, sc.toString(), "--transitions", "100");
            assertEquals(2, r.status(), r.err());
            assertTrue(r.err().contains(sc + ": name '../../../../esc' must be a plain file name"), r.err());
        }
        assertFalse(Files.exists(Path.of("output", "..", "..", "..", "..", "esc")));
    }

    /** Items 3 and 4: a rerun without --refine removes the refined model and figures; each run's files match its manifest. */
    @Test
    void aRerunLeavesOnlyItsOwnFilesAndTheyMatchItsManifest() throws IOException {
        Path d = tmp.resolve("rerun");
        CliHarness.Result r = run(d, "--refine", "reward-size");
        assertEquals(0, r.status(), r.err());
        assertTrue(Files.exists(d.resolve(RunLayout.REFINED_MODEL)) && Files.exists(d.resolve(RunLayout.POLICY_REFINED_PNG)));
        RunRecord first = RunStatus.readRecord(d.resolve(RunLayout.RECORD));
        r = run(d, "--seed", "2");
        assertEquals(0, r.status(), r.err());
        for (String gone : List.of(RunLayout.REFINED_MODEL, RunLayout.POLICY_REFINED_PNG, RunLayout.VALUES_REFINED_PNG,
                RunLayout.PARTITION_REFINED_PNG)) {
            assertFalse(Files.exists(d.resolve(gone)), gone);
        }
        RunStatus.Status st = RunStatus.status(d);
        assertEquals(RunStatus.State.COMPLETE, st.state(), st.detail());
        RunRecord second = st.record();
        assertEquals(2L, second.seed());
        Set<String> listed = second.files().stream().map(RunRecord.FileEntry::name).collect(Collectors.toSet());
        Set<String> present = names(d);
        present.remove(RunLayout.RECORD);
        assertTrue(present.remove(RunLayout.LOCK), "the lock file stays");
        assertEquals(present, listed, "every file in the folder is the second run's and listed");
        assertTrue(!first.runId().equals(second.runId()));
        assertTrue(second.results().models().containsKey("grid") && !second.results().models().containsKey("refined"));
    }

    /** Item 3: after a run that did not finish, the next run clears its files and temporaries (no --force). */
    @Test
    void theRunAfterAnUnfinishedOneRepairsTheFolder() throws IOException {
        Path d = tmp.resolve("unfinished");
        Files.createDirectories(d);
        RunStatus.InProgress killed = new RunStatus.InProgress(RunStatus.InProgress.FORMAT, "run", "9-9-9", 99999,
                "2026-01-01T00:00:00Z", List.of("exploration.arff", "model.json", "report.md"));
        Files.writeString(d.resolve(RunLayout.IN_PROGRESS), RunStatus.json(killed));
        Files.writeString(d.resolve("model.json"), "half");
        Files.write(d.resolve(".exploration.arff.4242.tmp"), new byte[1 << 20]);
        CliHarness.Result r = run(d);
        assertEquals(0, r.status(), r.err());
        assertFalse(Files.exists(d.resolve(".exploration.arff.4242.tmp")));
        assertEquals(RunStatus.State.COMPLETE, RunStatus.status(d).state());
    }

    /**
     * Item 3 for explore, issue 13's rule that a file is qualmdp's only when qualmdp can prove it: a
     * file named like a temporary of the output (a killed explore's, or a user's that happens to be
     * named so) is kept byte-identical, and one warning line names it; a name alone proves nothing.
     */
    @Test
    void exploreKeepsAFileNamedLikeItsTemporaryAndWarnsOfIt() throws IOException {
        Path d = Files.createDirectories(tmp.resolve("explore-tmp"));
        byte[] mine = "@relation my-own-notes\n% a user's file that happens to have this name\n"
                .getBytes(StandardCharsets.UTF_8);
        Path lookAlike = d.resolve(".x.arff.123.tmp");
        Files.write(lookAlike, mine);
        Files.writeString(d.resolve(".y.arff.123.tmp"), "another file's");
        CliHarness.Result r = CliHarness.run("explore", "one-goal", "--out", d.resolve("x.arff").toString(),
                "--transitions", "100");
        assertEquals(0, r.status(), r.err());
        assertEquals(Set.of(".x.arff.123.tmp", ".y.arff.123.tmp", "x.arff"), names(d));
        assertArrayEquals(mine, Files.readAllBytes(lookAlike), "the user's file is byte-identical");
        List<String> warnings = r.err().lines().filter(l -> l.contains("warning")).toList();
        assertEquals(List.of("qualmdp: warning: " + lookAlike.toAbsolutePath()
                + ": a temporary a killed run may have left; delete it if it is not yours"), warnings, r.err());
        CliHarness.Result again = CliHarness.run("explore", "one-goal", "--out", d.resolve("x.arff").toString(),
                "--transitions", "100", "--force");
        assertEquals(0, again.status(), again.err());
        assertArrayEquals(mine, Files.readAllBytes(lookAlike), "--force keeps it too");
        assertTrue(again.err().contains(lookAlike.toAbsolutePath() + ": a temporary a killed run may have left"),
                again.err());
    }

    /** Item 5: evaluate on a model of another scenario never touches that run's oracle.bin; a damaged one is recomputed. */
    @Test
    void evaluateNeverReplacesAnotherRunsCacheAndADamagedCacheIsRecomputed() throws IOException {
        Path d = tmp.resolve("cache");
        assertEquals(0, run(d).status());
        byte[] before = Files.readAllBytes(d.resolve(RunLayout.ORACLE));
        CliHarness.Result r = CliHarness.run("evaluate", "--model", d.resolve("model.json").toString(), 
                "mixed", "--eval-episodes", "50", "--oracle-cell", "0.25", "--oracle-samples", "8");
        assertEquals(0, r.status(), r.err());
        assertArrayEquals(before, Files.readAllBytes(d.resolve(RunLayout.ORACLE)));
        assertEquals(RunStatus.State.COMPLETE, RunStatus.status(d).state());
        // the same scenario and settings read the cache (and leave it too)
        r = CliHarness.run("evaluate", "--model", d.resolve("model.json").toString(),  "one-goal",
                "--eval-episodes", "50", "--oracle-cell", "0.25", "--oracle-samples", "8");
        assertEquals(0, r.status(), r.err());
        assertArrayEquals(before, Files.readAllBytes(d.resolve(RunLayout.ORACLE)));
        // zeroed actions: the rerun notices and recomputes; scores are numbers again
        byte[] bad = before.clone();
        Arrays.fill(bad, 200, bad.length - 40, (byte) 0);
        Files.write(d.resolve(RunLayout.ORACLE), bad);
        assertEquals(RunStatus.State.MODIFIED, RunStatus.status(d).state());
        r = run(d);
        assertEquals(0, r.status(), r.err());
        assertArrayEquals(before, Files.readAllBytes(d.resolve(RunLayout.ORACLE)));
        assertFalse(r.out().contains("NaN"), r.out());
    }

    /** Item 6: a second run into a folder that another holds is refused, naming the first. */
    @Test
    void aSecondRunIntoAHeldFolderIsRefused() throws IOException {
        Path d = Files.createDirectories(tmp.resolve("held"));
        try (FolderLock held = FolderLock.acquire(d, "run")) {
            CliHarness.Result r = run(d);
            assertEquals(2, r.status(), r.err());
            assertTrue(r.err().contains("another qualmdp run is writing into this folder")
                    && r.err().contains("pid " + ProcessHandle.current().pid()), r.err());
        }
        assertEquals(Set.of(RunLayout.LOCK), names(d), "the refused run wrote nothing (the lock file is the test's)");
    }

    /** Item 15: a failed learn leaves no folder it created; explore into a file's child names the file. */
    @Test
    void aFailedLearnLeavesNoFolderAndAParentThatIsAFileIsTheReason() throws IOException {
        Path d = tmp.resolve("failed-learn/out");
        CliHarness.Result r = CliHarness.run("learn", "--data", log.toString(), "--out", d.toString(), "--grid-cell",
                "0.0001");
        assertTrue(r.status() == 1 || r.status() == 2, r.err());
        assertEquals(1, r.err().lines().count(), r.err());
        assertFalse(Files.exists(d) || Files.exists(d.getParent()), "nothing created");
        Path file = Files.writeString(tmp.resolve("file"), "x");
        r = CliHarness.run("explore", "one-goal", "--out", file.resolve("x.arff").toString(), "--transitions", "10");
        assertEquals(2, r.status());
        assertTrue(r.err().contains("is a file, not a folder"), r.err());
        assertEquals("x", Files.readString(file));
    }

    /** Item 15: a dangling symlink at a target is a file that exists. */
    @Test
    void aDanglingSymlinkIsNotReplacedWithoutForce() throws IOException {
        Path link = tmp.resolve("dangling.arff");
        Files.createSymbolicLink(link, tmp.resolve("nowhere/target.arff"));
        CliHarness.Result r = CliHarness.run("explore", "one-goal", "--out", link.toString(), "--transitions", "10");
        assertEquals(2, r.status());
        assertTrue(r.err().contains("symbolic link"), r.err());
        assertTrue(Files.isSymbolicLink(link));
        assertFalse(Files.exists(tmp.resolve("nowhere")));
    }

    /** Item 8: absurd sizes are refused at once with one line, before any exploration. */
    @Test
    void absurdGridsAndOraclesAreRefusedUpFront() throws IOException {
        Path sc = tmp.resolve("huge.json");
        Files.writeString(sc, "{\"name\": \"huge\", \"area\": {\"xMin\": 0, \"xMax\": 1000000, \"yMin\": 0, "
                + "\"yMax\": 1000000}}");
        CliHarness.Result r = CliHarness.run("run", sc.toString(), "--out", tmp.resolve("huge").toString());
        assertEquals(2, r.status(), r.err());
        assertTrue(r.err().contains("4.00e+14 cells") && r.err().contains("--oracle-cell"), r.err());
        assertEquals(1, r.err().lines().count(), r.err());
        r = CliHarness.run("run", sc.toString(), "--out", tmp.resolve("huge").toString(), "--oracle-cell", "10000");
        assertEquals(2, r.status(), r.err());
        assertTrue(r.err().contains("--grid-cell"), r.err());
        // refused before any work: one line and no stage's progress line, and no folder made
        assertEquals(1, r.err().lines().count(), r.err());
        assertFalse(Files.exists(tmp.resolve("huge")));
        r = CliHarness.run("run", "one-goal", "--out", tmp.resolve("fine").toString(), "--oracle-cell", "0.0005");
        assertEquals(1, r.status(), r.err());
        assertTrue(r.err().startsWith("qualmdp: oracle grid of 400000000 cells") && r.err().contains("-Xmx"), r.err());
        assertEquals(1, r.err().lines().count(), r.err());
    }
    /** An input in the output folder: learn and abstract refuse to delete their log; run reruns its own scenario. */
    @Test
    void aCommandNeverDeletesItsInputAndARunRerunsTheScenarioOfItsFolder() throws IOException {
        Path d = tmp.resolve("input-inside");
        assertEquals(0, run(d).status());
        Path data = d.resolve(RunLayout.EXPLORATION);
        byte[] before = Files.readAllBytes(data);
        for (String cmd : List.of("learn", "abstract")) {
            CliHarness.Result r = CliHarness.run(cmd, "--data", data.toString(), "--out", d.toString());
            assertEquals(2, r.status(), cmd + ": " + r.err());
            assertTrue(r.err().contains(data + ": is a file of the output folder"), r.err());
            assertArrayEquals(before, Files.readAllBytes(data), cmd + " keeps its log");
            assertEquals(RunStatus.State.COMPLETE, RunStatus.status(d).state(), cmd + " left the run as it was");
        }
        Path scenario = d.resolve(RunLayout.SCENARIO);
        byte[] text = Files.readAllBytes(scenario);
        List<String> a = new ArrayList<>(List.of("run", scenario.toString(), "--out=" + d));
        a.addAll(Arrays.asList(FAST));
        CliHarness.Result r = CliHarness.run(a.toArray(String[]::new));
        assertEquals(0, r.status(), r.err());
        assertArrayEquals(text, Files.readAllBytes(scenario));
        assertEquals(RunStatus.State.COMPLETE, RunStatus.status(d).state());
    }
}
