package io.github.qualmdp.export;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.QNode;
import io.github.qualmdp.qtree.QState;

import java.io.File;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A Q-tree 150 tests deep (a chain: {@code x <= t_i} is leaf i, else the next test) becomes
 * functions of at most {@link TreeCode#MAX_DEPTH} tests each, so Python (which refuses 100 nested
 * blocks) runs it, and it answers as the brute-force reference: leaf i is the first threshold that
 * is not below x.
 */
class DeepTreeTest {
    static final int DEPTH = 150;

    static PolicyProgram chain(double[] t) {
        QNode n = leaf(t.length);
        for (int i = t.length - 1; i >= 0; i--) {
            n = new QNode.Split(0, t[i], leaf(i), n);
        }
        int[] table = new int[t.length + 1];
        for (int i = 0; i < table.length; i++) {
            table[i] = i % 3;
        }
        return new PolicyProgram("chain.json", "0".repeat(64), "test", "qualitative",
                List.of(new PolicyProgram.Input("x", PolicyProgram.Kind.BOUNDED, 0, 1000, new double[0], List.of())),
                n, new int[0], new int[] {t.length + 1}, table, List.of("a", "b", "c"));
    }

    static QNode leaf(int id) {
        return new QNode.Leaf(new QState(id, QState.nameOf(id), new Box(new double[] {0}, new double[] {1000}), 0, 1));
    }

    @Test
    void aDeepTreeIsSplitIntoFunctionsAndAnswersAsTheReference(@TempDir Path dir) throws Exception {
        double[] t = new double[DEPTH];
        for (int i = 0; i < DEPTH; i++) {
            t[i] = 1 + i * 6.1 + 0.1 / (i + 1);
        }
        PolicyProgram p = chain(t);
        String py = new PythonSource().write(p, "chain");
        long functions = py.lines().filter(l -> l.startsWith("def _q")).count();
        assertEquals(DEPTH / TreeCode.MAX_DEPTH, functions, "one function per " + TreeCode.MAX_DEPTH + " tests");
        assertTrue(py.lines().mapToInt(l -> l.length() - l.stripLeading().length()).max().orElse(0)
                <= 4 * (TreeCode.MAX_DEPTH + 2), "bounded nesting");
        assumeTrue(onPath("python3"), "no python3 on the PATH");
        Files.writeString(dir.resolve("chain.py"), py);
        List<String> xs = new ArrayList<>();
        List<String> expected = new ArrayList<>();
        for (double x : new double[] {0, 1000, t[0], Math.nextUp(t[0]), t[DEPTH - 1], Math.nextUp(t[DEPTH - 1]),
            t[77], Math.nextDown(t[77]), Math.nextUp(t[77]), 500.5}) {
            xs.add(Double.toString(x));
            int leaf = 0;
            while (leaf < DEPTH && !(x <= t[leaf])) {
                leaf++;
            }
            expected.add(List.of("a", "b", "c").get(leaf % 3));
        }
        Files.writeString(dir.resolve("run.py"), "import chain, sys\nfor x in sys.argv[1:]:\n"
                + "    print(chain.action({'x': float(x)}))\n");
        List<String> cmd = new ArrayList<>(List.of("python3", "run.py"));
        cmd.addAll(xs);
        Path out = dir.resolve("out.txt");
        Process proc = new ProcessBuilder(cmd).directory(dir.toFile()).redirectErrorStream(true)
                .redirectOutput(out.toFile()).start();
        assertTrue(proc.waitFor(60, TimeUnit.SECONDS));
        assertEquals(expected, Files.readAllLines(out));
    }

    static boolean onPath(String tool) {
        for (String d : System.getenv().getOrDefault("PATH", "").split(File.pathSeparator)) {
            if (Files.isExecutable(Path.of(d, tool))) {
                return true;
            }
        }
        return false;
    }
}
