package io.github.qualmdp.data;

import java.math.BigInteger;

/**
 * Writes a finite double as the shortest decimal that reads back as the same double (among the
 * shortest, the one closest to it), in plain notation without an exponent: {@code 3}, {@code -0.5},
 * {@code 0.000012345}, {@code 100000000000000000000}; {@code -0.0} is {@code -0}. This is what Weka's
 * ArffSaver prints with enough decimal places (its DecimalFormat starts from {@code Double.toString}'s
 * digits), and what {@code Double.parseDouble} and Weka's {@code ArffLoader} read back bit for bit.
 *
 * <p>The digits come from R. Giulietti's Schubfach algorithm ("The Schubfach way to render
 * doubles", 2020; the one {@code Double.toString} uses since Java 19): one 64 x 126-bit product per
 * bound with a table of 10^-k computed here with {@link BigInteger}, no loops over digits, no
 * allocation. Java 17's {@code Double.toString} is sometimes one digit longer than the shortest; then
 * the two differ, and both read back exactly. Subnormals below 1e-321 keep at least two digits
 * ({@code 4.9E-324}), as in Java 19's {@code Double.toString}.
 */
final class ShortestDecimal {
    /** Longest output: sign, 309 integer digits or "0." and 323 zeros and 17 digits. */
    static final int MAX_CHARS = 345;

    private static final int P = 53;
    private static final int Q_MIN = -1074;
    private static final long C_MIN = 1L << (P - 1);
    private static final long C_TINY = 3;
    private static final int K_MIN = -324;
    private static final int K_MAX = 292;
    private static final long MASK_63 = (1L << 63) - 1;
    private static final long T_MASK = (1L << (P - 1)) - 1;
    private static final int BQ_MASK = (1 << 11) - 1;
    /** g(k) = floor(10^-k 2^(125 - floor(-k log2 10))) + 1, split into its high and low 63 bits. */
    private static final long[] G = table();

    private ShortestDecimal() {
    }

    private static long[] table() {
        long[] g = new long[2 * (K_MAX - K_MIN + 1)];
        BigInteger ten = BigInteger.TEN;
        for (int k = K_MIN; k <= K_MAX; k++) {
            int r = flog2pow10(-k);
            int shift = 125 - r;
            BigInteger v;
            if (k <= 0) {
                BigInteger p = ten.pow(-k);
                v = shift >= 0 ? p.shiftLeft(shift) : p.shiftRight(-shift);
            } else {
                v = BigInteger.ONE.shiftLeft(shift).divide(ten.pow(k));
            }
            v = v.add(BigInteger.ONE);
            if (v.bitLength() != 126) {
                throw new AssertionError("g(" + k + ") has " + v.bitLength() + " bits");
            }
            g[2 * (k - K_MIN)] = v.shiftRight(63).longValue();
            g[2 * (k - K_MIN) + 1] = v.longValue() & MASK_63;
        }
        return g;
    }

    /** High 63 bits of the 126-bit approximation of 10^-k, for k in [-324, 292]. */
    static long g1(int k) {
        return G[2 * (k - K_MIN)];
    }

    /** Low 63 bits of the 126-bit approximation of 10^-k (see {@link #g1}). */
    static long g0(int k) {
        return G[2 * (k - K_MIN) + 1];
    }

    /** floor(e log10 2), for |e| <= 5456721. */
    static int flog10pow2(int e) {
        return (int) (e * 661_971_961_083L >> 41);
    }

    /** floor(log10(3/4 2^e)), for |e| <= 2^20. */
    static int flog10threeQuartersPow2(int e) {
        return (int) (e * 661_971_961_083L + -274_743_187_321L >> 41);
    }

    /** floor(e log2 10), for |e| <= 1838394. */
    static int flog2pow10(int e) {
        return (int) (e * 913_124_641_741L >> 38);
    }

