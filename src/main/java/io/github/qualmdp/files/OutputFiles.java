package io.github.qualmdp.files;

import java.io.IOException;
import java.io.OutputStream;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;

/**
 * Atomic file output: every file is written to a temporary sibling and then moved into place, so a
 * crash never leaves half a file; an existing file is replaced only when the caller says so
 * ({@code --force}). Output folders that a command owns are recognised by a marker file that the
 * command writes last ({@code run.json} for {@code run}).
 */
public final class OutputFiles {
    private OutputFiles() {
    }

    /** Writes the bytes that {@code body} produces, atomically. */
    public interface Body {
        /** Writes the whole content to {@code out}; the stream is closed by the caller. */
        void writeTo(OutputStream out) throws IOException;
    }

    /** Writes text produced by a writer callback, UTF-8. */
    public interface TextBody {
        /** Writes the whole content to {@code out}; the writer is closed by the caller. */
        void writeTo(Writer out) throws IOException;
    }

    /**
     * Refuses to go on when {@code target} exists and {@code force} is false.
     *
     * @throws InvalidInputException naming the file and the {@code --force} flag
     */
    public static void checkWritable(Path target, boolean force) {
        if (Files.exists(target) && !force) {
            throw new InvalidInputException(target + ": exists; pass --force to overwrite it");
        }
        if (Files.isDirectory(target)) {
            throw new InvalidInputException(target + ": is a folder, expected a file name");
        }
    }

    /** Writes {@code body} to {@code target} atomically; refuses an existing file unless {@code force}. */
    public static void write(Path target, boolean force, Body body) {
        checkWritable(target, force);
        Path abs = target.toAbsolutePath();
        Path dir = abs.getParent();
        try {
            Files.createDirectories(dir);
            Path tmp = Files.createTempFile(dir, "." + abs.getFileName() + ".", ".tmp");
            try {
                try (OutputStream out = new java.io.BufferedOutputStream(Files.newOutputStream(tmp), 1 << 16)) {
                    body.writeTo(out);
                }
                try {
                    Files.move(tmp, abs, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
                } catch (AtomicMoveNotSupportedException e) {
                    Files.move(tmp, abs, StandardCopyOption.REPLACE_EXISTING);
                }
            } finally {
                Files.deleteIfExists(tmp);
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write " + target + ": " + e.getMessage(), e);
        }
    }

    /** Writes UTF-8 text atomically. */
    public static void writeText(Path target, boolean force, TextBody body) {
        write(target, force, out -> {
            Writer w = new java.io.OutputStreamWriter(out, StandardCharsets.UTF_8);
            body.writeTo(w);
            w.flush();
        });
    }

    /** Writes a UTF-8 string atomically. */
    public static void writeString(Path target, boolean force, String text) {
        write(target, force, out -> out.write(text.getBytes(StandardCharsets.UTF_8)));
    }

    /**
     * Prepares a folder that a command owns and will fill: creates it when missing; accepts it when
     * empty or when it holds {@code marker} (an earlier output of the same command, which will be
     * replaced file by file); refuses any other non-empty folder unless {@code force}.
     *
     * @return true when the folder held an earlier output (or {@code force} allowed a foreign one)
     * @throws InvalidInputException naming the folder, the missing marker and {@code --force}
     */
    public static boolean prepareFolder(Path dir, String marker, boolean force) {
        try {
            if (Files.exists(dir) && !Files.isDirectory(dir)) {
                throw new InvalidInputException(dir + ": is a file, expected a folder");
            }
            if (!Files.exists(dir)) {
                Files.createDirectories(dir);
                return false;
            }
            boolean empty;
            try (DirectoryStream<Path> s = Files.newDirectoryStream(dir)) {
                empty = !s.iterator().hasNext();
            }
            if (empty) {
                return false;
            }
            if (Files.isRegularFile(dir.resolve(marker)) || force) {
                return true;
            }
            throw new InvalidInputException(dir + ": folder is not empty and holds no " + marker
                    + " (not written by qualmdp); pass --force to write into it anyway");
        } catch (IOException e) {
            throw new UncheckedIOException("cannot prepare folder " + dir + ": " + e.getMessage(), e);
        }
    }
}
