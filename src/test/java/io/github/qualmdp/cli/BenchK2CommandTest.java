package io.github.qualmdp.cli;

import org.junit.jupiter.api.Test;

import java.io.PrintWriter;
import java.io.StringWriter;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** {@code qualmdp bench k2} runs both searches and reports identical structures (no timing asserted). */
class BenchK2CommandTest {
    @Test
    void smallBenchRunsAndFindsIdenticalStructures() {
        var cl = Cli.commandLine();
        StringWriter out = new StringWriter();
        cl.setOut(new PrintWriter(out));
        int code = cl.execute("bench", "k2", "--rows", "5000", "--repeat", "1");
        assertEquals(0, code, out.toString());
        assertTrue(out.toString().contains("identical"), out.toString());
        assertTrue(out.toString().contains("Q_t1 <- Q_t"), out.toString());
    }
}