    /**
     * Writes {@code v} at {@code buf[pos]} (ASCII) and returns the position after it; {@code buf}
     * must have {@link #MAX_CHARS} bytes free.
     *
     * @throws IllegalArgumentException for NaN and infinities
     */
    static int write(double v, byte[] buf, int pos) {
        long bits = Double.doubleToRawLongBits(v);
        long t = bits & T_MASK;
        int bq = (int) (bits >>> (P - 1)) & BQ_MASK;
        if (bq == BQ_MASK) {
            throw new IllegalArgumentException("not a finite number: " + v);
        }
        if (bits < 0) {
            buf[pos++] = '-';
        }
        if (bq != 0) {
            int mq = -Q_MIN + 1 - bq;
            long c = C_MIN | t;
            if (0 < mq && mq < P) {
                long f = c >> mq;
                if (f << mq == c) {
                    return chars(f, 0, buf, pos);
                }
            }
            return decimal(-mq, c, 0, buf, pos);
        }
        if (t != 0) {
            return t < C_TINY ? decimal(Q_MIN, 10 * t, -1, buf, pos) : decimal(Q_MIN, t, 0, buf, pos);
        }
        buf[pos++] = '0';
        return pos;
    }

    /**
     * The last numbers written, by their bits (direct-mapped, 512 entries of up to 32 characters):
     * a log repeats most of its numbers soon (a row's state at t+1 is the next row's state at t),
     * and copying the digits is cheaper than finding them again. Not thread-safe.
     */
    static final class Cache {
        private static final int SLOTS = 512;
        private static final int WIDTH = 32;
        private final long[] key = new long[SLOTS];
        private final int[] len = new int[SLOTS];
        private final byte[] text = new byte[SLOTS * WIDTH];

        /** As {@link ShortestDecimal#write}, through the cache. */
        int write(double v, byte[] buf, int pos) {
            long bits = Double.doubleToRawLongBits(v);
            int h = (int) (bits ^ bits >>> 21 ^ bits >>> 42) & (SLOTS - 1);
            int n = len[h];
            if (n > 0 && key[h] == bits) {
                System.arraycopy(text, h * WIDTH, buf, pos, n);
                return pos + n;
            }
            int end = ShortestDecimal.write(v, buf, pos);
            if (end - pos <= WIDTH) {
                key[h] = bits;
                len[h] = end - pos;
                System.arraycopy(buf, pos, text, h * WIDTH, end - pos);
            }
            return end;
        }
    }

    /** {@code v} as a string (for messages and tests). */
    static String toString(double v) {
        byte[] b = new byte[MAX_CHARS];
        int n = write(v, b, 0);
        return new String(b, 0, n, java.nio.charset.StandardCharsets.ISO_8859_1);
    }

    /** Digits of c 2^q (times 10^dk): the shortest decimal in the rounding interval, closest to it. */
    private static int decimal(int q, long c, int dk, byte[] buf, int pos) {
        int out = (int) c & 1;
        long cb = c << 2;
        long cbr = cb + 2;
        long cbl;
        int k;
        if (c != C_MIN || q == Q_MIN) {
            cbl = cb - 2;
            k = flog10pow2(q);
        } else {
            cbl = cb - 1;
            k = flog10threeQuartersPow2(q);
        }
        int h = q + flog2pow10(-k) + 2;
        int gi = 2 * (k - K_MIN);
        long g1 = G[gi];
        long g0 = G[gi + 1];
        long vb = rop(g1, g0, cb << h);
        long vbl = rop(g1, g0, cbl << h);
        long vbr = rop(g1, g0, cbr << h);
        long s = vb >> 2;
        if (s >= 100) {
            long sp10 = 10 * Math.multiplyHigh(s, 115_292_150_460_684_698L << 4);
            long tp10 = sp10 + 10;
            boolean upin = vbl + out <= sp10 << 2;
            boolean wpin = (tp10 << 2) + out <= vbr;
            if (upin != wpin) {
                return chars(upin ? sp10 : tp10, k, buf, pos);
            }
        }
        long tt = s + 1;
        boolean uin = vbl + out <= s << 2;
        boolean win = (tt << 2) + out <= vbr;
        if (uin != win) {
            return chars(uin ? s : tt, k + dk, buf, pos);
        }
        long cmp = vb - (s + tt << 1);
        return chars(cmp < 0 || cmp == 0 && (s & 1) == 0 ? s : tt, k + dk, buf, pos);
    }

