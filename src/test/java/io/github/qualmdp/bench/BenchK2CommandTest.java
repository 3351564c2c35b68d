package io.github.qualmdp.bench;

import org.junit.jupiter.api.Test;

import java.io.PrintWriter;
import java.io.StringWriter;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** {@code BenchMain k2} runs both searches and reports identical structures (no timing asserted). */
class BenchK2CommandTest {
    @Test
    void smallBenchRunsAndFindsIdenticalStructures() {
        var cl = BenchMain.commandLine();
        StringWriter out = new StringWriter();
        cl.setOut(new PrintWriter(out));
        int code = cl.execute("k2", "--rows", "5000", "--repeat", "2", "--warmups", "1");
        assertEquals(0, code, out.toString());
        assertTrue(out.toString().contains("identical"), out.toString());
        assertTrue(out.toString().contains("Q_t1 <- Q_t"), out.toString());
        // the search alone, search + CPTs and Weka's whole build, the same runs on both sides
        assertTrue(out.toString().contains("1 warm-up runs and 2 timed runs of each path on both sides"), out.toString());
        assertTrue(out.toString().contains("Weka search+CPT") && out.toString().contains("Weka build"), out.toString());
    }
}
