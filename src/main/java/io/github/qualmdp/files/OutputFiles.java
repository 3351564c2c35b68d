package io.github.qualmdp.files;

import java.io.IOException;
import java.io.OutputStream;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.nio.channels.Channels;
import java.nio.channels.FileChannel;
import java.nio.channels.FileLock;
import java.nio.channels.OverlappingFileLockException;
import java.nio.charset.StandardCharsets;
import java.nio.file.AccessDeniedException;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.DirectoryStream;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ThreadLocalRandom;

/**
 * Atomic file output: every file is written to a hidden temporary sibling
 * ({@link #temporaryPrefix(String)} + a random number + {@code .tmp}) and then moved into place, so a
 * crash never leaves half a file under its final name. An existing file, or a symbolic link even
 * when it dangles, is replaced only when the caller says so ({@code --force}); a link is replaced,
 * never followed. New files get the default mode of the process (its umask), as other tools'
 * files do. Folders of several files are {@link RunFolder}s.
 */
public final class OutputFiles {
    /** The longest file name, in bytes, that common file systems accept. */
    public static final int MAX_NAME_BYTES = 255;
    /** Longest part of a final name kept in its temporary's name, in bytes. */
    private static final int TEMP_NAME_BYTES = 200;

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
     * {@link #checkWritable(Path, boolean)}, also refusing a target that is one of {@code inputs}
     * (by the name of its option, {@code --states}), which {@code --force} would replace by its output.
     */
    public static void checkWritable(Path target, boolean force, Map<String, Path> inputs) {
        for (Map.Entry<String, Path> in : inputs.entrySet()) {
            if (in.getValue() != null && sameFile(target, in.getValue())) {
                throw new InvalidInputException(target + ": is the " + in.getKey() + " file, an input; write the "
                        + "output elsewhere (--force never replaces an input)");
            }
        }
        checkWritable(target, force);
    }

    /** True when {@code a} and {@code b} name the same file (through links too), or the same path. */
    static boolean sameFile(Path a, Path b) {
        try {
            if (Files.exists(a) && Files.exists(b)) {
                return Files.isSameFile(a, b);
            }
        } catch (IOException e) {
            // fall back to the paths
        }
        return a.toAbsolutePath().normalize().equals(b.toAbsolutePath().normalize());
    }

    /**
     * Refuses to go on when {@code target} cannot be written: it exists (a dangling symbolic link
     * included) and {@code force} is false, it is a folder, its name is too long, or a parent on its
     * path is a file or a folder that cannot be written.
     *
     * @throws InvalidInputException naming the file and the reason (and {@code --force} where it helps)
     */
    public static void checkWritable(Path target, boolean force) {
        Path abs = target.toAbsolutePath();
        if (abs.getFileName() == null) {
            throw new InvalidInputException(target + ": is a folder, expected a file name");
        }
        if (abs.getFileName().toString().getBytes(StandardCharsets.UTF_8).length > MAX_NAME_BYTES) {
            throw new InvalidInputException(target + ": the file name is longer than " + MAX_NAME_BYTES + " bytes");
        }
        if (Files.isDirectory(target)) {
            throw new InvalidInputException(target + ": is a folder, expected a file name");
        }
        if (Files.exists(target, LinkOption.NOFOLLOW_LINKS) && !force) {
            throw new InvalidInputException(target + (Files.isSymbolicLink(target) ? ": exists (a symbolic link)"
                    : ": exists") + "; pass --force to overwrite it");
        }
        checkFolder(abs.getParent(), target);
    }

    /**
     * Refuses a folder that cannot be created or written: some part of its path is a file, or the
     * nearest existing folder on it is not writable.
     *
     * @throws InvalidInputException naming the folder and the reason
     */
    public static void checkFolder(Path dir) {
        checkFolder(dir.toAbsolutePath(), dir);
    }

    private static void checkFolder(Path abs, Path label) {
        for (Path p = abs; p != null; p = p.getParent()) {
            if (Files.exists(p)) {
                if (!Files.isDirectory(p)) {
                    throw new InvalidInputException(label + ": cannot write there: " + p + " is a file, not a folder");
                }
                if (!Files.isWritable(p)) {
                    throw new InvalidInputException(label + ": cannot write there: the folder " + p
                            + " is not writable");
                }
                return;
            }
        }
    }

    /**
     * The start of the temporary names of {@code fileName}'s writes: {@code .name.}, or for a name
     * too long to fit with the random part, its first {@value #TEMP_NAME_BYTES} bytes, {@code ~} and
     * a digest of the whole name, so that every temporary name stays within
     * {@value #MAX_NAME_BYTES} bytes and belongs to one final name.
     */
    public static String temporaryPrefix(String fileName) {
        byte[] b = fileName.getBytes(StandardCharsets.UTF_8);
        if (b.length <= TEMP_NAME_BYTES) {
            return "." + fileName + ".";
        }
        StringBuilder kept = new StringBuilder();
        int bytes = 0;
        for (int i = 0; i < fileName.length(); ) {
            int cp = fileName.codePointAt(i);
            int n = new String(Character.toChars(cp)).getBytes(StandardCharsets.UTF_8).length;
            if (bytes + n > TEMP_NAME_BYTES) {
                break;
            }
            kept.appendCodePoint(cp);
            bytes += n;
            i += Character.charCount(cp);
        }
        return "." + kept + "~" + Hashes.sha256(fileName).substring(0, 12) + ".";
    }

    /** True when {@code name} is a temporary of {@link #write} for the final name {@code fileName}. */
    public static boolean isTemporaryOf(String name, String fileName) {
        String p = temporaryPrefix(fileName);
        if (!name.startsWith(p) || !name.endsWith(".tmp") || name.length() <= p.length() + 4) {
            return false;
        }
        String mid = name.substring(p.length(), name.length() - 4);
        return mid.chars().allMatch(Character::isDigit);
    }

    /**
     * The names, sorted, of the files in {@code dir} named like temporaries of {@link #write} for the
     * final name {@code fileName}: those a killed write may have left, or a user's files that happen
     * to be named so. It deletes nothing: a name alone never proves a file qualmdp's (a write deletes
     * its own temporary itself when it fails; {@link RunFolder} proves a killed run's by its marker or
     * their content).
     */
    public static List<String> temporariesOf(Path dir, String fileName) {
        List<String> found = new ArrayList<>();
        if (!Files.isDirectory(dir)) {
            return found;
        }
        try (DirectoryStream<Path> s = Files.newDirectoryStream(dir, ".*.tmp")) {
            for (Path p : s) {
                String n = p.getFileName().toString();
                if (isTemporaryOf(n, fileName)) {
                    found.add(n);
                }
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot list " + dir + ": " + reason(e), e);
        }
        found.sort(null);
        return found;
    }

    /** Deletes {@code tmp} unless a write (in this process or another) holds its lock; true when it is gone. */
    static boolean deleteIfStale(Path tmp) throws IOException {
        if (!Files.isRegularFile(tmp, LinkOption.NOFOLLOW_LINKS)) {
            Files.deleteIfExists(tmp);
            return true;
        }
        try (FileChannel c = FileChannel.open(tmp, StandardOpenOption.WRITE)) {
            FileLock l;
            try {
                l = c.tryLock();
                if (l == null) {
                    return false;
                }
            } catch (OverlappingFileLockException e) {
                return false;
            } catch (IOException e) {
                l = null; // a file system without locks: nobody can hold it
            }
            try {
                Files.deleteIfExists(tmp);
                return true;
            } finally {
                if (l != null) {
                    l.release();
                }
            }
        } catch (NoSuchFileException e) {
            return false;
        }
    }

    /** Writes {@code body} to {@code target} atomically; refuses an existing file unless {@code force}. */
    public static void write(Path target, boolean force, Body body) {
        checkWritable(target, force);
        Path abs = target.toAbsolutePath();
        Path dir = abs.getParent();
        try {
            Files.createDirectories(dir);
            String prefix = temporaryPrefix(abs.getFileName().toString());
            Path tmp = null;
            FileChannel ch = null;
            for (int attempt = 0; ch == null; attempt++) {
                tmp = dir.resolve(prefix + Long.toUnsignedString(ThreadLocalRandom.current().nextLong()) + ".tmp");
                try {
                    // the default mode (umask), not createTempFile's 0600
                    ch = FileChannel.open(tmp, StandardOpenOption.CREATE_NEW, StandardOpenOption.WRITE);
                } catch (FileAlreadyExistsException e) {
                    if (attempt > 100) {
                        throw e;
                    }
                }
            }
            try (FileChannel c = ch) {
                // locked until moved: deleteIfStale leaves a temporary alone while someone holds it
                try {
                    c.lock();
                } catch (IOException e) {
                    // a file system without locks: the write goes on unguarded
                }
                OutputStream out = new java.io.BufferedOutputStream(new Unclosable(Channels.newOutputStream(c)), 1 << 16);
                body.writeTo(out);
                out.flush();
                try {
                    Files.move(tmp, abs, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
                } catch (AtomicMoveNotSupportedException e) {
                    Files.move(tmp, abs, StandardCopyOption.REPLACE_EXISTING);
                }
            } finally {
                Files.deleteIfExists(tmp);
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write " + target + ": " + reason(e), e);
        }
    }

    /** A stream whose {@code close} only flushes: writers that close what they are given keep the channel open. */
    private static final class Unclosable extends OutputStream {
        private final OutputStream out;

        Unclosable(OutputStream out) {
            this.out = out;
        }

        @Override
        public void write(int b) throws IOException {
            out.write(b);
        }

        @Override
        public void write(byte[] b, int off, int len) throws IOException {
            out.write(b, off, len);
        }

        @Override
        public void flush() throws IOException {
            out.flush();
        }

        @Override
        public void close() throws IOException {
            out.flush();
        }
    }

    /** A short reason for an I/O failure: "no space left on device", "permission denied", … */
    static String reason(IOException e) {
        if (e instanceof AccessDeniedException) {
            return "permission denied";
        }
        if (e instanceof NoSuchFileException n) {
            return "no such file or folder: " + n.getFile();
        }
        if (e instanceof FileSystemException f && f.getReason() != null) {
            return f.getReason();
        }
        return String.valueOf(e.getMessage());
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
}
