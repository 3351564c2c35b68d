package io.github.qualmdp.data;

import java.nio.charset.StandardCharsets;

/**
 * The numbers a log may hold: plain decimals with an optional exponent,
 * {@code [+-]? (digits [. digits?] | . digits) ([eE] [+-]? digits)?}, finite. Not accepted: hex
 * ({@code 0x1p2}), type suffixes ({@code 10d}, {@code 1f}), {@code Infinity}, {@code NaN}, inner
 * spaces, a decimal comma. Values of up to 15 significant digits with a small exponent are
 * converted exactly without allocation; the rest through {@link Double#parseDouble}.
 */
final class StrictNumbers {
    private static final double[] POW10 = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12,
        1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

    /** Marks a token that is not a number (NaN is never a result of a valid token). */
    static final double NOT_A_NUMBER = Double.NaN;

    private StrictNumbers() {
    }

    /**
     * The value of {@code b[off..off+len)}: {@link #NOT_A_NUMBER} when it is not a strict number,
     * an infinity when it is one beyond the double range.
     */
    static double parse(byte[] b, int off, int len) {
        int i = off;
        int end = off + len;
        if (i == end) {
            return NOT_A_NUMBER;
        }
        boolean negative = false;
        if (b[i] == '+' || b[i] == '-') {
            negative = b[i] == '-';
            i++;
        }
        long mantissa = 0;
        int significant = 0;
        int digits = 0;
        int exp10 = 0;
        boolean overflow = false;
        for (; i < end && isDigit(b[i]); i++) {
            digits++;
            if (mantissa != 0 || b[i] != '0') {
                if (significant < 19) {
                    mantissa = mantissa * 10 + (b[i] - '0');
                } else {
                    exp10++;
                    overflow |= b[i] != '0';
                }
                significant++;
            }
        }
        if (i < end && b[i] == '.') {
            i++;
            for (; i < end && isDigit(b[i]); i++) {
                digits++;
                if (mantissa != 0 || b[i] != '0') {
                    if (significant < 19) {
                        mantissa = mantissa * 10 + (b[i] - '0');
                        exp10--;
                    } else {
                        overflow |= b[i] != '0';
                    }
                    significant++;
                } else {
                    exp10--;
                }
            }
        }
        if (digits == 0) {
            return NOT_A_NUMBER;
        }
        if (i < end && (b[i] == 'e' || b[i] == 'E')) {
            i++;
            boolean expNegative = false;
            if (i < end && (b[i] == '+' || b[i] == '-')) {
                expNegative = b[i] == '-';
                i++;
            }
            int start = i;
            int e = 0;
            for (; i < end && isDigit(b[i]); i++) {
                if (e < 100_000) {
                    e = e * 10 + (b[i] - '0');
                }
            }
            if (i == start) {
                return NOT_A_NUMBER;
            }
            exp10 += expNegative ? -e : e;
        }
        if (i != end) {
            return NOT_A_NUMBER;
        }
        double v;
        if (mantissa == 0) {
            v = 0;
        } else if (!overflow && significant <= 15 && exp10 >= -22 && exp10 <= 22) {
            // both factors are exact doubles, so one rounding: the correctly rounded result
            v = exp10 >= 0 ? mantissa * POW10[exp10] : mantissa / POW10[-exp10];
        } else {
            v = Math.abs(Double.parseDouble(new String(b, off, len, StandardCharsets.ISO_8859_1)));
        }
        return negative ? -v : v;
    }

    private static boolean isDigit(byte c) {
        return c >= '0' && c <= '9';
    }

    /** {@link #parse(byte[], int, int)} of a string, which must be ASCII to be a number. */
    static double parse(String s) {
        byte[] b = s.getBytes(StandardCharsets.UTF_8);
        return parse(b, 0, b.length);
    }
}
