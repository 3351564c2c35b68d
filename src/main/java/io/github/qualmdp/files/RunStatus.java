package io.github.qualmdp.files;

import static io.github.qualmdp.files.RunLayout.COMPARE_RECORD;
import static io.github.qualmdp.files.RunLayout.IN_PROGRESS;
import static io.github.qualmdp.files.RunLayout.LOCK;
import static io.github.qualmdp.files.RunLayout.RECORD;
import static io.github.qualmdp.files.RunLayout.RECORDS;
import static io.github.qualmdp.files.RunLayout.isPlainName;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import java.util.regex.Pattern;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.ObjectMapper;

/**
 * A run folder as qualmdp reads it: its {@link RunRecord} ({@value #RECORD} or
 * {@value #COMPARE_RECORD}) and in-progress marker ({@value #IN_PROGRESS}) parsed and checked, the
 * folder's {@linkplain State state} from them and the manifest's digests, and which hidden
 * temporaries qualmdp can prove it left. {@link RunFolder} writes what this reads.
 */
public final class RunStatus {
    private static final Pattern SHA256 = Pattern.compile("[0-9a-f]{64}");
    private static final long MAX_RECORD_BYTES = 64L << 20;
    private static final ObjectMapper MAPPER = Json.MAPPER;
    /** How every in-progress marker begins as written, through its format tag. */
    private static final String MARKER_HEAD = head(new InProgress(InProgress.FORMAT, "", "", 0, "", List.of()),
            InProgress.FORMAT);
    /** How every run record begins as written, through its format tag. */
    private static final String RECORD_HEAD = head(RunRecord.of("", List.of(), null, null, null, null, null),
            RunRecord.FORMAT);

    private RunStatus() {
    }


    /** What a folder is, as qualmdp sees it. */
    public enum State {
        /** No such folder. */
        ABSENT,
        /** An empty folder. */
        EMPTY,
        /** A finished run whose files all match its record's manifest. */
        COMPLETE,
        /**
         * A run that did not finish: its in-progress marker is there, or the folder holds nothing but
         * the temporary of one (a first run stopped at its first write; {@link Status#marker} null).
         */
        INCOMPLETE,
        /** A finished run's record, but a file it lists is missing or changed. */
        MODIFIED,
        /** Not qualmdp's: no record or marker that parses as qualmdp's. */
        FOREIGN
    }

    /**
     * The state of a folder with its record and marker (each null when absent or not qualmdp's) and
     * a sentence saying why.
     */
    public record Status(State state, RunRecord record, InProgress marker, String detail) {
        /** True when qualmdp wrote the folder (finished, unfinished or since modified). */
        public boolean ours() {
            return state == State.COMPLETE || state == State.INCOMPLETE || state == State.MODIFIED;
        }
    }

    /**
     * The state of {@code dir}, digests of every listed file checked.
     */
    public static Status status(Path dir) {
        if (!Files.isDirectory(dir)) {
            return new Status(State.ABSENT, null, null, dir + ": no such folder");
        }
        InProgress marker = readMarker(dir.resolve(IN_PROGRESS));
        RunRecord record = null;
        String recordName = null;
        for (String n : RECORDS) {
            RunRecord r = Files.exists(dir.resolve(n)) ? readRecord(dir.resolve(n)) : null;
            if (r != null) {
                record = r;
                recordName = n;
                break;
            }
        }
        if (marker != null) {
            return new Status(State.INCOMPLETE, record, marker, dir + ": the " + marker.command() + " started "
                    + marker.started() + " (pid " + marker.pid() + ") did not finish; run it again to replace it");
        }
        if (record != null) {
            for (RunRecord.FileEntry f : record.files()) {
                String why = mismatch(dir.resolve(f.name()), f);
                if (why != null) {
                    return new Status(State.MODIFIED, record, null, dir.resolve(f.name()) + ": " + why
                            + " (" + recordName + " lists it)");
                }
            }
            return new Status(State.COMPLETE, record, null, dir + ": a finished " + record.command());
        }
        List<String> names = list(dir);
        names.remove(LOCK);
        if (names.isEmpty()) {
            return new Status(State.EMPTY, null, null, dir + ": empty");
        }
        if (names.stream().allMatch(n -> OutputFiles.isTemporaryOf(n, IN_PROGRESS) && isOwnTemporary(dir, n, Set.of(), false))) {
            return new Status(State.INCOMPLETE, null, null, dir + ": a qualmdp run was stopped while it marked this"
                    + " folder in progress; run it again to replace it");
        }
        return new Status(State.FOREIGN, null, null, dir + ": holds no qualmdp record (" + RECORD + ")");
    }

    /** Why {@code file} does not match its manifest entry, or null when it does. */
    static String mismatch(Path file, RunRecord.FileEntry f) {
        if (!Files.exists(file, LinkOption.NOFOLLOW_LINKS)) {
            return "missing";
        }
        if (!Files.isRegularFile(file, LinkOption.NOFOLLOW_LINKS)) {
            return "not a regular file";
        }
        try {
            if (Files.size(file) != f.bytes()) {
                return "changed since qualmdp wrote it (" + Files.size(file) + " bytes, recorded " + f.bytes() + ")";
            }
        } catch (IOException e) {
            return "unreadable: " + OutputFiles.reason(e);
        }
        try {
            if (!Hashes.sha256(file).equals(f.sha256())) {
                return "changed since qualmdp wrote it (its SHA-256 differs from the recorded one)";
            }
        } catch (UncheckedIOException e) {
            return "unreadable";
        }
        return null;
    }

