package io.github.qualmdp.data;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.math.BigDecimal;
import java.math.MathContext;
import java.math.RoundingMode;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

class ShortestDecimalTest {
    /** Java's Double.toString digits in plain notation: what Weka's ArffSaver prints. */
    static String jdkPlain(double v) {
        if (v == 0) {
            return 1 / v < 0 ? "-0" : "0";
        }
        return new BigDecimal(Double.toString(v)).stripTrailingZeros().toPlainString();
    }

    private static int significantDigits(String plain) {
        BigDecimal b = new BigDecimal(plain);
        return b.signum() == 0 ? 1 : b.stripTrailingZeros().precision();
    }

    /** Reads back exactly, is no longer than Java's digits, and no decimal one digit shorter reads back. */
    private static boolean check(double v) {
        return check(v, true);
    }

    private static boolean check(double v, boolean thorough) {
        String s = ShortestDecimal.toString(v);
        assertEquals(Double.doubleToRawLongBits(v), Double.doubleToRawLongBits(Double.parseDouble(s)), s);
        assertTrue(!s.contains("E") && !s.contains("e"), s);
        String jdk = jdkPlain(v);
        int n = significantDigits(s);
        // subnormals below 1e-321 keep two digits (4.9E-324, 7.9E-323), as Double.toString does since Java 19
        boolean tiny = Math.abs(v) < 1e-321;
        assertTrue(tiny || n <= significantDigits(jdk), s + " longer than " + jdk);
        if (thorough && n > 1 && !tiny) {
            BigDecimal exact = new BigDecimal(v);
            MathContext shorter = new MathContext(n - 1, RoundingMode.FLOOR);
            BigDecimal lo = exact.round(shorter);
            BigDecimal hi = exact.round(new MathContext(n - 1, RoundingMode.CEILING));
            assertNotEquals(v, lo.doubleValue(), "a shorter decimal " + lo + " reads back as " + s);
            assertNotEquals(v, hi.doubleValue(), "a shorter decimal " + hi + " reads back as " + s);
        }
        return s.equals(jdk);
    }

    @Test
    void specialValuesAndBoundaries() {
        double[] vs = {0.0, -0.0, 1, -1, 0.5, 0.1, 0.2, 0.3, 0.1 + 0.2, 1e7, 1e-3, 9.999999999999998, 123456.78901234567,
                Double.MIN_VALUE, -Double.MIN_VALUE, 2 * Double.MIN_VALUE, 3 * Double.MIN_VALUE, Double.MIN_NORMAL,
                Math.nextDown(Double.MIN_NORMAL), Double.MAX_VALUE, -Double.MAX_VALUE, 1e23, 2e23, 5e-324, 1e22,
                9007199254740992.0, 9007199254740993.0, 4503599627370497.0, 0.012345678901234567, 1e-7, -4.9e-3,
                Math.nextUp(1.0), Math.nextDown(1.0), 2.82879384806159E17, 1.0E-5, 100, 10, -5, 1e21, 1e-300};
        for (double v : vs) {
            check(v);
        }
        assertEquals("3", ShortestDecimal.toString(3.0));
        assertEquals("-0", ShortestDecimal.toString(-0.0));
        assertEquals("0.000012345", ShortestDecimal.toString(1.2345e-5));
        assertEquals("100000000000000000000", ShortestDecimal.toString(1e20));
        assertEquals("0.30000000000000004", ShortestDecimal.toString(0.1 + 0.2));
        assertThrows(IllegalArgumentException.class, () -> ShortestDecimal.toString(Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> ShortestDecimal.toString(Double.NEGATIVE_INFINITY));
    }

    @Test
    void everyPowerOfTwoAndOfTenAndTheirNeighbours() {
        for (int e = -1074; e <= 1023; e++) {
            double v = Math.scalb(1.0, e);
            check(v);
            check(Math.nextUp(v));
            if (v > Double.MIN_VALUE) {
                check(Math.nextDown(v));
            }
        }
        for (int e = -323; e <= 308; e++) {
            double v = Double.parseDouble("1e" + e);
            check(v);
            check(Math.nextUp(v));
            check(Math.nextDown(v));
        }
    }

    @Test
    void randomBitPatternsAndCoordinatesReadBackAndAreShortest() {
        SplittableRandom r = new SplittableRandom(42);
        int same = 0;
        int n = 25_000;
        for (int i = 0; i < n; i++) {
            double v = Double.longBitsToDouble(r.nextLong());
            boolean thorough = i % 8 == 0;
            if (Double.isFinite(v)) {
                same += check(v, thorough) ? 1 : 0;
            } else {
                same++;
            }
            same += check(r.nextDouble() * 10, thorough) ? 1 : 0;
            same += check(r.nextInt(1_000_000) / 1000.0, thorough) ? 1 : 0;
        }
        // Java 17's digits are sometimes one longer than the shortest, rarely
        assertTrue(same > 3 * n * 0.99, same + " of " + 3 * n + " equal to Java's");
    }

    @Test
    void theCacheWritesWhatTheFormatterWrites() {
        ShortestDecimal.Cache cache = new ShortestDecimal.Cache();
        SplittableRandom r = new SplittableRandom(3);
        double[] recent = new double[50];
        byte[] a = new byte[ShortestDecimal.MAX_CHARS];
        byte[] b = new byte[ShortestDecimal.MAX_CHARS];
        for (int i = 0; i < 200_000; i++) {
            double v = r.nextInt(3) == 0 ? recent[r.nextInt(recent.length)]
                    : r.nextBoolean() ? r.nextDouble() * 10 : Double.longBitsToDouble(r.nextLong() & 0x7fefffffffffffffL);
            recent[i % recent.length] = v;
            int n = ShortestDecimal.write(v, a, 0);
            int m = cache.write(v, b, 0);
            assertEquals(new String(a, 0, n, java.nio.charset.StandardCharsets.US_ASCII),
                    new String(b, 0, m, java.nio.charset.StandardCharsets.US_ASCII));
        }
        // -0.0 and 0.0 have other bits, so other texts
        assertEquals(2, cache.write(-0.0, b, 0));
        assertEquals(1, cache.write(0.0, b, 0));
    }

    @Test
    void writesIntoABufferAtAnOffset() {
        byte[] b = new byte[ShortestDecimal.MAX_CHARS + 3];
        b[0] = 'x';
        int end = ShortestDecimal.write(-Double.MIN_VALUE, b, 1);
        assertEquals("x-0." + "0".repeat(323) + "49", new String(b, 0, end, java.nio.charset.StandardCharsets.US_ASCII));
        end = ShortestDecimal.write(-Double.MAX_VALUE, b, 0);
        assertTrue(end <= ShortestDecimal.MAX_CHARS);
    }
}
