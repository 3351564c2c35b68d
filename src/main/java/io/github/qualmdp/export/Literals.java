package io.github.qualmdp.export;

import java.math.BigDecimal;

/**
 * Numbers and strings as source-code literals that every target language reads back exactly. A
 * double is written as {@link Double#toString} when that reads back to the same double (it
 * does on every JDK, being the shortest digits that identify the value, but it is checked), else
 * as its exact decimal expansion; Python, C and Java all round a decimal literal correctly, so
 * a split threshold compares with {@code <=} in generated code exactly as in qualmdp.
 */
public final class Literals {
    private Literals() {
    }

    /** A finite double as a decimal literal valid in Python, C and Java (for C and Java a double, not a float). */
    public static String decimal(double d) {
        if (!Double.isFinite(d)) {
            throw new IllegalArgumentException("no literal for " + d + ": thresholds and bounds are finite");
        }
        String s = Double.toString(d);
        if (Double.parseDouble(s) != d || (d == 0 && (1 / d) != (1 / Double.parseDouble(s)))) {
            s = new BigDecimal(d).toString();
        }
        return s;
    }

    /** The escaping rules of a string literal. */
    public enum Strings {
        /** Octal escapes of the UTF-8 bytes beyond printable ASCII. */
        C,
        /** Octal escapes of control characters, backslash-u escapes of every other UTF-16 unit beyond ASCII. */
        JAVA,
        /** Octal escapes of control characters, backslash-U escapes (eight hex digits) of every code point beyond ASCII. */
        PYTHON
    }

    /**
     * A string as a double-quoted literal: quotes and backslashes escaped, and everything outside
     * printable ASCII escaped by the rules of {@code lang}, so the file is ASCII and reads back
     * to {@code s}.
     */
    public static String string(String s, Strings lang) {
        StringBuilder b = new StringBuilder("\"");
        if (lang == Strings.C) {
            for (byte x : s.getBytes(java.nio.charset.StandardCharsets.UTF_8)) {
                int u = x & 0xff;
                if (u == '"' || u == '\\') {
                    b.append('\\').append((char) u);
                } else if (u >= 0x20 && u < 0x7f && u != '?') {
                    b.append((char) u);
                } else {
                    b.append(String.format("\\%03o", u));
                }
            }
            return b.append('"').toString();
        }
        s.codePoints().forEach(cp -> {
            if (cp == '"' || cp == '\\') {
                b.append('\\').appendCodePoint(cp);
            } else if (cp >= 0x20 && cp < 0x7f) {
                b.appendCodePoint(cp);
            } else if (cp < 0x80) {
                b.append(String.format("\\%03o", cp));
            } else if (lang == Strings.PYTHON) {
                b.append(String.format("\\U%08x", cp));
            } else {
                for (char ch : Character.toChars(cp)) {
                    b.append(String.format("\\u%04x", (int) ch));
                }
            }
        });
        return b.append('"').toString();
    }

    /**
     * {@code s} made safe inside a comment of any of the three languages: one line of printable
     * ASCII, every other character, the backslash (which Java reads as an escape even in a
     * comment) and the question mark (C trigraphs) as {@code _}, and no comment end.
     */
    public static String comment(String s) {
        StringBuilder b = new StringBuilder();
        for (char ch : s.toCharArray()) {
            b.append(ch >= 0x20 && ch < 0x7f && ch != '\\' && ch != '?' ? ch : '_');
        }
        return b.toString().replace("*/", "* /");
    }
}
