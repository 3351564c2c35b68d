package io.github.qualmdp.files;

import io.github.qualmdp.files.RunStatus.InProgress;
import io.github.qualmdp.files.RunStatus.State;
import io.github.qualmdp.files.RunStatus.Status;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayList;
import java.util.Collection;
import java.util.List;
import java.util.Objects;
import java.util.Set;
import java.util.TreeSet;

import static io.github.qualmdp.files.RunLayout.COMPARE_RECORD;
import static io.github.qualmdp.files.RunLayout.IN_PROGRESS;
import static io.github.qualmdp.files.RunLayout.RECORD;
import static io.github.qualmdp.files.RunStatus.readRecord;
import static io.github.qualmdp.files.RunStatus.status;

/**
 * Rewriting some files of a finished run in place ({@code qualmdp figures} redraws a folder's
 * figures), by the rules of {@link RunFolder}: under the folder's lock and an in-progress marker,
 * with the record's manifest brought up to date and nothing of the user's overwritten without
 * {@code force}.
 */
public final class RunAmendment {
    private RunAmendment() {
    }

    /**
     * Rewrites some files of a finished run in place ({@code qualmdp figures}): under the folder's
     * lock and its in-progress marker (a kill leaves the folder marked incomplete), {@code writer}
     * writes files whose names are among {@code names} and returns them; the files of {@code names}
     * that the record lists and the writer did not write are deleted; the record keeps everything
     * else and lists the new files with their digests.
     *
     * @param writes the names among {@code names} that the writer is to write: one that exists and
     *               that the record does not list (a user's) refuses the amendment unless {@code force}
     * @return the record written
     * @throws InvalidInputException when the folder is not a finished qualmdp run whose files match
     *         its record, or a file of {@code writes} is not the record's (unless {@code force}: then
     *         only a missing record refuses)
     */
    public static RunRecord amend(Path dir, String command, Collection<String> names, Collection<String> writes,
                                  boolean force, java.util.function.Supplier<List<Path>> writer) {
        Status st0 = status(dir);
        if (st0.state() != State.COMPLETE && !(force && st0.state() == State.MODIFIED)) {
            throw new InvalidInputException(st0.detail() + (st0.state() == State.MODIFIED
                    ? "; pass --force to redraw anyway" : ""));
        }
        try (FolderLock lock = FolderLock.acquire(dir, command)) {
            Status st = status(dir);
            if (st.state() != State.COMPLETE && !(force && st.state() == State.MODIFIED)) {
                throw new InvalidInputException(st.detail());
            }
            if (!force && Files.exists(dir.resolve(IN_PROGRESS), LinkOption.NOFOLLOW_LINKS)) {
                // status is COMPLETE or MODIFIED, so this file is no qualmdp marker
                throw new InvalidInputException(dir.resolve(IN_PROGRESS) + ": not a qualmdp in-progress marker"
                        + " (it does not parse as one); pass --force to overwrite it");
            }
            String recordName = Files.exists(dir.resolve(RECORD)) && readRecord(dir.resolve(RECORD)) != null ? RECORD
                    : COMPARE_RECORD;
            RunRecord r = st.record();
            if (!force) {
                // a file of a name to write that the record does not list is a user's (a figure that an
                // older version did not draw, say): the same rule as a run's
                Set<String> listed = new TreeSet<>();
                r.files().forEach(f -> listed.add(f.name()));
                for (String n : new TreeSet<>(writes)) {
                    if (!listed.contains(n) && Files.exists(dir.resolve(n), LinkOption.NOFOLLOW_LINKS)) {
                        throw new InvalidInputException(dir.resolve(n) + ": not written by qualmdp (" + recordName
                                + " does not list it); pass --force to overwrite it");
                    }
                }
            }
            Set<String> all = new TreeSet<>(names);
            r.files().forEach(f -> all.add(f.name()));
            all.add(recordName);
            InProgress marker = new InProgress(InProgress.FORMAT, command, r.runId(), ProcessHandle.current().pid(),
                    Instant.now().toString(), List.copyOf(all));
            RunFolder.writeJson(dir.resolve(IN_PROGRESS), marker);
            Set<String> written = new TreeSet<>();
            for (Path p : writer.get()) {
                String n = p.getFileName().toString();
                if (!names.contains(n) || !Objects.equals(p.toAbsolutePath().getParent(), dir.toAbsolutePath())) {
                    throw new IllegalStateException(p + " is not one of the files to rewrite in " + dir);
                }
                written.add(n);
            }
            List<RunRecord.FileEntry> manifest = new ArrayList<>();
            try {
                for (RunRecord.FileEntry f : r.files()) {
                    if (!names.contains(f.name())) {
                        manifest.add(f);
                    } else if (!written.contains(f.name())) {
                        Files.deleteIfExists(dir.resolve(f.name()));
                    }
                }
                for (String n : written) {
                    Path p = dir.resolve(n);
                    manifest.add(new RunRecord.FileEntry(n, Files.size(p), Hashes.sha256(p)));
                }
            } catch (IOException e) {
                throw new UncheckedIOException("cannot update " + dir + ": " + OutputFiles.reason(e), e);
            }
            manifest.sort(java.util.Comparator.comparing(RunRecord.FileEntry::name));
            RunRecord done = new RunRecord(r.format(), r.command(), r.runId(), r.started(), r.finished(), r.inputs(),
                    r.seed(), r.settings(), r.versions(), r.timingsMillis(), r.results(), manifest);
            RunFolder.writeJson(dir.resolve(recordName), done);
            try {
                Files.deleteIfExists(dir.resolve(IN_PROGRESS));
            } catch (IOException e) {
                throw new UncheckedIOException("cannot remove " + dir.resolve(IN_PROGRESS) + ": "
                        + OutputFiles.reason(e), e);
            }
            return done;
        }
    }
}
