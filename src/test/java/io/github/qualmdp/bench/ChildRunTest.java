package io.github.qualmdp.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

/** How a bench command words this build's CPU against the baseline's. */
class ChildRunTest {
    @Test
    void cpuAgainstSaysLessOrMoreAsTheRatioFalls() {
        assertEquals("1.25x less CPU (80.0% of the baseline's)", ChildRun.cpuAgainst(8, 10));
        assertEquals("1.17x more CPU (116.6% of the baseline's)", ChildRun.cpuAgainst(14.80, 12.69));
        assertEquals("1.00x less CPU (100.0% of the baseline's)", ChildRun.cpuAgainst(3, 3));
    }
}
