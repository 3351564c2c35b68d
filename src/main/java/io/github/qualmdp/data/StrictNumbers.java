package io.github.qualmdp.data;

import java.nio.charset.StandardCharsets;

/**
 * The numbers a log may hold: plain decimals with an optional exponent,
 * {@code [+-]? (digits [. digits?] | . digits) ([eE] [+-]? digits)?}, finite. Not accepted: hex
 * ({@code 0x1p2}), type suffixes ({@code 10d}, {@code 1f}), {@code Infinity}, {@code NaN}, inner
 * spaces, a decimal comma. Conversion is correctly rounded: up to 15 significant digits with a
 * small exponent by one exact double operation; up to 18 digits by bracketing the product of the
 * digits and a 126-bit approximation of the power of ten from above and below (the shortest-decimal
 * table of {@link ShortestDecimal}) and keeping the double when both round to it, which fails only
 * within 2^-125 of a rounding boundary; everything else through {@link Double#parseDouble}.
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
        int d;
        for (; i < end && (d = b[i] - '0') >= 0 && d <= 9; i++) {
            digits++;
            if (significant < 18) {
                // leading zeros leave the mantissa 0 and are not significant
                mantissa = mantissa * 10 + d;
                significant += mantissa == 0 ? 0 : 1;
            } else {
                exp10++;
                overflow |= d != 0;
            }
        }
        if (i < end && b[i] == '.') {
            i++;
            for (; i < end && (d = b[i] - '0') >= 0 && d <= 9; i++) {
                digits++;
                if (significant < 18) {
                    mantissa = mantissa * 10 + d;
                    significant += mantissa == 0 ? 0 : 1;
                    exp10--;
                } else {
                    overflow |= d != 0;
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
            v = overflow ? Double.NaN : bracketed(mantissa, exp10);
            if (Double.isNaN(v)) {
                v = Math.abs(Double.parseDouble(new String(b, off, len, StandardCharsets.ISO_8859_1)));
            }
        }
        return negative ? -v : v;
    }

    /**
     * The double nearest to {@code w 10^q} (w > 0), or NaN when this method cannot tell: with
     * 10^q = G 2^(r - 125) for the 126-bit G of the table (G - 1 <= exact < G), the products of
     * the normalized w with G - 1 and with G bracket the exact one; if both round to the same
     * normal double, so does the exact value (rounding is monotonic).
     */
    static double bracketed(long w, int q) {
        if (q < -292 || q > 308) {
            return Double.NaN;
        }
        int k = -q;
        long g1 = ShortestDecimal.g1(k);
        long g0 = ShortestDecimal.g0(k);
        int r = ShortestDecimal.flog2pow10(q);
        int lz = Long.numberOfLeadingZeros(w);
        long wn = w << lz;
        // P = wn (g1 2^63 + g0 - 1), as three 64-bit words p2 p1 p0
        long g0m = g0 - 1;
        long g1m = g1;
        if (g0m < 0) {
            g0m = Long.MAX_VALUE;
            g1m--;
        }
        long ahi = unsignedMultiplyHigh(wn, g1m);
        long alo = wn * g1m;
        long bhi = unsignedMultiplyHigh(wn, g0m);
        long blo = wn * g0m;
        long p0 = ((alo & 1) << 63) + blo;
        long c0 = Long.compareUnsigned(p0, blo) < 0 ? 1 : 0;
        long mid = ((ahi & 1) << 63) | (alo >>> 1);
        long p1 = mid + bhi;
        long c1 = Long.compareUnsigned(p1, mid) < 0 ? 1 : 0;
        long p1c = p1 + c0;
        c1 += Long.compareUnsigned(p1c, p1) < 0 ? 1 : 0;
        long p2 = (ahi >>> 1) + c1;
        // E: value = P 2^(r - 125 - lz)
        int e = r - 125 - lz;
        double lo = round(p2, p1c, p0, e);
        // the upper bracket: P + wn
        long q0 = p0 + wn;
        long d0 = Long.compareUnsigned(q0, p0) < 0 ? 1 : 0;
        long q1 = p1c + d0;
        long d1 = d0 == 1 && q1 == 0 ? 1 : 0;
        double hi = round(p2 + d1, q1, q0, e);
        return lo == hi ? lo : Double.NaN;
    }

    /** p2 2^128 + p1 2^64 + p0, times 2^e, rounded half to even to a normal double; NaN otherwise. */
    private static double round(long p2, long p1, long p0, int e) {
        int top = 63 - Long.numberOfLeadingZeros(p2);
        if (top < 54) {
            return Double.NaN;
        }
        int shift = top - 52;
        long m = p2 >>> shift;
        long roundBit = (p2 >>> (shift - 1)) & 1;
        boolean sticky = (p2 & ((1L << (shift - 1)) - 1)) != 0 || p1 != 0 || p0 != 0;
        if (roundBit == 1 && (sticky || (m & 1) == 1)) {
            m++;
            if (m == 1L << 53) {
                m >>>= 1;
                shift++;
            }
        }
        int exp = e + 128 + shift; // value = m 2^exp, m in [2^52, 2^53)
        int biased = exp + 52 + 1023;
        if (biased < 1 || biased > 2046) {
            return Double.NaN;
        }
        return Double.longBitsToDouble(((long) biased << 52) | (m & ((1L << 52) - 1)));
    }

    private static long unsignedMultiplyHigh(long a, long b) {
        return Math.multiplyHigh(a, b) + ((a >> 63) & b) + ((b >> 63) & a);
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
