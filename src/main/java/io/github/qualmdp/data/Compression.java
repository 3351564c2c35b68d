package io.github.qualmdp.data;

import io.github.qualmdp.files.InvalidInputException;

import java.io.BufferedInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.AccessDeniedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.zip.GZIPInputStream;

/**
 * How a log file is stored, told by its first bytes, not its name: plain, or compressed with gzip
 * (read as it is, through {@link GZIPInputStream}); xz, zstd and bzip2 are named in a refusal that
 * says how to decompress them, rather than read as 300 bytes of escaped binary.
 */
final class Compression {
    private Compression() {
    }

    /** The gzip magic bytes 1f 8b. */
    private static final byte[] GZIP = {0x1f, (byte) 0x8b};
    private static final byte[] XZ = {(byte) 0xfd, 0x37, 0x7a, 0x58, 0x5a, 0x00};
    private static final byte[] ZSTD = {0x28, (byte) 0xb5, 0x2f, (byte) 0xfd};
    private static final byte[] BZIP2 = {0x42, 0x5a, 0x68};

    /** True when the file starts with the gzip magic bytes. */
    static boolean isGzip(Path file) {
        return startsWith(head(file), GZIP);
    }

    /**
     * The file's content: decompressed when it is gzip; a refusal naming the compression when it is
     * one that is not read.
     */
    static InputStream open(Path file) {
        byte[] head = head(file);
        String other = startsWith(head, XZ) ? "xz" : startsWith(head, ZSTD) ? "zstd"
                : startsWith(head, BZIP2) && head.length > 3 && head[3] >= '1' && head[3] <= '9' ? "bzip2" : null;
        if (other != null) {
            String tool = other.equals("xz") ? "xz -dk" : other.equals("zstd") ? "zstd -d" : "bunzip2 -k";
            throw InvalidInputException.at(file, "is compressed with " + other + ", which is not read; decompress it "
                    + "first (" + tool + " FILE), or compress it with gzip, which is read as it is");
        }
        try {
            InputStream in = Files.newInputStream(file);
            if (!startsWith(head, GZIP)) {
                return in;
            }
            try {
                return new GZIPInputStream(new BufferedInputStream(in, 1 << 16), 1 << 16);
            } catch (IOException e) {
                in.close();
                throw InvalidInputException.at(file, "starts as gzip (1f 8b) but is not gzip data that can be read: "
                        + e.getMessage());
            }
        } catch (AccessDeniedException e) {
            throw InvalidInputException.at(file, "cannot read it: permission denied");
        } catch (IOException e) {
            throw InvalidInputException.at(file, "cannot read it: " + e.getMessage());
        }
    }

    /** A read error of {@code file}'s content, naming damaged gzip data as such. */
    static String readError(Path file, IOException e) {
        if (e instanceof java.util.zip.ZipException || e instanceof java.io.EOFException && isGzip(file)) {
            return "cannot read it: the gzip data is damaged or cut off (" + e.getMessage() + ")";
        }
        return "cannot read it: " + e.getMessage();
    }

    private static byte[] head(Path file) {
        try (InputStream in = Files.newInputStream(file)) {
            return in.readNBytes(6);
        } catch (AccessDeniedException e) {
            throw InvalidInputException.at(file, "cannot read it: permission denied");
        } catch (IOException e) {
            throw InvalidInputException.at(file, "cannot read it: " + e.getMessage());
        }
    }

    private static boolean startsWith(byte[] b, byte[] magic) {
        if (b.length < magic.length) {
            return false;
        }
        for (int i = 0; i < magic.length; i++) {
            if (b[i] != magic[i]) {
                return false;
            }
        }
        return true;
    }
}
