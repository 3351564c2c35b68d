package io.github.qualmdp.files;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.channels.FileLock;
import java.nio.channels.OverlappingFileLockException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.time.Instant;
import java.util.concurrent.atomic.AtomicLong;

/**
 * The exclusive right of one qualmdp process to write into a folder: the lock file
 * {@value RunFolder#LOCK} held with {@link FileChannel#tryLock()}, holding the owner's process id,
 * start time and command. A second writer is refused at once with a message naming the first; the
 * lock file is deleted when released, and one left by a killed process is stale (no process holds
 * its lock) and taken over.
 */
public final class FolderLock implements AutoCloseable {
    private static final AtomicLong COUNTER = new AtomicLong();

    private final Path file;
    private final FileChannel channel;
    private final FileLock lock;
    private final String owner;

    private FolderLock(Path file, FileChannel channel, FileLock lock, String owner) {
        this.file = file;
        this.channel = channel;
        this.lock = lock;
        this.owner = owner;
    }

    /** A line naming this process, the time and the command: what a refused second writer is told. */
    public static String describeThisProcess(String command) {
        return "qualmdp " + command + " (pid " + ProcessHandle.current().pid() + ", started "
                + Instant.ofEpochMilli(System.currentTimeMillis()) + ")";
    }

    /**
     * Takes the lock of {@code dir} (which must exist) for {@code command}.
     *
     * @throws FolderBusyException when another process (or another run in this one) holds it
     * @throws InvalidInputException when the folder cannot be written
     */
    public static FolderLock acquire(Path dir, String command) {
        Path file = dir.resolve(RunFolder.LOCK);
        String owner = describeThisProcess(command) + " #" + COUNTER.incrementAndGet();
        for (int attempt = 0; attempt < 20; attempt++) {
            FileChannel ch;
            try {
                ch = FileChannel.open(file, StandardOpenOption.CREATE, StandardOpenOption.READ,
                        StandardOpenOption.WRITE);
            } catch (IOException e) {
                throw new InvalidInputException(dir + ": cannot write into this folder: "
                        + OutputFiles.reason(e), e);
            }
            FileLock l;
            try {
                l = ch.tryLock();
            } catch (OverlappingFileLockException e) {
                l = null;
            } catch (IOException e) {
                close(ch);
                throw new UncheckedIOException("cannot lock " + file + ": " + e.getMessage(), e);
            }
            if (l == null) {
                String holder = read(ch);
                close(ch);
                throw new FolderBusyException(dir + ": another qualmdp run is writing into this folder"
                        + (holder.isBlank() ? "" : ": " + holder) + "; wait for it to end or choose another folder");
            }
            try {
                ch.truncate(0);
                ch.write(ByteBuffer.wrap((owner + "\n").getBytes(StandardCharsets.UTF_8)), 0);
                ch.force(false);
                // The file locked must still be the one at the path: a releasing owner deletes it.
                if (Files.readString(file, StandardCharsets.UTF_8).equals(owner + "\n")) {
                    return new FolderLock(file, ch, l, owner);
                }
            } catch (NoSuchFileException e) {
                // deleted by the owner that released it: try again
            } catch (IOException e) {
                release(l, ch);
                throw new UncheckedIOException("cannot lock " + file + ": " + e.getMessage(), e);
            }
            release(l, ch);
        }
        throw new FolderBusyException(dir + ": cannot take the lock " + file + " (other runs keep taking it)");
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

    /** Deletes the lock file and releases the lock. */
    @Override
    public void close() {
        try {
            Files.deleteIfExists(file);
        } catch (IOException e) {
            // a lock file left behind is stale once released
        }
        release(lock, channel);
    }

    private static void release(FileLock l, FileChannel ch) {
        try {
            l.release();
        } catch (IOException e) {
            // closing the channel releases it too
        }
        close(ch);
    }

    private static void close(FileChannel ch) {
        try {
            ch.close();
        } catch (IOException e) {
            // nothing to do
        }
    }

    /** Another writer holds the folder's lock; exit status 2, the message names it. */
    public static final class FolderBusyException extends InvalidInputException {
        private static final long serialVersionUID = 1L;

        FolderBusyException(String message) {
            super(message);
        }
    }
}
