package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.files.Hashes;
import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.files.RunLayout;
import io.github.qualmdp.files.RunRecord;
import io.github.qualmdp.files.RunStatus;
import io.github.qualmdp.learn.ModelJson;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.TimeUnit;
import java.util.stream.Collectors;
import java.util.stream.Stream;

import com.fasterxml.jackson.databind.JsonNode;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Kills {@code run}, {@code run --refine}, {@code explore} and {@code learn} (SIGKILL, in a child
 * JVM) at {@value #KILLS} moments spread over their run time, each time into the folder the
 * previous one left, alternating two inputs. After every kill the folder is whole (its record's
 * manifest matches every file, and nothing else is there but the temporary of a marker the killed
 * run had not yet moved into place) or marked incomplete (and then holds
 * nothing but the killed run's files: no two runs mixed); the next run, without {@code --force},
 * repairs it; a last run that is not killed leaves a whole folder.
 */
class KillTest {
    static final int KILLS = 20;
    static final List<String> JVM = List.of("-Xmx512m");
    static final String[] FAST = {"--transitions", "1500", "--eval-episodes", "60", "--repeat", "1", "--oracle-cell",
        "0.5", "--oracle-samples", "4"};

    @TempDir
    static Path tmp;
    static Path[] logs = new Path[2];

    @BeforeAll
    static void logs() {
        for (int i = 0; i < 2; i++) {
            logs[i] = OneGoalLog.explore(tmp.resolve("log" + (i + 1) + ".arff"), 1500, "--seed", String.valueOf(i + 1));
        }
    }

    /** The command line of the k-th run into {@code dir} (k even: input 1, odd: input 2). */
    interface Command {
        String[] args(Path dir, int k);
    }

    static String[] run(Path dir, int k, String... extra) {
        List<String> a = new ArrayList<>(List.of("run", "one-goal", "--out", dir.toString(), "--seed",
                String.valueOf(k % 2 + 1)));
        a.addAll(List.of(FAST));
        a.addAll(List.of(extra));
        return a.toArray(String[]::new);
    }

    @Test
    void runKilledAtAnyMomentNeverMixesTwoRuns() throws Exception {
        killRuns(tmp.resolve("run"), (d, k) -> run(d, k));
    }

    @Test
    void runRefineKilledAtAnyMomentNeverMixesTwoRuns() throws Exception {
        // the odd runs refine, the even ones do not: refined files must come and go with their run
        killRuns(tmp.resolve("refine"), (d, k) -> k % 2 == 1 ? run(d, k, "--refine", "reward-size") : run(d, k));
    }

    @Test
    void learnKilledAtAnyMomentNeverMixesTwoRuns() throws Exception {
        killRuns(tmp.resolve("learn"), (d, k) -> new String[] {"learn", "--data", logs[k % 2].toString(), "--out",
            d.toString(), "--seed", String.valueOf(k % 2 + 1)});
    }

    @Test
    void exploreKilledAtAnyMomentLeavesTheWholeFileOrNone() throws Exception {
        Path d = Files.createDirectories(tmp.resolve("explore"));
        Path target = d.resolve("x.arff");
        String[] digests = new String[2];
        long total = 0;
        for (int k = 0; k < 2; k++) {
            long t0 = System.nanoTime();
            ChildJvm.Result r = ChildJvm.run(tmp.resolve("explore.log"), 120, JVM, explore(target, k));
            total += System.nanoTime() - t0;
            assertEquals(0, r.status(), r.output());
            digests[k] = Hashes.sha256(target);
        }
        long span = total / 2;
        for (int i = 0; i < KILLS; i++) {
            kill(ChildJvm.start(tmp.resolve("explore.log"), JVM, explore(target, i)), moment(span, i));
            if (Files.exists(target)) {
                String h = Hashes.sha256(target);
                assertTrue(h.equals(digests[0]) || h.equals(digests[1]), "kill " + i + ": a half-written " + target);
            }
            for (String n : names(d)) {
                assertTrue(n.equals("x.arff") || n.equals(RunLayout.LOCK) || OutputFiles.isTemporaryOf(n, "x.arff"),
                        "kill " + i + ": " + n);
            }
        }
        Set<String> killedTemporaries = new java.util.TreeSet<>(names(d));
        killedTemporaries.removeIf(n -> !OutputFiles.isTemporaryOf(n, "x.arff"));
        ChildJvm.Result r = ChildJvm.run(tmp.resolve("explore.log"), 120, JVM, explore(target, 0));
        assertEquals(0, r.status(), r.output());
        assertEquals(digests[0], Hashes.sha256(target));
        // a name alone does not prove a temporary a killed explore's rather than a user's: kept, and named
        Set<String> after = new java.util.TreeSet<>(names(d));
        Set<String> expected = new java.util.TreeSet<>(killedTemporaries);
        expected.add("x.arff");
        assertEquals(expected, after, "the next explore keeps the killed writes' temporaries and adds none");
        for (String n : killedTemporaries) {
            assertTrue(r.output().contains(d.resolve(n).toAbsolutePath().toString()), n + " is named: " + r.output());
        }
        if (!killedTemporaries.isEmpty()) {
            assertTrue(r.output().contains("a killed run may have left"), r.output());
        }
    }

    static String[] explore(Path target, int k) {
        return new String[] {"explore", "one-goal", "--out", target.toString(), "--transitions", "60000", "--seed",
            String.valueOf(k % 2 + 1), "--force"};
    }

    /** Item 6: a second run while the first one writes is refused at once, naming the first's pid. */
    @Test
    void aSecondRunWhileTheFirstWritesIsRefusedNamingIt() throws Exception {
        Path d = tmp.resolve("busy");
        Process first = ChildJvm.start(tmp.resolve("busy.log"), JVM, run(d, 0));
        try {
            long deadline = System.nanoTime() + 120_000_000_000L;
            while (!Files.exists(d.resolve(RunLayout.IN_PROGRESS)) && first.isAlive() && System.nanoTime() < deadline) {
                Thread.sleep(20);
            }
            assertTrue(first.isAlive(), "the first run is still writing");
            CliHarness.Result r = CliHarness.run(run(d, 1));
            assertEquals(2, r.status(), r.err());
            assertTrue(r.err().contains("another qualmdp run is writing into this folder")
                    && r.err().contains("qualmdp run (pid " + first.pid() + ", started "), r.err());
        } finally {
            assertTrue(first.waitFor(300, TimeUnit.SECONDS));
        }
        assertEquals(0, first.exitValue(), Files.readString(tmp.resolve("busy.log")));
        checkWhole(d, "the first run, undisturbed");
        assertEquals(1L, RunStatus.status(d).record().seed());
    }

    /** The i-th of {@value #KILLS} moments spread over {@code span} nanoseconds. */
    static long moment(long span, int i) {
        return (long) (span * (0.1 + 0.9 * i / (KILLS - 1)));
    }

    static void kill(Process p, long afterNanos) throws InterruptedException {
        p.waitFor(afterNanos, TimeUnit.NANOSECONDS);
        p.destroyForcibly();
        assertTrue(p.waitFor(30, TimeUnit.SECONDS));
    }

    void killRuns(Path d, Command c) throws Exception {
        Path log = tmp.resolve(d.getFileName() + ".log");
        long t0 = System.nanoTime();
        ChildJvm.Result r = ChildJvm.run(log, 300, JVM, c.args(d, 0));
        long span = System.nanoTime() - t0;
        assertEquals(0, r.status(), r.output());
        checkWhole(d, "first run");
        int complete = 0;
        int incomplete = 0;
        for (int i = 0; i < KILLS; i++) {
            int k = i + 1;
            kill(ChildJvm.start(log, JVM, c.args(d, k)), moment(span, i));
            RunStatus.Status st = RunStatus.status(d);
            String at = "kill " + i + " (" + st.detail() + ")";
            if (st.state() == RunStatus.State.COMPLETE) {
                complete++;
                checkWholeAfterKill(d, at);
            } else {
                assertEquals(RunStatus.State.INCOMPLETE, st.state(), at);
                incomplete++;
                checkIncomplete(d, st, at);
            }
        }
        r = ChildJvm.run(log, 300, JVM, c.args(d, 0));
        assertEquals(0, r.status(), r.output());
        checkWhole(d, "last run");
        assertTrue(incomplete > 0, "some kills landed while the run was writing: " + complete + " whole, "
                + incomplete + " incomplete");
    }

    /** A finished run: every file listed with its digest, nothing else; the models' provenance is the record's. */
    static void checkWhole(Path d, String at) throws IOException {
        checkWhole(d, at, names(d));
    }

    /**
     * A folder that reads as finished right after a kill: whole, as {@link #checkWhole}, but for the
     * temporary of the killed run's marker when the kill fell between its creation and its move (the
     * marker comes before any deletion, so nothing else of the earlier run changed); its content must
     * be the start of a qualmdp marker. The next run removes it: the last run's check is strict.
     */
    static void checkWholeAfterKill(Path d, String at) throws IOException {
        Set<String> present = names(d);
        String head = RunStatus.json(new RunStatus.InProgress(RunStatus.InProgress.FORMAT, "run", "", 0, "",
                List.of()));
        head = head.substring(0, head.indexOf(RunStatus.InProgress.FORMAT) + RunStatus.InProgress.FORMAT.length());
        for (java.util.Iterator<String> it = present.iterator(); it.hasNext(); ) {
            String n = it.next();
            if (OutputFiles.isTemporaryOf(n, RunLayout.IN_PROGRESS)) {
                String text = Files.readString(d.resolve(n));
                String common = text.substring(0, Math.min(text.length(), head.length()));
                assertTrue(head.startsWith(common), at + ": " + n + " does not hold a qualmdp marker: " + text);
                it.remove();
            }
        }
        checkWhole(d, at, present);
    }

    private static void checkWhole(Path d, String at, Set<String> present) throws IOException {
        RunStatus.Status st = RunStatus.status(d);
        assertEquals(RunStatus.State.COMPLETE, st.state(), at + ": " + st.detail());
        Set<String> listed = st.record().files().stream().map(RunRecord.FileEntry::name)
                .collect(Collectors.toCollection(TreeSet::new));
        present.remove(RunLayout.RECORD);
        present.remove(RunLayout.LOCK); // a lock file a killed run left is stale, and nobody's data
        assertEquals(listed, present, at + ": files outside the manifest");
        for (String m : List.of(RunLayout.MODEL, RunLayout.GRID_MODEL, RunLayout.REFINED_MODEL)) {
            if (listed.contains(m)) {
                assertEquals(st.record().seed(), seed(d.resolve(m)), at + ": " + m + " is another run's");
            }
        }
    }

    /**
     * An unfinished run: only files its marker names; any model among them is the killed run's
     * (the earlier run's files went before it wrote one); a record still there matches its files.
     */
    static void checkIncomplete(Path d, RunStatus.Status st, String at) throws IOException {
        RunStatus.InProgress m = st.marker();
        assertNotNull(m, at);
        Set<String> present = names(d);
        for (String n : present) {
            boolean ours = n.equals(RunLayout.IN_PROGRESS) || n.equals(RunLayout.LOCK) || m.files().contains(n)
                    || m.files().stream().anyMatch(f -> OutputFiles.isTemporaryOf(n, f))
                    || OutputFiles.isTemporaryOf(n, RunLayout.IN_PROGRESS);
            assertTrue(ours, at + ": " + n + " is not the killed run's");
        }
        RunRecord old = st.record();
        if (old != null) {
            // killed between its marker and the old record's removal, or between its record and the marker's
            for (RunRecord.FileEntry f : old.files()) {
                Path p = d.resolve(f.name());
                assertTrue(Files.exists(p) && Hashes.sha256(p).equals(f.sha256()), at + ": " + f.name());
            }
            return;
        }
        Map<String, Long> seeds = new java.util.TreeMap<>();
        for (String model : List.of(RunLayout.MODEL, RunLayout.GRID_MODEL, RunLayout.REFINED_MODEL)) {
            if (present.contains(model)) {
                seeds.put(model, seed(d.resolve(model)));
            }
        }
        assertTrue(seeds.values().stream().distinct().count() <= 1, at + ": models of two runs " + seeds);
        Path arff = d.resolve(RunLayout.EXPLORATION);
        for (String model : seeds.keySet()) {
            if (Files.exists(arff)) {
                assertEquals(Hashes.sha256(arff), ModelJson.readTree(d.resolve(model)).path("provenance").path("data")
                        .path("sha256").asText(), at + ": " + model + " was not learned from this exploration.arff");
            }
        }
    }

    static Long seed(Path model) {
        JsonNode s = ModelJson.readTree(model).path("provenance").path("seed");
        return s.isNumber() ? s.asLong() : null;
    }

    static Set<String> names(Path dir) throws IOException {
        try (Stream<Path> s = Files.list(dir)) {
            return s.map(p -> p.getFileName().toString()).collect(Collectors.toCollection(TreeSet::new));
        }
    }
}
