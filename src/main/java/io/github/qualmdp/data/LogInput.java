package io.github.qualmdp.data;

import io.github.qualmdp.files.InvalidInputException;

import java.io.Closeable;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * A log file as bytes, one line at a time, with the limits that keep a hostile file from hanging
 * the reader or filling the heap: a line is at most {@link #MAX_LINE} bytes and must lie whole in
 * the buffer, so every token is found between {@link #pos} and {@link #end} of the current line.
 * A UTF-8 byte-order mark at the start is skipped; a UTF-16 one is an error. Every error names the
 * file and the current line ({@link #error}).
 */
final class LogInput implements Closeable {
    /** Longest line, in bytes. */
    static final int MAX_LINE = 4 << 20;
    /** Longest token (a field, a value, a name), in bytes. */
    static final int MAX_TOKEN = 64 << 10;

    private final Path file;
    private final InputStream in;
    final byte[] buf;
    /** Usable bytes of {@link #buf}: {@link #MAX_LINE}, or less for a smaller file (no line is longer than it). */
    private final int cap;
    /** Start of the current line's unread part, and the end of the current line (before '\r'? '\n'). */
    int pos;
    int end;
    /** End of the valid bytes in {@link #buf}. */
    private int lim;
    private int next;
    private boolean eof;
    /** The current line's number, from 1. */
    long line;
    /** Bytes of the file before {@code buf[0]}. */
    private long offset;
    /** True when the current line did not fit ({@link #MAX_LINE}): it holds only its first part. */
    boolean truncated;

    LogInput(Path file) {
        this.file = file;
        long size;
        try {
            // a compressed file's lines may be longer than the file
            size = Compression.isGzip(file) ? MAX_LINE : Files.size(file);
        } catch (IOException e) {
            size = MAX_LINE;
        }
        this.cap = (int) Math.min(MAX_LINE, Math.max(size + 1, 1 << 12));
        this.buf = new byte[cap + 1];
        this.in = Compression.open(file);
        fill();
        if (lim >= 3 && (buf[0] & 0xff) == 0xEF && (buf[1] & 0xff) == 0xBB && (buf[2] & 0xff) == 0xBF) {
            next = 3;
        } else if (lim >= 2 && ((buf[0] & 0xff) == 0xFE && (buf[1] & 0xff) == 0xFF
                || (buf[0] & 0xff) == 0xFF && (buf[1] & 0xff) == 0xFE)) {
            throw InvalidInputException.at(file, "is UTF-16 (it starts with a UTF-16 byte-order mark); expected UTF-8");
        }
    }

    Path file() {
        return file;
    }

    /** Bytes read through the end of the current line. */
    long bytesRead() {
        return offset + next;
    }

    /**
     * Moves to the next line: afterwards {@code buf[pos..end)} holds it without its line end.
     *
     * @return false at the end of the file
     */
    boolean nextLine() {
        if (next >= lim && eof) {
            return false;
        }
        int nl = find(next);
        if (nl < 0) {
            // the line does not end in the buffer: move it to the front and read on
            compact();
            fill();
            nl = find(next);
        }
        truncated = false;
        pos = next;
        line++;
        if (nl >= 0) {
            end = nl;
            // a line ends in \n, \r\n or a lone \r (old Mac files, and files that mix them)
            next = buf[nl] == '\r' && nl + 1 < lim && buf[nl + 1] == '\n' ? nl + 2 : nl + 1;
        } else if (eof) {
            end = lim;
            next = lim;
        } else {
            end = lim;
            next = lim;
            truncated = true;
        }
        return true;
    }

    /** After a truncated line: skips to its real end (so that errors can be reported first by the caller). */
    InvalidInputException lineTooLong() {
        return error("the line is longer than " + MAX_LINE + " bytes");
    }

    /**
     * The first line end ('\n' or '\r') from {@code from}, or -1; a '\r' last in the buffer before the
     * end of the file counts only once the next byte (perhaps its '\n') is in.
     */
    private int find(int from) {
        byte[] b = buf;
        for (int i = from; i < lim; i++) {
            byte c = b[i];
            if (c == '\n') {
                return i;
            }
            if (c == '\r') {
                return i + 1 < lim || eof ? i : -1;
            }
        }
        return -1;
    }

    private void compact() {
        int keep = lim - next;
        System.arraycopy(buf, next, buf, 0, keep);
        offset += next;
        lim = keep;
        next = 0;
    }

    private void fill() {
        try {
            while (lim < cap && !eof) {
                int n = in.read(buf, lim, cap - lim);
                if (n < 0) {
                    eof = true;
                } else {
                    lim += n;
                }
            }
        } catch (IOException e) {
            throw InvalidInputException.at(file, Compression.readError(file, e));
        }
    }

    /** True when the rest of the current line is blank (spaces, tabs). */
    boolean blank() {
        for (int i = pos; i < end; i++) {
            if (buf[i] != ' ' && buf[i] != '\t') {
                return false;
            }
        }
        return true;
    }

    /** {@code file:line: message}. */
    InvalidInputException error(String message) {
        return InvalidInputException.at(file, line, message);
    }

    @Override
    public void close() {
        try {
            in.close();
        } catch (IOException e) {
            // nothing was written: a failed close of an input loses nothing
        }
    }

    /** Longest quote of a value in a message, in characters. */
    static final int QUOTE_CHARS = 60;

    /**
     * {@code b[off..off+len)} for a message, in single quotes: UTF-8 decoded, invalid bytes as
     * {@code \xNN}, control characters as a backslash, u and four hex digits, at most {@link #QUOTE_CHARS} characters
     * (then "…" and the length).
     */
    static String quote(byte[] b, int off, int len) {
        StringBuilder s = new StringBuilder("'");
        int i = off;
        int endAt = off + len;
        int chars = 0;
        while (i < endAt && chars < QUOTE_CHARS) {
            int c = b[i] & 0xff;
            int n = c < 0x80 ? 1 : c >= 0xC2 && c <= 0xDF ? 2 : c >= 0xE0 && c <= 0xEF ? 3 : c >= 0xF0 && c <= 0xF4 ? 4 : 0;
            if (n > 1 && i + n <= endAt && continuation(b, i + 1, n - 1)) {
                String ch = new String(b, i, n, java.nio.charset.StandardCharsets.UTF_8);
                if (ch.codePointAt(0) == 0xFFFD || ch.codePointAt(0) == 0xFEFF) {
                    s.append(String.format("\\u%04X", ch.codePointAt(0)));
                } else {
                    s.append(ch);
                }
                i += n;
            } else if (n == 1 && c >= 0x20 && c != 0x7f) {
                s.append((char) c);
                i++;
            } else if (n == 1) {
                s.append(String.format("\\u%04X", c));
                i++;
            } else {
                s.append(String.format("\\x%02X", c));
                i++;
            }
            chars++;
        }
        s.append('\'');
        if (i < endAt) {
            s.append("… (").append(len).append(" bytes)");
        }
        return s.toString();
    }

    private static boolean continuation(byte[] b, int from, int n) {
        for (int k = 0; k < n; k++) {
            if ((b[from + k] & 0xC0) != 0x80) {
                return false;
            }
        }
        return true;
    }

    /** The start of a value too long to show, in quotes, with "…" and no length (it may be cut off). */
    static String start(byte[] b, int off, int len) {
        String q = quote(b, off, Math.min(len, QUOTE_CHARS));
        return q + "…";
    }

    /** {@code s} for a message, as {@link #quote(byte[], int, int)}. */
    static String quote(String s) {
        byte[] b = s.getBytes(java.nio.charset.StandardCharsets.UTF_8);
        return quote(b, 0, b.length);
    }

    /**
     * Checks a name or nominal value: valid UTF-8 without control characters; returns it decoded.
     *
     * @return null when valid is false, with {@code problem[0]} saying why
     */
    static String text(byte[] b, int off, int len, String[] problem) {
        boolean ascii = true;
        for (int i = off; i < off + len; i++) {
            int c = b[i];
            if (c < 0) {
                ascii = false;
            } else if (c < 0x20 || c == 0x7f) {
                problem[0] = "a control character (\\u" + String.format("%04X", c) + ")";
                return null;
            }
        }
        if (ascii) {
            return new String(b, off, len, java.nio.charset.StandardCharsets.ISO_8859_1);
        }
        try {
            String s = java.nio.charset.StandardCharsets.UTF_8.newDecoder()
                    .onMalformedInput(java.nio.charset.CodingErrorAction.REPORT)
                    .onUnmappableCharacter(java.nio.charset.CodingErrorAction.REPORT)
                    .decode(java.nio.ByteBuffer.wrap(b, off, len)).toString();
            if (s.indexOf('\uFEFF') >= 0) {
                problem[0] = "a byte-order mark (U+FEFF) inside it";
                return null;
            }
            return s;
        } catch (java.nio.charset.CharacterCodingException e) {
            problem[0] = "bytes that are not UTF-8";
            return null;
        }
    }
}
