package io.github.qualmdp.files;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.junit.jupiter.api.Test;

class DecimalsTest {
    @Test
    void decimalsAreWhatJavaReadsAndNothingElse() {
        for (String ok : List.of("0", "-0", "+3", "1.5", ".5", "5.", "-2e-3", "1E+10", "123456789012345678901234567890",
                "4.9e-324", "1e400", "-1e400")) {
            assertEquals(Double.parseDouble(ok), Decimals.parse(ok), ok);
        }
        assertEquals(Double.POSITIVE_INFINITY, Decimals.parse("+Infinity"));
        assertEquals(Double.NEGATIVE_INFINITY, Decimals.parse("-Infinity"));
        for (String bad : List.of("0x10", "0x1p2", "10d", "1D", "1F", "NaN", "Inf", "infinity", " 1", "1 ", "1e+", "--1",
                "1,5", "", ".", "e5", "\u0663")) {
            assertTrue(Double.isNaN(Decimals.parse(bad)), bad);
        }
    }

    @Test
    void countsAreAsciiDigitsThatFitAnInt() {
        assertEquals(0, Decimals.parseCount("0"));
        assertEquals(1_000_000, Decimals.parseCount("1000000"));
        assertEquals(Integer.MAX_VALUE, Decimals.parseCount("2147483647"));
        for (String bad : List.of("", "+3", "-1", "2147483648", "99999999999", "1e3", "3.0", " 3", "\u0663")) {
            assertEquals(-1, Decimals.parseCount(bad), bad);
        }
    }
}
