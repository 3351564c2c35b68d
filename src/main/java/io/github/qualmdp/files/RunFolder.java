package io.github.qualmdp.files;

import io.github.qualmdp.files.RunStatus.InProgress;
import io.github.qualmdp.files.RunStatus.State;
import static io.github.qualmdp.files.RunStatus.isOwnTemporary;
import static io.github.qualmdp.files.RunStatus.json;
import static io.github.qualmdp.files.RunStatus.list;
import static io.github.qualmdp.files.RunStatus.reserved;

import static io.github.qualmdp.files.RunLayout.COMPARE_RECORD;
import static io.github.qualmdp.files.RunLayout.IN_PROGRESS;
import static io.github.qualmdp.files.RunLayout.LOCK;
import static io.github.qualmdp.files.RunLayout.ORACLE;
import static io.github.qualmdp.files.RunLayout.RECORD;
import static io.github.qualmdp.files.RunLayout.RECORDS;
import static io.github.qualmdp.files.RunLayout.isCache;
import static io.github.qualmdp.files.RunLayout.isOutputName;
import static io.github.qualmdp.files.RunLayout.isPlainName;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayList;
import java.util.Collection;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.atomic.AtomicLong;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.ObjectMapper;

/**
 * Writing the output folder of a command that writes several files ({@code run}, {@code learn},
 * {@code abstract}, {@code compare}), by the rules that keep a user's files safe.
 *
 * <ul>
 * <li>A run {@linkplain #open opens} the folder: takes its {@linkplain FolderLock lock}, writes the
 * in-progress marker {@value #IN_PROGRESS} (run id, pid, start time and every file the run may
 * leave, its record included), then deletes the files of the earlier run (those its record's
 * manifest lists with a matching digest, or its marker names among the {@linkplain #isOutputName
 * names qualmdp writes}) and the hidden temporaries that are
 * provably qualmdp's, and nothing else. A temporary ({@code .<name>.<digits>.tmp}) is qualmdp's
 * when the folder's qualmdp marker names {@code <name>} (a write outlives its temporary only when
 * killed, and a run writes nothing before its marker is in place), or when it is the marker's or a
 * record's and its content begins as one, through the format tag (in a folder that is qualmdp's:
 * is the start of that, possibly empty); a file merely named like a temporary stays, under
 * {@code force} too.
 * Verified caches ({@value #ORACLE}) are kept for the run to check and reuse.
 * The marker is written before anything is deleted, so a run killed before its marker is in place
 * has changed nothing but may leave the marker's temporary ({@code ..qualmdp-in-progress.json.<digits>.tmp})
 * beside a folder that still reads as the earlier run's, or alone in a folder the run created
 * (which then reads as {@linkplain State#INCOMPLETE incomplete}): the next run removes it.</li>
 * <li>It {@linkplain Session#commit commits} last: deletes what the earlier run left that this one
 * did not write, writes its {@link RunRecord} with the manifest of its files, removes the marker.
 * A killed run leaves the marker: the folder says it is incomplete, and the next run clears it.</li>
 * <li>A folder is qualmdp's when it holds a record that parses as a {@link RunRecord} (or a marker
 * of one). Any other non-empty folder needs {@code force}; so does a file the run would overwrite
 * that no record or marker names, or that changed since its record was written. {@code force}
 * never deletes such a file.</li>
 * </ul>
 *
 * <p>The names are {@link RunLayout}'s; the record, the marker and the state of a folder are
 * {@link RunStatus}'s, what an earlier run left {@link EarlierRun}'s, the rewriting of a finished
 * run {@link RunAmendment}'s; this class holds the session and the retry of unclosed sessions.
 */
public final class RunFolder {
    private static final AtomicLong RUNS = new AtomicLong();
    private static final ObjectMapper MAPPER = Json.MAPPER;

    private RunFolder() {
    }

    /**
     * Opens {@code dir} for {@code command}, which will write the files {@code planned} (a superset
     * of what it writes is fine) and last its record {@code recordName} ({@link #RECORD} or
     * {@link #COMPARE_RECORD}); creates the folder when missing. Checks everything before any work:
     * the folder can be written, no other run holds it, and no file of the user's would be
     * overwritten (unless {@code force}); then marks it in progress and clears the earlier run.
     *
     * @throws InvalidInputException naming the folder or file and what to do
     */
    public static Session open(Path dir, String command, String recordName, Collection<String> planned,
                               boolean force) {
        return open(dir, command, recordName, planned, force, List.of());
    }

