package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.TransitionIO;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.qtree.QTree;
import io.github.qualmdp.qtree.QTreeJson;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;


class AbstractCommandTest {
    static final TransitionSchema SCHEMA = new TransitionSchema(List.of(StateVariable.numeric("x"),
            StateVariable.numeric("y"), StateVariable.numeric("z"),
            StateVariable.nominal("b", List.of("lo", "hi"))), List.of("right", "left"));

    static CliHarness.Result run(String... args) {
        return CliHarness.run(args);
    }

    static TransitionDataset log(int n, boolean constantReward) {
        SplittableRandom rnd = new SplittableRandom(4);
        TransitionDataset.Builder b = new TransitionDataset.Builder(SCHEMA, n);
        for (int i = 0; i < n; i++) {
            double x = rnd.nextDouble(10);
            double y = rnd.nextDouble(10);
            double z = rnd.nextDouble(3);
            int a = rnd.nextInt(2);
            double r = constantReward ? 1 : x > 6 && y > 5 ? 10 : 0;
            b.add(new double[] {x, y, z, x < 5 ? 0 : 1}, a, new double[] {x, y, z, x < 5 ? 0 : 1}, r);
        }
        return b.build();
    }

    @Test
    void writesEveryExportAndAReadableQTree(@TempDir Path dir) throws Exception {
        Path data = dir.resolve("log.arff");
        TransitionIO.writeArff(log(3000, false), "log", data, false);
        Path out = dir.resolve("out");
        CliHarness.Result r = run("abstract", "--data", data.toString(), "--reward-vars", "x,y", "--discretize", "z=1,2",
                "--out", out.toString());
        assertEquals(0, r.status(), r.err());
        for (String f : new String[] {"reward.arff", "qualified.arff", "qualified-right.arff", "qualified-left.arff",
            "qtree.txt", "qtree.json"}) {
            assertTrue(Files.isRegularFile(out.resolve(f)), f);
        }
        QTree q = QTreeJson.read(out.resolve("qtree.json"));
        assertEquals(List.of("x", "y"), q.variables());
        assertTrue(q.size() >= 3, q.toString());
        assertTrue(r.out().contains("discretized z into 3 bins"), r.out());
        // the folder is ours now: a second run rewrites it without --force
        assertEquals(0, run("abstract", "--data", data.toString(), "--out", out.toString(), "--j48-pruned").status());
        Path foreign = dir.resolve("foreign");
        Files.createDirectories(foreign);
        Files.writeString(foreign.resolve("notes.txt"), "mine");
        CliHarness.Result refused = run("abstract", "--data", data.toString(), "--out", foreign.toString());
        assertEquals(2, refused.status());
        assertTrue(refused.err().contains("--force"), refused.err());
        assertEquals(0, run("abstract", "--data", data.toString(), "--out", foreign.toString(), "--force").status());
    }

    @Test
    void singleRewardValueGivesOneQState(@TempDir Path dir) {
        Path data = dir.resolve("flat.arff");
        TransitionIO.writeArff(log(200, true), "flat", data, false);
        CliHarness.Result r = run("abstract", "--data", data.toString(), "--out", dir.resolve("o").toString());
        assertEquals(0, r.status(), r.err());
        assertEquals(1, QTreeJson.read(dir.resolve("o/qtree.json")).size());
    }

    /** A simulated world without reward regions: explore, then abstract, gives a single q-state. */
    @Test
    void exploredWorldWithoutRegionsGivesOneQState(@TempDir Path dir) throws Exception {
        Path scenario = Path.of(AbstractCommandTest.class.getResource("/cli/no-regions.json").toURI());
        Path data = dir.resolve("exploration.arff");
        CliHarness.Result explored = run("explore", scenario.toString(), "--out", data.toString());
        assertEquals(0, explored.status(), explored.err());
        assertEquals(1, java.util.Arrays.stream(TransitionIO.read(data).rewards()).distinct().count(),
                "the log should hold one reward value");
        CliHarness.Result r = run("abstract", "--data", data.toString(), "--out", dir.resolve("o").toString());
        assertEquals(0, r.status(), r.err());
        QTree q = QTreeJson.read(dir.resolve("o/qtree.json"));
        assertEquals(1, q.size(), q.toString());
        assertEquals(-1, q.state(0).reward(), 0);
        assertTrue(r.out().contains("Q-tree: 1 q-states"), r.out());
    }