    /**
     * The run record in {@code file}, or null when it is not one: not JSON, another format tag, a
     * manifest that names a file outside the folder (not a {@linkplain #isPlainName plain name}), a
     * reserved name twice, or a malformed digest.
     */
    public static RunRecord readRecord(Path file) {
        try {
            if (!Files.isRegularFile(file) || Files.size(file) > MAX_RECORD_BYTES) {
                return null;
            }
            RunRecord r = MAPPER.readValue(file.toFile(), RunRecord.class);
            if (r == null || !RunRecord.FORMAT.equals(r.format()) || r.command() == null) {
                return null;
            }
            Set<String> seen = new TreeSet<>();
            for (RunRecord.FileEntry f : r.files()) {
                if (f == null || !isPlainName(f.name()) || reserved(f.name()) || !seen.add(f.name())
                        || f.sha256() == null || !SHA256.matcher(f.sha256()).matches() || f.bytes() < 0) {
                    return null;
                }
            }
            return r;
        } catch (IOException | RuntimeException e) {
            return null;
        }
    }

    /** The in-progress marker in {@code file}, or null when it is not one. */
    public static InProgress readMarker(Path file) {
        try {
            if (!Files.isRegularFile(file) || Files.size(file) > MAX_RECORD_BYTES) {
                return null;
            }
            InProgress m = MAPPER.readValue(file.toFile(), InProgress.class);
            if (m == null || !InProgress.FORMAT.equals(m.format())) {
                return null;
            }
            for (String f : m.files()) {
                if (!isPlainName(f) || f.equals(LOCK)) {
                    return null;
                }
            }
            return m;
        } catch (IOException | RuntimeException e) {
            return null;
        }
    }

    /**
     * True when {@code name} in {@code dir} is a temporary that qualmdp can prove it left: a regular
     * file named as a temporary of {@link OutputFiles#write} and either of a name in {@code listed}
     * (what the caller has proved qualmdp's: the names a qualmdp marker in the folder lists) or of
     * the marker or a record with content that begins as one ({@link #MARKER_HEAD},
     * {@link #RECORD_HEAD}: the JSON they are written with, through their format tag), or, in a
     * folder that is {@code qualmdps}, with content that is the start of that (a write stopped
     * before it reached the tag). Anything else named like a temporary may be a user's file.
     */
    static boolean isOwnTemporary(Path dir, String name, Set<String> listed, boolean qualmdps) {
        boolean byName = listed.stream().anyMatch(f -> OutputFiles.isTemporaryOf(name, f));
        String head = OutputFiles.isTemporaryOf(name, IN_PROGRESS) ? MARKER_HEAD
                : RECORDS.stream().anyMatch(r -> OutputFiles.isTemporaryOf(name, r)) ? RECORD_HEAD : null;
        Path p = dir.resolve(name);
        if (!byName && head == null || !Files.isRegularFile(p, LinkOption.NOFOLLOW_LINKS)) {
            return false;
        }
        if (byName) {
            return true;
        }
        byte[] want = head.getBytes(StandardCharsets.UTF_8);
        try (java.io.InputStream in = Files.newInputStream(p, LinkOption.NOFOLLOW_LINKS)) {
            byte[] got = in.readNBytes(want.length);
            return got.length == want.length ? java.util.Arrays.equals(got, want)
                    : qualmdps && java.util.Arrays.equals(got, 0, got.length, want, 0, got.length);
        } catch (IOException e) {
            return false;
        }
    }

    /** How {@code value}'s JSON begins, up to and including its format tag {@code format}. */
    private static String head(Object value, String format) {
        String text = json(value);
        return text.substring(0, text.indexOf(format) + format.length());
    }

    static boolean reserved(String name) {
        return name.equals(LOCK) || name.equals(IN_PROGRESS) || RECORDS.contains(name);
    }

    static List<String> list(Path dir) {
        List<String> out = new ArrayList<>();
        try (DirectoryStream<Path> s = Files.newDirectoryStream(dir)) {
            for (Path p : s) {
                out.add(p.getFileName().toString());
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot list " + dir + ": " + OutputFiles.reason(e), e);
        }
        return out;
    }

    /**
     * The in-progress marker: the run's id, command, process id and start time, and every file it
     * may leave in the folder (what the next run clears when this one does not finish).
     */
    public record InProgress(String format, String command, String runId, long pid, String started,
                             List<String> files) {
        /** The format tag of the marker. */
        public static final String FORMAT = "qualmdp-in-progress/1";

        public InProgress {
            files = files == null ? List.of() : List.copyOf(files);
        }
    }

    /** {@code value} as the indented JSON that records are written in. */
    public static String json(Object value) {
        try {
            return MAPPER.writeValueAsString(value) + "\n";
        } catch (JsonProcessingException e) {
            throw new IllegalStateException(e);
        }
    }
}