    /**
     * As {@link #open(Path, String, String, Collection, boolean)}, for a command that reads
     * {@code inputs}: refuses one that is a file of the folder this run deletes or overwrites (a
     * file of the earlier run, a planned file or the record), whatever {@code force}, before
     * anything is deleted.
     *
     * @throws InvalidInputException naming the input and the folder
     */
    public static Session open(Path dir, String command, String recordName, Collection<String> planned,
                               boolean force, Collection<Path> inputs) {
        if (!RECORDS.contains(recordName)) {
            throw new IllegalArgumentException("not a record name: " + recordName);
        }
        Set<String> plan = new LinkedHashSet<>();
        for (String p : planned) {
            if (!isPlainName(p) || reserved(p)) {
                throw new IllegalArgumentException("not a file of a run: " + p);
            }
            plan.add(p);
        }
        if (Files.exists(dir) && !Files.isDirectory(dir)) {
            throw new InvalidInputException(dir + ": is a file, expected a folder");
        }
        OutputFiles.checkFolder(dir);
        boolean created = false;
        if (!Files.isDirectory(dir)) {
            try {
                Files.createDirectories(dir);
                created = true;
            } catch (IOException e) {
                throw new InvalidInputException(dir + ": cannot create the folder: " + OutputFiles.reason(e), e);
            }
        }
        FolderLock lock;
        try {
            lock = FolderLock.acquire(dir, command);
        } catch (RuntimeException e) {
            removeIfEmpty(dir, created);
            throw e;
        }
        try {
            return new Session(dir, command, recordName, plan, force, created, lock, inputs);
        } catch (RuntimeException | Error e) {
            lock.closeAndRemoveIfCreated();
            removeIfEmpty(dir, created);
            throw e;
        }
    }

    private static void removeIfEmpty(Path dir, boolean created) {
        if (created) {
            try {
                if (list(dir).equals(List.of(LOCK))) {
                    Files.deleteIfExists(dir.resolve(LOCK));
                }
                Files.deleteIfExists(dir);
            } catch (IOException e) {
                // not empty or not ours to remove: leave it
            }
        }
    }

    /** One run writing into its folder: see {@link RunFolder}. Not thread-safe. */
    public static final class Session implements AutoCloseable {
        private final Path dir;
        private final String command;
        private final String recordName;
        private final Set<String> planned;
        private final Set<String> old;
        private final Set<String> claimed = new LinkedHashSet<>();
        private final boolean created;
        private final FolderLock lock;
        private final InProgress marker;
        private boolean committed;
        private boolean closed;

        private Session(Path dir, String command, String recordName, Set<String> planned, boolean force,
                        boolean created, FolderLock lock, Collection<Path> inputs) {
            this.dir = dir;
            this.command = command;
            this.recordName = recordName;
            this.planned = planned;
            this.created = created;
            this.lock = lock;
            List<String> entries = list(dir);
            entries.remove(LOCK);
            EarlierRun sv = EarlierRun.of(dir, entries);
            Set<String> ours = sv.ours();
            checkInputs(inputs, ours);
            Set<String> writes = new TreeSet<>(planned);
            writes.add(recordName);
            for (String n : writes) {
                if (Files.isDirectory(dir.resolve(n), LinkOption.NOFOLLOW_LINKS)) {
                    // found now, not when the run has cleared the earlier one and comes to write it
                    throw new InvalidInputException(dir.resolve(n) + ": is a folder, expected a file (this " + command
                            + " writes one of that name); move it away or choose another --out");
                }
            }
            List<String> strays = new ArrayList<>();
            List<String> others = new ArrayList<>();
            for (String e : entries) {
                if (isOwnTemporary(dir, e, sv.listed(), sv.qualmdps())) {
                    strays.add(e);
                } else if (!ours.contains(e) && (sv.foreignMarker() || !e.equals(IN_PROGRESS))) {
                    others.add(e);
                }
            }
            Set<String> conflicts = conflicts(sv, others, force);
            this.old = ours;
            this.marker = new InProgress(InProgress.FORMAT, command, runId(), ProcessHandle.current().pid(),
                    Instant.now().toString(), List.copyOf(leaves(conflicts, ours)));
            writeJson(dir.resolve(IN_PROGRESS), marker);
            clearEarlier(ours, strays);
        }

