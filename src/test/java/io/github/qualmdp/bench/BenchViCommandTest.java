package io.github.qualmdp.bench;

import io.github.qualmdp.cli.Cli;

import org.junit.jupiter.api.Test;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;

import org.junit.jupiter.api.io.TempDir;

import io.github.qualmdp.mdp.CsrFiles;
import io.github.qualmdp.mdp.FlatMdp;
import picocli.CommandLine;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** {@code BenchMain vi} runs on a small grid and prints its figures; the grid rows are right. */
class BenchViCommandTest {
    @Test
    void smallRunPrintsBothParts() {
        CommandLine cl = BenchMain.commandLine();
        StringWriter out = new StringWriter();
        cl.setOut(new PrintWriter(out));
        int rc = cl.execute("vi", "--grid-side", "20", "--repeat", "3", "--max-seconds", "1", "--probe-mb", "2",
                "--probe-passes", "2", "--rounds", "1");
        assertEquals(0, rc, out.toString());
        String s = out.toString();
        assertTrue(s.contains("grid 20x20: 400 states"), s);
        assertTrue(s.contains("sweep/bound"), s);
        assertTrue(s.contains("same values and policy: true"), s);
        assertTrue(s.contains("400 states (Q 100 x boundX 2 x boundY 2)"), s);
    }

    @Test
    void theMatrixIsExportedInThePeersFormatAndThePeersOutputIsCompared(@TempDir Path tmp) throws IOException {
        Path dir = tmp.resolve("csr");
        // stand-ins for the compiled C programs: they print one JSON line as the real ones do
        Path stream = script(tmp.resolve("stream.sh"), "{\"bench\": \"stream\", \"read_best\": 10.0, \"read_med\": 9.5}");
        Path csr = script(tmp.resolve("csr.sh"), "{\"peer\": \"c_csr_f64\", \"sweeps\": 7, \"s_per_sweep\": 2.0e-4}");
        StringWriter out = new StringWriter();
        CommandLine cl = BenchMain.commandLine();
        cl.setOut(new PrintWriter(out));
        int rc = cl.execute("vi", "--grid-side", "3", "--repeat", "1", "--max-seconds", "1", "--probe-mb", "1",
                "--probe-passes", "1", "--rounds", "2", "--threads", "1", "--export-csr", dir.toString(),
                "--peer-stream", stream.toString(), "--peer-csr", csr.toString());
        assertEquals(0, rc, out.toString());
        String s = out.toString();
        assertTrue(s.contains("C probe 10.00 / 9.50"), s);
        assertTrue(s.contains("C CSR,  1 thread , round 2: 0.20 ms per sweep (mean of 7)"), s);
        assertTrue(s.contains("Java/C = "), s);
        FlatMdp g = BenchViCommand.buildGrid(3);
        int[] ptr = ints(dir.resolve("indptr.i32"));
        int[] col = ints(dir.resolve("indices.i32"));
        double[] p = CsrFiles.readDoubles(dir.resolve("data.f64"));
        double[] r = CsrFiles.readDoubles(dir.resolve("R.f64"));
        assertEquals(9 * 4 + 1, ptr.length);
        assertEquals(g.nonZeros(), col.length);
        assertEquals(g.nonZeros(), p.length);
        assertEquals(9 * 4, r.length);
        for (int st = 0; st < 9; st++) {
            for (int a = 0; a < 4; a++) {
                int row = st * 4 + a;
                assertArrayEquals(g.successors(st, a), Arrays.copyOfRange(col, ptr[row], ptr[row + 1]));
                assertArrayEquals(g.probabilities(st, a), Arrays.copyOfRange(p, ptr[row], ptr[row + 1]), 0.0);
                assertEquals(g.reward(st), r[row], 0.0);
            }
        }
        // the files exist now: not overwritten without --force (refused for that reason, naming a file)
        BenchHarness.Result again = BenchHarness.run("vi", "--grid-side", "3", "--probe-mb", "1",
                "--export-csr", dir.toString());
        assertEquals(Cli.BAD_INPUT, again.status(), again.err());
        assertTrue(again.err().contains("indptr.i32") && again.err().contains("--force"), again.err());
    }

    /** A user's file of one of the names refuses the export before any work, and no other file is written. */
    @Test
    void anExportIntoAFolderHoldingOneOfItsFilesWritesNothing(@TempDir Path tmp) throws IOException {
        Path dir = Files.createDirectories(tmp.resolve("csr"));
        Files.writeString(dir.resolve("indices.i32"), "mine");
        BenchHarness.Result r = BenchHarness.run("vi", "--grid-side", "3", "--probe-mb", "1", "--export-csr",
                dir.toString());
        assertEquals(Cli.BAD_INPUT, r.status(), r.err());
        assertTrue(r.err().contains(dir.resolve("indices.i32") + ": exists; pass --force"), r.err());
        assertEquals("", r.out(), "refused before the grid is built");
        try (var s = Files.list(dir)) {
            assertEquals(List.of(dir.resolve("indices.i32")), s.toList());
        }
        assertEquals("mine", Files.readString(dir.resolve("indices.i32")));
    }

    @Test
    void aPeerThatIsNotAProgramIsBadInput(@TempDir Path tmp) {
        StringWriter err = new StringWriter();
        CommandLine cl = BenchMain.commandLine();
        cl.setErr(new PrintWriter(err));
        int rc = cl.execute("vi", "--grid-side", "3", "--probe-mb", "1", "--probe-passes", "1",
                "--peer-stream", tmp.resolve("missing").toString());
        assertEquals(Cli.BAD_INPUT, rc);
        assertTrue(err.toString().contains("missing") && err.toString().contains("cannot run"), err.toString());
    }

    private static Path script(Path file, String line) throws IOException {
        Files.writeString(file, "#!/bin/sh\necho '" + line + "'\n");
        assertTrue(file.toFile().setExecutable(true));
        return file;
    }

    private static int[] ints(Path file) throws IOException {
        ByteBuffer b = ByteBuffer.wrap(Files.readAllBytes(file)).order(ByteOrder.LITTLE_ENDIAN);
        int[] v = new int[b.remaining() / 4];
        b.asIntBuffer().get(v);
        return v;
    }

    @Test
    void badGridIsBadInput() {
        assertEquals(Cli.BAD_INPUT, BenchMain.commandLine().execute("vi", "--grid-side", "1"));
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
