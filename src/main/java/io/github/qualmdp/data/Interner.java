package io.github.qualmdp.data;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * A dictionary of byte strings to dense codes (0, 1, … in order of first appearance), looked up
 * straight from a line's bytes: a nominal column is read without a String per cell. Each entry
 * also keeps its decoded text, made once when it is added.
 */
final class Interner {
    private byte[] arena = new byte[256];
    private int used;
    private int[] start = new int[16];
    private int[] length = new int[16];
    private final List<String> text = new ArrayList<>();
    private int[] table = new int[32];
    private int size;

    /** Number of entries. */
    int size() {
        return size;
    }

    /** The code of {@code b[off..off+len)}, or -1. */
    int find(byte[] b, int off, int len) {
        int mask = table.length - 1;
        for (int i = hash(b, off, len) & mask; ; i = (i + 1) & mask) {
            int c = table[i] - 1;
            if (c < 0) {
                return -1;
            }
            if (length[c] == len && same(start[c], b, off, len)) {
                return c;
            }
        }
    }

    private boolean same(int at, byte[] b, int off, int len) {
        if (len > 16) {
            return Arrays.equals(arena, at, at + len, b, off, off + len);
        }
        for (int i = 0; i < len; i++) {
            if (arena[at + i] != b[off + i]) {
                return false;
            }
        }
        return true;
    }

    /** Adds a new entry (not present: check with {@link #find} first) with its text; returns its code. */
    int add(byte[] b, int off, int len, String decoded) {
        if (size == start.length) {
            start = Arrays.copyOf(start, size * 2);
            length = Arrays.copyOf(length, size * 2);
        }
        if (used + len > arena.length) {
            arena = Arrays.copyOf(arena, Math.max(arena.length * 2, used + len));
        }
        System.arraycopy(b, off, arena, used, len);
        start[size] = used;
        length[size] = len;
        used += len;
        text.add(decoded);
        int code = size++;
        if (2 * size > table.length) {
            rehash();
        } else {
            insert(code);
        }
        return code;
    }

    private void insert(int code) {
        int mask = table.length - 1;
        int i = hash(arena, start[code], length[code]) & mask;
        while (table[i] != 0) {
            i = (i + 1) & mask;
        }
        table[i] = code + 1;
    }

    private void rehash() {
        table = new int[table.length * 2];
        for (int c = 0; c < size; c++) {
            insert(c);
        }
    }

    private static int hash(byte[] b, int off, int len) {
        int h = 0;
        for (int i = off; i < off + len; i++) {
            h = 31 * h + b[i];
        }
        return h ^ (h >>> 16);
    }

    /** The decoded text of entry {@code code}. */
    String text(int code) {
        return text.get(code);
    }

    /** Every entry's text, by code. */
    List<String> texts() {
        return List.copyOf(text);
    }

    /** The raw bytes of entry {@code code}. */
    byte[] bytes(int code) {
        return Arrays.copyOfRange(arena, start[code], start[code] + length[code]);
    }
}