        /**
         * The files this run may leave: those it plans that are not a user's, the earlier run's, and
         * its record unless that is a user's.
         */
        private Set<String> leaves(Set<String> conflicts, Set<String> ours) {
            Set<String> leaves = new TreeSet<>(planned);
            leaves.removeAll(conflicts);
            leaves.addAll(ours);
            if (!conflicts.contains(recordName)) {
                // written last: a kill while it is written, or before the marker goes, leaves it
                leaves.add(recordName);
            }
            leaves.remove(IN_PROGRESS);
            return leaves;
        }

        /**
         * Refuses a folder that is not qualmdp's and not empty, and a file this run would overwrite
         * that is not qualmdp's (of {@code others}), unless {@code force}; returns those files.
         */
        private Set<String> conflicts(EarlierRun sv, List<String> others, boolean force) {
            if (!sv.qualmdps() && !others.isEmpty() && !force) {
                throw new InvalidInputException(dir + ": folder is not empty and holds no qualmdp record ("
                        + (sv.foreignRecord() == null ? "no " + RECORD : sv.foreignRecord() + " is not one")
                        + "); pass --force to write into it anyway (files qualmdp did not write are never deleted)");
            }
            Set<String> conflicts = new TreeSet<>(planned);
            conflicts.add(recordName);
            conflicts.add(IN_PROGRESS);
            conflicts.retainAll(others);
            if (!conflicts.isEmpty() && !force) {
                String f = conflicts.iterator().next();
                String why = sv.changed().getOrDefault(f, "not written by qualmdp (no record or marker here names it)");
                throw new InvalidInputException(dir.resolve(f) + ": " + why + "; pass --force to overwrite it");
            }
            return conflicts;
        }

        /** Deletes the earlier run's files (its verified caches aside) and the temporaries it provably left. */
        private void clearEarlier(Set<String> ours, List<String> strays) {
            try {
                for (String n : RECORDS) {
                    if (ours.contains(n)) {
                        Files.deleteIfExists(dir.resolve(n));
                    }
                }
                for (String n : ours) {
                    if (!isCache(n) && !n.equals(IN_PROGRESS)) {
                        Files.deleteIfExists(dir.resolve(n));
                    }
                }
                for (String n : strays) {
                    OutputFiles.deleteIfStale(dir.resolve(n));
                }
            } catch (IOException e) {
                throw new UncheckedIOException("cannot clear the earlier run in " + dir + ": "
                        + OutputFiles.reason(e), e);
            }
        }

        /** Refuses an input that is a file of this folder that the run deletes ({@code ours}) or writes. */
        private void checkInputs(Collection<Path> inputs, Set<String> ours) {
            for (Path in : inputs) {
                Path real;
                try {
                    real = in.toRealPath();
                    if (!real.getParent().equals(dir.toRealPath())) {
                        continue;
                    }
                } catch (IOException e) {
                    continue; // no such input: its reader says so
                }
                String n = real.getFileName().toString();
                if (ours.contains(n) || planned.contains(n) || n.equals(recordName)) {
                    throw new InvalidInputException(in + ": is a file of the output folder " + dir + ", which this "
                            + command + " replaces; copy it out of the folder or choose another --out");
                }
            }
        }

        private static String runId() {
            return ProcessHandle.current().pid() + "-" + System.currentTimeMillis() + "-" + RUNS.incrementAndGet();
        }

        /** The folder. */
        public Path dir() {
            return dir;
        }

        /** This run's marker. */
        public InProgress marker() {
            return marker;
        }

        /**
         * The path of the run's file {@code name}, which becomes part of the run (listed in the
         * manifest if it exists at commit).
         *
         * @throws IllegalStateException when {@code name} was not planned at {@link #open}
         */
        public Path file(String name) {
            if (!planned.contains(name)) {
                throw new IllegalStateException(name + " is not a planned file of this " + command);
            }
            claimed.add(name);
            return dir.resolve(name);
        }

