package io.github.qualmdp.files;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.channels.FileLock;
import java.nio.channels.OverlappingFileLockException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.time.Instant;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;

/**
 * The exclusive right of one qualmdp run to write into a folder: the hidden lock file
 * {@value RunLayout#LOCK} held with {@link FileChannel#tryLock()}, holding the owner's process id,
 * start time and command. A second writer is refused at once with a message naming the first. The
 * operating system drops the lock when its process dies, so a killed run never blocks the next.
 *
 * <p>An existing lock file is truncated and written only when it is qualmdp's: a regular file of
 * one link (never a symbolic link) holding a lock's line or nothing; anything else is refused.
 *
 * <p>The lock file stays in the folder (deleting it would let two runs lock two different files of
 * one name); {@link RunFolder} ignores it. Within one JVM the file is opened once per holder and
 * other attempts are refused from a table, because closing any other descriptor of a locked file
 * drops a POSIX lock.
 */
public final class FolderLock implements AutoCloseable {
    private static final Map<Path, String> HELD = new ConcurrentHashMap<>();
    /** How every lock file's content begins. */
    private static final byte[] OWNER_HEAD = "qualmdp ".getBytes(StandardCharsets.UTF_8);

    private final Path file;
    private final FileChannel channel;
    private final FileLock lock;
    private final String owner;
    private final boolean created;

    private FolderLock(Path file, FileChannel channel, FileLock lock, String owner, boolean created) {
        this.file = file;
        this.channel = channel;
        this.lock = lock;
        this.owner = owner;
        this.created = created;
    }

    /**
     * Takes the lock of {@code dir} (which must exist) for {@code command}.
     *
     * @throws FolderBusyException when another run (in this process or another) holds it
     * @throws InvalidInputException when the folder cannot be written
     */
    public static FolderLock acquire(Path dir, String command) {
        Path file;
        try {
            file = dir.toRealPath().resolve(RunLayout.LOCK);
        } catch (IOException e) {
            throw new InvalidInputException(dir + ": cannot use this folder: " + OutputFiles.reason(e), e);
        }
        String owner = new String(OWNER_HEAD, StandardCharsets.UTF_8) + command + " (pid " + ProcessHandle.current().pid() + ", started "
                + Instant.now() + ")";
        String other = HELD.putIfAbsent(file, owner);
        if (other != null) {
            throw busy(dir, other);
        }
        FileChannel ch = null;
        try {
            boolean created = !Files.exists(file, LinkOption.NOFOLLOW_LINKS);
            if (!created) {
                checkOwnLockFile(file);
            }
            // never through a link: truncating it would empty whatever file the link names
            ch = FileChannel.open(file, StandardOpenOption.CREATE, StandardOpenOption.READ, StandardOpenOption.WRITE,
                    LinkOption.NOFOLLOW_LINKS);
            FileLock l;
            try {
                l = ch.tryLock();
                if (l == null) {
                    throw busy(dir, read(ch));
                }
            } catch (IOException e) {
                l = null; // a file system without locks (some network mounts): this process's table only
            }
            ch.truncate(0);
            ch.write(ByteBuffer.wrap((owner + "\n").getBytes(StandardCharsets.UTF_8)), 0);
            ch.force(false);
            return new FolderLock(file, ch, l, owner, created);
        } catch (IOException | RuntimeException e) {
            HELD.remove(file, owner);
            close(ch);
            if (e instanceof FolderBusyException b) {
                throw b;
            }
            if (e instanceof IOException io) {
                throw new InvalidInputException(dir + ": cannot write into this folder: " + OutputFiles.reason(io), e);
            }
            if (e instanceof OverlappingFileLockException) {
                throw busy(dir, "");
            }
            throw (RuntimeException) e;
        }
    }

    /**
     * Refuses an existing {@code file} that this lock would truncate but that may not be qualmdp's:
     * a symbolic link, anything but a regular file, a file with other hard links (its content is
     * another name's too), or one that does not hold a qualmdp lock's line (empty is one: a lock
     * written into by a run killed at once).
     */
    private static void checkOwnLockFile(Path file) throws IOException {
        String why = null;
        if (Files.isSymbolicLink(file)) {
            why = "is a symbolic link";
        } else if (!Files.isRegularFile(file, LinkOption.NOFOLLOW_LINKS)) {
            why = "is not a regular file";
        } else if (links(file) > 1) {
            why = "has other hard links";
        } else {
            byte[] head;
            try (java.io.InputStream in = Files.newInputStream(file, LinkOption.NOFOLLOW_LINKS)) {
                head = in.readNBytes(OWNER_HEAD.length);
            }
            if (!java.util.Arrays.equals(head, 0, head.length, OWNER_HEAD, 0, head.length)) {
                why = "does not hold a qualmdp lock";
            }
        }
        if (why != null) {
            throw new InvalidInputException(file + ": " + why + ", expected qualmdp's lock file; remove it or choose "
                    + "another folder");
        }
    }

    /** The hard links of {@code file}, 1 where the file system does not count them. */
    private static int links(Path file) throws IOException {
        try {
            return ((Number) Files.getAttribute(file, "unix:nlink", LinkOption.NOFOLLOW_LINKS)).intValue();
        } catch (UnsupportedOperationException | IllegalArgumentException e) {
            return 1;
        }
    }

    private static FolderBusyException busy(Path dir, String holder) {
        return new FolderBusyException(dir + ": another qualmdp run is writing into this folder"
                + (holder.isBlank() ? "" : ": " + holder) + "; wait for it to end or choose another folder");
    }

    private static String read(FileChannel ch) {
        try {
            ByteBuffer b = ByteBuffer.allocate(1024);
            ch.read(b, 0);
            return new String(b.array(), 0, b.position(), StandardCharsets.UTF_8).strip();
        } catch (IOException e) {
            return "";
        }
    }

    /** The holder's description, as written into the lock file. */
    public String owner() {
        return owner;
    }

    /** Releases the lock (the file stays). */
    @Override
    public void close() {
        try {
            if (lock != null) {
                lock.release();
            }
        } catch (IOException e) {
            // closing the channel releases it too
        }
        close(channel);
        HELD.remove(file, owner);
    }

    private static void close(FileChannel ch) {
        if (ch == null) {
            return;
        }
        try {
            ch.close();
        } catch (IOException e) {
            // nothing to do
        }
    }

    /**
     * Releases the lock and deletes the lock file when this lock created it: for a run that was
     * refused, so that a folder it may not write is left exactly as it was.
     */
    public void closeAndRemoveIfCreated() {
        if (created) {
            try {
                Files.deleteIfExists(file);
            } catch (IOException e) {
                // a lock file left behind is harmless
            }
        }
        close();
    }

    /** Another writer holds the folder's lock; exit status 2, the message names it. */
    public static final class FolderBusyException extends InvalidInputException {
        private static final long serialVersionUID = 1L;

        FolderBusyException(String message) {
            super(message);
        }
    }
}
