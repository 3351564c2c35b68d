package io.github.qualmdp.files;

/**
 * Strict decimal numbers for values a user types or a file holds: an optional sign, digits with
 * an optional fraction (or a fraction alone), an optional exponent ({@code 1.5}, {@code -2e-3},
 * {@code .5}); or {@code Infinity} with an optional sign. Unlike {@link Double#parseDouble} no
 * hexadecimal ({@code 0x1p2}), no type suffix ({@code 10d}, {@code 1f}), no NaN and no
 * surrounding blanks. A value beyond the double range (1e400) reads as infinite.
 */
public final class Decimals {
    private Decimals() {
    }

    /** The value of {@code t}, or NaN when {@code t} is not a strict decimal. */
    public static double parse(String t) {
        int n = t.length();
        int i = 0;
        if (i < n && (t.charAt(i) == '+' || t.charAt(i) == '-')) {
            i++;
        }
        if (t.startsWith("Infinity", i) && i + 8 == n) {
            return t.charAt(0) == '-' ? Double.NEGATIVE_INFINITY : Double.POSITIVE_INFINITY;
        }
        int digits = 0;
        while (i < n && isDigit(t.charAt(i))) {
            i++;
            digits++;
        }
        if (i < n && t.charAt(i) == '.') {
            i++;
            while (i < n && isDigit(t.charAt(i))) {
                i++;
                digits++;
            }
        }
        if (digits == 0) {
            return Double.NaN;
        }
        if (i < n && (t.charAt(i) == 'e' || t.charAt(i) == 'E')) {
            i++;
            if (i < n && (t.charAt(i) == '+' || t.charAt(i) == '-')) {
                i++;
            }
            int e = 0;
            while (i < n && isDigit(t.charAt(i))) {
                i++;
                e++;
            }
            if (e == 0) {
                return Double.NaN;
            }
        }
        return i == n ? Double.parseDouble(t) : Double.NaN;
    }

    /**
     * A whole number of ASCII digits (no sign) that fits an {@code int}, or -1.
     */
    public static int parseCount(String t) {
        if (t.isEmpty() || t.length() > 10) {
            return -1;
        }
        long v = 0;
        for (int i = 0; i < t.length(); i++) {
            char c = t.charAt(i);
            if (!isDigit(c)) {
                return -1;
            }
            v = v * 10 + (c - '0');
        }
        return v > Integer.MAX_VALUE ? -1 : (int) v;
    }

    private static boolean isDigit(char c) {
        return c >= '0' && c <= '9';
    }
}
