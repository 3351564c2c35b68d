package io.github.qualmdp.data;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

/** The strict number parser against Double.parseDouble, bit for bit. */
class StrictNumbersTest {
    private static void same(String s) {
        double ours = StrictNumbers.parse(s);
        assertEquals(Double.doubleToRawLongBits(Double.parseDouble(s)), Double.doubleToRawLongBits(ours), s);
    }

    @Test
    void agreesWithJavaOnShortestDecimalsAndRandomDigitStrings() {
        SplittableRandom r = new SplittableRandom(7);
        for (int i = 0; i < 100_000; i++) {
            double v = switch (i % 4) {
                case 0 -> r.nextDouble() * 10;
                case 1 -> Double.longBitsToDouble(r.nextLong() & 0x7fefffffffffffffL);
                case 2 -> Math.scalb(r.nextDouble(), r.nextInt(-60, 60));
                default -> r.nextDouble() * 1e-5;
            };
            same(ShortestDecimal.toString(v));
            same(Double.toString(-v));
            // 16 to 18 random digits with a random exponent: most take the bracketing path
            StringBuilder d = new StringBuilder();
            int n = 16 + r.nextInt(3);
            d.append(1 + r.nextInt(9));
            for (int k = 1; k < n; k++) {
                d.append(r.nextInt(10));
            }
            same(d + "e" + (r.nextInt(-320, 300)));
            same("0." + d);
            same(d.substring(0, 3) + "." + d.substring(3));
        }
    }

    @Test
    void halfwayAndBoundaryCases() {
        // exact halfway between two doubles: 2^53 + 1, and numbers near the normal range's ends
        for (String s : List.of("9007199254740993", "9007199254740995", "4503599627370496.5", "4503599627370497.5",
                "2.2250738585072011e-308", "2.2250738585072014e-308", "1.7976931348623157e308", "1.7976931348623158e308",
                "4.9e-324", "2.4703282292062328e-324", "123456789012345678", "999999999999999999", "1e23", "8.41e21",
                "0.000000000000000000000000001", "5e-310", "1.00000000000000011102230246251565404236316680908203125",
                "1.00000000000000011102230246251565404236316680908203124", "7.2057594037927933e16")) {
            same(s);
            same("-" + s);
        }
    }

    @Test
    void rejectsWhatIsNotAPlainDecimal() {
        for (String s : List.of("", "+", "-", ".", "e1", "1e", "1e+", "0x10", "0x1p2", "10d", "1f", "1L", "Infinity",
                "NaN", "1_000", " 1", "1 ", "1,5", "1.2.3", "--1", "+-1", "١", "1e1.5")) {
            assertTrue(Double.isNaN(StrictNumbers.parse(s)), s);
        }
        assertTrue(Double.isInfinite(StrictNumbers.parse("1e400")));
        assertEquals(0.0, StrictNumbers.parse("1e-400"));
        assertEquals(Double.doubleToRawLongBits(-0.0), Double.doubleToRawLongBits(StrictNumbers.parse("-0.000")));
    }
}