    /** floor(g cp / 2^127), its lowest bit set when the remainder is not zero (round to odd). */
    private static long rop(long g1, long g0, long cp) {
        long x1 = Math.multiplyHigh(g0, cp);
        long y0 = g1 * cp;
        long y1 = Math.multiplyHigh(g1, cp);
        long z = (y0 >>> 1) + x1;
        long vbp = y1 + (z >>> 63);
        return vbp | (z & MASK_63) + MASK_63 >>> 63;
    }

    /** Writes f 10^e in plain notation, f > 0. */
    private static int chars(long f, int e, byte[] buf, int pos) {
        long q;
        while (f == (q = f / 10) * 10) {
            f = q;
            e++;
        }
        int n = digits(f);
        int point = n + e; // digits before the decimal point
        if (e >= 0) {
            pos = putDigits(f, n, buf, pos);
            for (int i = 0; i < e; i++) {
                buf[pos++] = '0';
            }
            return pos;
        }
        if (point > 0) {
            // d.ddd: write all digits, then open a gap for the point
            int start = pos;
            pos = putDigits(f, n, buf, pos);
            System.arraycopy(buf, start + point, buf, start + point + 1, n - point);
            buf[start + point] = '.';
            return pos + 1;
        }
        buf[pos++] = '0';
        buf[pos++] = '.';
        for (int i = point; i < 0; i++) {
            buf[pos++] = '0';
        }
        return putDigits(f, n, buf, pos);
    }

    /** "00" "01" … "99". */
    private static final byte[] PAIRS = new byte[200];
    /** 10^i. */
    private static final long[] POW10 = new long[19];

    static {
        for (int i = 0; i < 100; i++) {
            PAIRS[2 * i] = (byte) ('0' + i / 10);
            PAIRS[2 * i + 1] = (byte) ('0' + i % 10);
        }
        POW10[0] = 1;
        for (int i = 1; i < POW10.length; i++) {
            POW10[i] = POW10[i - 1] * 10;
        }
    }

    /** The n digits of f at buf[pos..pos+n), two at a time, the low eight in int arithmetic. */
    private static int putDigits(long f, int n, byte[] buf, int pos) {
        int end = pos + n;
        int i = end;
        while (f > Integer.MAX_VALUE) {
            long q = f / 100_000_000;
            int low = (int) (f - q * 100_000_000);
            for (int k = 0; k < 4; k++) {
                int q2 = low / 100;
                int r = low - q2 * 100;
                buf[--i] = PAIRS[2 * r + 1];
                buf[--i] = PAIRS[2 * r];
                low = q2;
            }
            f = q;
        }
        int v = (int) f;
        while (v >= 100) {
            int q2 = v / 100;
            int r = v - q2 * 100;
            buf[--i] = PAIRS[2 * r + 1];
            buf[--i] = PAIRS[2 * r];
            v = q2;
        }
        if (v >= 10) {
            buf[--i] = PAIRS[2 * v + 1];
            buf[--i] = PAIRS[2 * v];
        } else {
            buf[--i] = (byte) ('0' + v);
        }
        return end;
    }

    /** Number of decimal digits of f > 0. */
    private static int digits(long f) {
        int n = ((64 - Long.numberOfLeadingZeros(f)) * 1233) >>> 12; // about log10(f)
        return n < POW10.length && f >= POW10[n] ? n + 1 : Math.max(1, n);
    }
}