        /** Claims files written into the folder by a writer that names them itself (see {@link #file}). */
        public void wrote(Collection<Path> files) {
            for (Path p : files) {
                if (!Objects.equals(p.toAbsolutePath().getParent(), dir.toAbsolutePath())) {
                    throw new IllegalStateException(p + " is not in " + dir);
                }
                file(p.getFileName().toString());
            }
        }

        /**
         * Finishes the run: deletes the earlier run's leftovers that this one did not write, writes
         * {@code record} completed with this run's id, times and manifest as the folder's record,
         * and removes the in-progress marker.
         *
         * @return the record written
         */
        public RunRecord commit(RunRecord record) {
            List<RunRecord.FileEntry> manifest = new ArrayList<>();
            for (String n : new TreeSet<>(claimed)) {
                Path p = dir.resolve(n);
                if (Files.isRegularFile(p, LinkOption.NOFOLLOW_LINKS)) {
                    try {
                        manifest.add(new RunRecord.FileEntry(n, Files.size(p), Hashes.sha256(p)));
                    } catch (IOException e) {
                        throw new UncheckedIOException("cannot read " + p + ": " + OutputFiles.reason(e), e);
                    }
                }
            }
            try {
                for (String n : old) {
                    if (!claimed.contains(n) && !n.equals(IN_PROGRESS)) {
                        Files.deleteIfExists(dir.resolve(n));
                    }
                }
            } catch (IOException e) {
                throw new UncheckedIOException("cannot clear the earlier run in " + dir + ": "
                        + OutputFiles.reason(e), e);
            }
            RunRecord done = record.completed(marker.runId(), marker.started(), Instant.now().toString(), manifest);
            writeJson(dir.resolve(recordName), done);
            try {
                Files.deleteIfExists(dir.resolve(IN_PROGRESS));
            } catch (IOException e) {
                throw new UncheckedIOException("cannot remove " + dir.resolve(IN_PROGRESS) + ": "
                        + OutputFiles.reason(e), e);
            }
            committed = true;
            return done;
        }

        /**
         * Ends the session. A run that did not commit leaves its marker (the folder is incomplete)
         * unless none of its files is there: then the marker goes, and the folder too when the
         * session created it and it is empty.
         */
        @Override
        public void close() {
            if (closed) {
                return;
            }
            try {
                end();
                closed = true;
            } catch (OutOfMemoryError e) {
                // the failed command still holds its memory: finish once it has let go (retryUnclosed)
                UNCLOSED.add(this);
                throw e;
            }
        }

        private void end() {
            try {
                if (!committed) {
                    boolean any = marker.files().stream().anyMatch(n -> Files.exists(dir.resolve(n),
                            LinkOption.NOFOLLOW_LINKS));
                    if (!any) {
                        Files.deleteIfExists(dir.resolve(IN_PROGRESS));
                    }
                }
            } catch (IOException e) {
                // the marker stays: the folder says it is incomplete
            } finally {
                lock.close();
                if (!committed) {
                    removeIfEmpty(dir, created);
                }
            }
        }
    }

    private static final java.util.Queue<Session> UNCLOSED = new java.util.concurrent.ConcurrentLinkedQueue<>();

    /**
     * Ends the sessions whose {@link Session#close} ran out of memory (while the failed command
     * still held its data); to be called once the command has returned.
     */
    public static void retryUnclosed() {
        for (Session s; (s = UNCLOSED.poll()) != null; ) {
            s.close();
        }
    }

    /**
     * Writes a record or marker; an undefined number (a NaN score, an infinite spread) is
     * {@code null}, as {@code --json} prints it, not the string {@code "NaN"} that strict JSON readers
     * take for text ({@link Json#STANDARD_OUTPUT}: finite numbers are written as by {@link Json#MAPPER}).
     */
    static void writeJson(Path file, Object value) {
        try {
            OutputFiles.writeString(file, true, Json.STANDARD_OUTPUT.writeValueAsString(value) + "\n");
        } catch (JsonProcessingException e) {
            throw new IllegalStateException(e);
        }
    }
}
