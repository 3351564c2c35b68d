package io.github.qualmdp.cli;

import org.junit.jupiter.api.Test;

import java.io.PrintWriter;
import java.io.StringWriter;

import io.github.qualmdp.mdp.FlatMdp;
import picocli.CommandLine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** {@code qualmdp bench vi} runs on a small grid and prints its figures; the grid rows are right. */
class BenchViCommandTest {
    @Test
    void smallRunPrintsBothParts() {
        CommandLine cl = Cli.commandLine();
        StringWriter out = new StringWriter();
        cl.setOut(new PrintWriter(out));
        int rc = cl.execute("bench", "vi", "--grid-side", "20", "--repeat", "3", "--max-seconds", "1");
        assertEquals(0, rc, out.toString());
        String s = out.toString();
        assertTrue(s.contains("grid 20x20: 400 states"), s);
        assertTrue(s.contains("sweep/bound"), s);
        assertTrue(s.contains("same values and policy: true"), s);
        assertTrue(s.contains("400 states (Q 100 x boundX 2 x boundY 2)"), s);
    }

    @Test
    void badGridIsBadInput() {
        assertEquals(Cli.BAD_INPUT, Cli.commandLine().execute("bench", "vi", "--grid-side", "1"));
    }

    @Test
    void gridMovesAsSpecified() {
        FlatMdp g = BenchViCommand.buildGrid(3);
        // corner (0,0) = state 0, action right (0): 0.8 to (1,0) = state 1; up 0.1 to state 3; down blocked: stays
        assertEquals(0.8, g.probability(0, 0, 1), 1e-15);
        assertEquals(0.1, g.probability(0, 0, 3), 1e-15);
        assertEquals(0.1, g.probability(0, 0, 0), 1e-15);
        // centre (1,1) = state 4, action up (2): 0.8 to state 7, 0.1 to 5 and to 3
        assertEquals(0.8, g.probability(4, 2, 7), 1e-15);
        assertEquals(0.1, g.probability(4, 2, 5), 1e-15);
        assertEquals(0.1, g.probability(4, 2, 3), 1e-15);
    }
}
