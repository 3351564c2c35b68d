package io.github.qualmdp.learn;

import io.github.qualmdp.files.InvalidInputException;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.ByteBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;

/**
 * Lines of a UTF-8 byte stream, each at most {@link PolicyQueries#MAX_LINE} bytes, without their line ends.
 * Lines are cut at byte {@code \n} (never part of a multi-byte character) and decoded one by
 * one, so a byte that is not UTF-8 is reported on its own line.
 */
final class Lines {
    private final InputStream in;
    private final String source;
    private final byte[] buf = new byte[1 << 16];
    private final CharsetDecoder utf8 = StandardCharsets.UTF_8.newDecoder()
            .onMalformedInput(CodingErrorAction.REPORT).onUnmappableCharacter(CodingErrorAction.REPORT);
    private int pos;
    private int end;
    private long number;
    private byte[] line = new byte[256];
    private int len;

    private final Runnable beforeRead;

    Lines(InputStream in, String source) {
        this(in, source, () -> { });
    }

    /** Lines that run {@code beforeRead} before each read that may block (a stream flushes its answers there). */
    Lines(InputStream in, String source, Runnable beforeRead) {
        this.in = in;
        this.source = source;
        this.beforeRead = beforeRead;
    }

    /** The number of the last line returned, from 1. */
    long number() {
        return number;
    }

    /** The next line, or null at the end. */
    String next() {
        len = 0;
        boolean any = false;
        boolean ascii = true;
        while (true) {
            if (pos >= end && !fill()) {
                if (!any) {
                    return null;
                }
                break;
            }
            any = true;
            int start = pos;
            while (pos < end && buf[pos] != '\n') {
                ascii &= buf[pos] >= 0;
                pos++;
            }
            append(start, pos - start);
            if (pos < end) {
                pos++;
                break;
            }
        }
        number++;
        if (len > 0 && line[len - 1] == '\r') {
            len--;
        }
        if (ascii) {
            return new String(line, 0, len, StandardCharsets.ISO_8859_1);
        }
        try {
            return utf8.reset().decode(ByteBuffer.wrap(line, 0, len)).toString();
        } catch (CharacterCodingException e) {
            throw new InvalidInputException(source + ":" + number + ": not UTF-8 text");
        }
    }

    private void append(int from, int n) {
        if (len + n > PolicyQueries.MAX_LINE) {
            throw new InvalidInputException(source + ":" + (number + 1) + ": line longer than " + PolicyQueries.MAX_LINE
                    + " bytes");
        }
        if (len + n > line.length) {
            line = java.util.Arrays.copyOf(line, Math.max(len + n, 2 * line.length));
        }
        System.arraycopy(buf, from, line, len, n);
        len += n;
    }

    private boolean fill() {
        beforeRead.run();
        try {
            int n = in.read(buf, 0, buf.length);
            if (n <= 0) {
                return false;
            }
            pos = 0;
            end = n;
            return true;
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + source + ": " + e.getMessage(), e);
        }
    }
}