    @Test
    void badInputExitsWithTwoAndAClearMessage(@TempDir Path dir) throws Exception {
        Path data = dir.resolve("log.arff");
        TransitionIO.writeArff(log(300, false), "log", data, false);
        String out = dir.resolve("o").toString();
        assertBad(run("abstract", "--data", data.toString(), "--reward-vars", "x,w", "--out", out), "'w'");
        assertBad(run("abstract", "--data", data.toString(), "--reward-vars", "b", "--out", out), "not numeric");
        assertBad(run("abstract", "--data", data.toString(), "--discretize", "z=3,1", "--out", out), "increase");
        assertBad(run("abstract", "--data", data.toString(), "--discretize", "b=#3", "--out", out), "nominal");
        assertBad(run("abstract", "--data", data.toString(), "--j48-confidence", "1.5", "--out", out), "confidence");
        assertBad(run("abstract", "--data", dir.resolve("none.arff").toString(), "--out", out), "no such file");
        String header = "x_t,y_t,action,x_t1,y_t1,reward";
        assertBad(csv(dir, "noreward.csv", "x_t,y_t,action,x_t1,y_t1", "1,2,right,1,2", out), "reward");
        assertBad(csv(dir, "nonnum.csv", header, "1,2,right,1,2,big", out), "not a number");
        assertBad(csv(dir, "missing.csv", header, "1,,right,1,2,0", out), "missing");
        assertBad(csv(dir, "noaction.csv", "x_t,y_t,x_t1,y_t1,reward", "1,2,1,2,0", out), "action");
        assertBad(csv(dir, "empty.csv", header, "", out), "no data rows");
    }

    /** Issue 13: a discretizer of no variable and a million bins were exit 1; every limit refuses before writing. */
    @Test
    void learningInputsOutsideTheLogOrTheLimitsAreExitTwoBeforeAnyFileIsWritten(@TempDir Path dir) throws Exception {
        Path data = dir.resolve("log.arff");
        TransitionIO.writeArff(log(300, false), "log", data, false);
        Path out = dir.resolve("o");
        for (String cmd : List.of("abstract", "learn")) {
            assertBad(run(cmd, "--data", data.toString(), "--discretize", "foo=#3", "--out", out.toString()),
                    "--discretize foo=#3: 'foo' is not a state variable");
            assertBad(run(cmd, "--data", data.toString(), "--reward-vars", "x,y", "--discretize", "z=#1000000",
                    "--out", out.toString()), "--limit values=N");
            assertBad(run(cmd, "--data", data.toString(), "--discretize", "x=0.3,0.6", "--out", out.toString()),
                    "'x' is a reward variable");
            assertBad(run(cmd, "--data", data.toString(), "--limit", "qstates=1", "--out", out.toString()),
                    "--limit qstates=N");
            assertBad(run(cmd, "--data", data.toString(), "--limit", "states=1", "--out", out.toString()),
                    "unknown limit 'states'");
            assertTrue(!Files.exists(out), cmd + " wrote " + out);
        }
        assertBad(run("learn", "--data", data.toString(), "--grid-cell", "1e-5", "--out", out.toString()),
                "cells, more than the limit of 4096 q-states");
        // a grid past the q-state limit is refused by that limit (checked before the grid's memory since
        // cli's b390ad6), and the line names both flags that fix it
        CliHarness.Result grid = run("run", "one-goal", "--grid-cell", "1e-5", "--out", out.toString());
        assertBad(grid, "--limit qstates=N");
        assertTrue(grid.err().contains("--grid-cell 1.0E-5"), grid.err());
        assertBad(run("run", "one-goal", "--discretize", "foo=1", "--out", out.toString()), "'foo'");
        assertTrue(!Files.exists(out));
    }

    /** The motion prior's lattice: its weight reaches the grid's CPTs, 0 is the positions alone, a bad one is exit 2. */
    @Test
    void motionLatticeChangesTheGridsMovesAndRejectsABadWeight(@TempDir Path dir) throws Exception {
        Path data = OneGoalLog.explore(dir.resolve("log.arff"), 2000);
        List<String> dbns = new java.util.ArrayList<>();
        for (String w : new String[] {"0", "32", null}) {
            Path out = dir.resolve("m" + w);
            List<String> args = new java.util.ArrayList<>(List.of("learn", "--data", data.toString(), "--out",
                    out.toString(), "--no-exports"));
            if (w != null) {
                args.addAll(List.of("--motion-lattice", w));
            }
            CliHarness.Result r = run(args.toArray(String[]::new));
            assertEquals(0, r.status(), r.err());
            dbns.add(new com.fasterxml.jackson.databind.ObjectMapper().readTree(out.resolve("grid-model.json").toFile())
                    .get("dbns").toString());
        }
        assertTrue(!dbns.get(0).equals(dbns.get(1)), "the lattice moves the grid's CPTs");
        assertEquals(dbns.get(2), dbns.get(1), "32 is the default");
        Path out = dir.resolve("bad");
        for (String w : new String[] {"-1", "NaN", "Infinity"}) {
            assertBad(run("learn", "--data", data.toString(), "--motion-lattice", w, "--out", out.toString()),
                    "--motion-lattice");
        }
        assertTrue(!Files.exists(out));
    }

    static CliHarness.Result csv(Path dir, String name, String header, String row, String out) throws Exception {
        Path f = dir.resolve(name);
        Files.writeString(f, header + "\n" + row + "\n");
        return run("abstract", "--data", f.toString(), "--out", out);
    }

    static void assertBad(CliHarness.Result r, String fragment) {
        assertEquals(2, r.status(), r.err() + r.out());
        assertTrue(r.err().contains(fragment), r.err());
        assertTrue(!r.err().contains("Exception"), r.err());
    }
}
