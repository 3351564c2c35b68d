package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.bn.Cpt;
import io.github.qualmdp.data.DeclaredRanges;
import io.github.qualmdp.data.LogFormat;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.TransitionIO;
import io.github.qualmdp.data.VariableRange;
import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.learn.Stages;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Map;
import java.util.SplittableRandom;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code learn --periodic/--bounds/--terminal-col/--grid-cell VAR=SIZE} from the user's side: an
 * angle logged unwrapped is wrapped, {@code act} wraps, the grid's cells at the two ends of the
 * period are neighbours, a terminal column makes its q-state absorbing, bounds are the domain, and
 * bad arguments are one line with exit 2.
 */
class DeclaredVariablesTest {
    static final String PERIOD = "theta=-3.141592653589793:3.141592653589793";

    @TempDir
    static Path tmp;
    static Path ring;
    static Path walk;

    /**
     * A wheel turned by ±0.3 rad a step, its angle logged as a counter that never wraps (values far
     * beyond ±π), reward cos θ: best near 0.
     */
    @BeforeAll
    static void logs() throws IOException {
        SplittableRandom rng = new SplittableRandom(5);
        StringBuilder b = new StringBuilder("theta_t,action,theta_t1,reward\n");
        double th = 0;
        for (int i = 0; i < 6000; i++) {
            int a = rng.nextInt(2);
            double next = th + (a == 0 ? -0.3 : 0.3) + 0.02 * (rng.nextDouble() - 0.5);
            b.append(String.format(Locale.ROOT, "%.9f,%s,%.9f,%.9f%n", th, a == 0 ? "ccw" : "cw", next, Math.cos(th)));
            th = next;
        }
        ring = Files.writeString(tmp.resolve("ring.csv"), b.toString());
        // a walk on [0, 10] to a goal x >= 9 that ends the episode, -1 a step, the flag in 'done'
        StringBuilder w = new StringBuilder("x_t,action,x_t1,reward,done\n");
        double x = 9 * rng.nextDouble();
        for (int i = 0; i < 4000; i++) {
            int a = rng.nextInt(2);
            double next = Math.max(0, Math.min(10, x + (a == 0 ? -1 : 1) + 0.2 * (rng.nextDouble() - 0.5)));
            boolean end = next >= 9;
            w.append(String.format(Locale.ROOT, "%.6f,%s,%.6f,-1,%s%n", x, a == 0 ? "left" : "right", next,
                    end ? (i % 2 == 0 ? "1" : "true") : (i % 2 == 0 ? "0" : "FALSE")));
            x = end ? 9 * rng.nextDouble() : next;
        }
        walk = Files.writeString(tmp.resolve("walk.csv"), w.toString());
    }

    static void assertOneLine(CliHarness.Result r, String... parts) {
        assertEquals(2, r.status(), r.err());
        assertEquals(1, r.err().lines().count(), r.err());
        assertFalse(r.err().contains("Exception") || r.err().contains("internal error"), r.err());
        for (String p : parts) {
            assertTrue(r.err().contains(p), "'" + p + "' not in " + r.err());
        }
    }

    @Test
    void aPeriodicVariableIsWrappedOnReadingAndItsMovesTakeTheShortWay() {
        TransitionDataset raw = TransitionIO.read(ring);
        double maxRaw = 0;
        for (double v : raw.columnT(0)) {
            maxRaw = Math.max(maxRaw, Math.abs(v));
        }
        assertTrue(maxRaw > 10, "the counter leaves the period: " + maxRaw);
        TransitionDataset d = DeclaredRanges.apply(raw, Map.of("theta", new VariableRange(-Math.PI, Math.PI, true)),
                "ring.csv", "--periodic").data();
        for (int r = 0; r < d.size(); r++) {
            for (double v : new double[] {d.valueT(0, r), d.valueT1(0, r)}) {
                assertTrue(v >= -Math.PI && v < Math.PI, "row " + r + ": " + v);
            }
            // the same state as logged, a whole number of turns away
            double turns = (raw.valueT(0, r) - d.valueT(0, r)) / (2 * Math.PI);
            assertEquals(Math.rint(turns), turns, 1e-6);
            // a step of 0.3 stays 0.3 the short way round, even where the values wrapped
            double move = d.schema().variable(0).displacement(d.valueT(0, r), d.valueT1(0, r));
            assertEquals(raw.valueT1(0, r) - raw.valueT(0, r), move, 1e-9);
        }
    }

    @Test
    void theGridsCellsAtTheTwoEndsOfThePeriodAreNeighbours() {
        TransitionDataset d = DeclaredRanges.apply(TransitionIO.read(ring),
                Map.of("theta", new VariableRange(-Math.PI, Math.PI, true)), "ring.csv", "--periodic").data();
        LearnOptions o = LearnOptions.defaults(0.9);
        LearnedModel g = Learner.grid(d, d, new double[] {2 * Math.PI / 20}, o, Stages.NONE);
        var qt = g.abstraction().qtree();
        assertEquals(20, qt.size());
        int last = qt.lookup(new double[] {Math.PI - 0.05});
        int first = qt.lookup(new double[] {-Math.PI + 0.05});
        int cw = d.schema().actionIndex("cw");
        int ccw = d.schema().actionIndex("ccw");
        Cpt up = g.dbns().get(cw).dbn().cptOf(0);
        Cpt down = g.dbns().get(ccw).dbn().cptOf(0);
        // turning on from the last cell lands in the first (and back): the ends are neighbours
        assertTrue(up.p(last, first) > 0.5, "last -> first " + up.p(last, first));
        assertTrue(down.p(first, last) > 0.5, "first -> last " + down.p(first, last));
        // undeclared, the counter's values are far apart: the grid spans them and no such move exists
        LearnedModel plain = Learner.grid(TransitionIO.read(ring), TransitionIO.read(ring), new double[] {2 * Math.PI / 20},
                o, Stages.NONE);
        assertTrue(plain.abstraction().qtree().size() > 20);
    }

    @Test
    void actWrapsAStateIntoThePeriodAndTheModelRecordsIt() throws IOException {
        Path out = tmp.resolve("ring-model");
        CliHarness.Result r = CliHarness.run("learn", "--data", ring.toString(), "--out", out.toString(), "--periodic",
                PERIOD, "--quiet");
        assertEquals(0, r.status(), r.err());
        JsonNode m = new ObjectMapper().readTree(out.resolve("model.json").toFile());
        assertEquals("qualmdp-model/2", m.get("format").asText());
        assertTrue(m.at("/schema/variables/0/range/periodic").asBoolean());
        assertEquals(-Math.PI, m.at("/qtree/domain/theta/0").asDouble(Double.NaN), 0, m.at("/qtree").toString()
                .substring(0, 200));
        String model = out.resolve("model.json").toString();
        for (double th : new double[] {-3.0, -1.2, 0.1, 0.7, 2.9, 3.14159}) {
            CliHarness.Result in = CliHarness.run("act", "--model", model, "--state", "theta=" + th);
            assertEquals(0, in.status(), in.err());
            for (int turns : new int[] {-3, 1, 2}) {
                double x = th + turns * 2 * Math.PI;
                CliHarness.Result wrapped = CliHarness.run("act", "--model", model, "--state",
                        String.format(Locale.ROOT, "theta=%.12f", x));
                assertEquals(0, wrapped.status(), x + ": " + wrapped.err());
                assertEquals(in.out(), wrapped.out(), th + " and " + x + " are one state");
            }
        }
        // the model learned without --periodic refuses a state beyond the counter's range
        Path plain = tmp.resolve("ring-plain");
        assertEquals(0, CliHarness.run("learn", "--data", ring.toString(), "--out", plain.toString(), "--quiet")
                .status());
        assertEquals("qualmdp-model/1", new ObjectMapper().readTree(plain.resolve("model.json").toFile())
                .get("format").asText());
        assertOneLine(CliHarness.run("act", "--model", plain.resolve("model.json").toString(), "--state",
                "theta=1000"), "outside the model's domain");
    }

    @Test
    void aTerminalColumnMakesItsQStateAbsorbingAndWithoutItTheConstantRewardIsRefused() {
        TransitionDataset d = TransitionIO.read(walk, LogFormat.DEFAULT.withTerminal("done"));
        int ends = 0;
        for (int r = 0; r < d.size(); r++) {
            assertEquals(d.valueT1(0, r) >= 9, d.terminal(r), "row " + r);
            ends += d.terminal(r) ? 1 : 0;
        }
        assertTrue(ends > 50, ends + " terminal rows");
        LearnOptions o = LearnOptions.defaults(0.9);
        LearnedModel q = Learner.qualitative(d, o);
        int goal = q.abstraction().qtree().lookup(new double[] {9.5});
        assertEquals(0, q.mdp().reward(goal), 1e-12);
        for (int a = 0; a < 2; a++) {
            assertEquals(1, q.dbns().get(a).dbn().cptOf(0).p(goal, goal), 1e-12, "absorbing under " + a);
        }
        assertEquals(0, CliHarness.run("learn", "--data", walk.toString(), "--out", tmp.resolve("walk").toString(),
                "--terminal-col", "done", "--quiet").status());
        assertOneLine(CliHarness.run("learn", "--data", walk.toString(), "--out", tmp.resolve("walk2").toString(),
                "--ignore-cols", "done", "--quiet"), "the reward is constant");
    }

    @Test
    void aLogWrittenWithTerminalStatesRoundTripsThroughItsTerminalColumn() {
        TransitionDataset d = TransitionIO.read(walk, LogFormat.DEFAULT.withTerminal("done"));
        for (String name : new String[] {"again.csv", "again.arff"}) {
            Path f = tmp.resolve(name);
            TransitionIO.write(d, "walk", f, true);
            TransitionDataset back = TransitionIO.read(f, LogFormat.DEFAULT.withTerminal(TransitionIO.TERMINAL));
            assertEquals(d.size(), back.size());
            for (int r = 0; r < d.size(); r++) {
                assertEquals(d.terminal(r), back.terminal(r), name + " row " + r);
                assertEquals(d.valueT1(0, r), back.valueT1(0, r), 0);
            }
        }
    }

    @Test
    void boundsAreTheModelsDomainAndValuesBeyondAreClippedWithAWarning() throws IOException {
        Path out = tmp.resolve("walk-bounds");
        CliHarness.Result r = CliHarness.run("learn", "--data", walk.toString(), "--out", out.toString(),
                "--terminal-col", "done", "--bounds", "x=-5:9.5", "--grid-cell", "x=0.5", "--quiet");
        assertEquals(0, r.status(), r.err());
        assertTrue(r.err().contains("clipped") && r.err().contains("--bounds x=-5.0:9.5"), r.err());
        for (String file : new String[] {"model.json", "grid-model.json"}) {
            JsonNode m = new ObjectMapper().readTree(out.resolve(file).toFile());
            assertEquals(-5, m.at("/qtree/domain/x/0").asDouble(Double.NaN), 0, file);
            assertEquals(9.5, m.at("/qtree/domain/x/1").asDouble(Double.NaN), 0, file);
        }
        // the grid of 0.5 over the bounds [-5, 9.5], not over the observed [0, 10]
        JsonNode g = new ObjectMapper().readTree(out.resolve("grid-model.json").toFile());
        assertEquals(29, g.get("qstates").size());
        String model = out.resolve("model.json").toString();
        assertEquals(0, CliHarness.run("act", "--model", model, "--state", "x=-4.5").status());
        assertOneLine(CliHarness.run("act", "--model", model, "--state", "x=9.75"), "outside the model's domain",
                "9.5");
    }

    @Test
    void aModelOfThePreviousFormatStillReadsAndARangeIsCheckedAsHostileInput() throws IOException {
        Path out = tmp.resolve("ring-v");
        assertEquals(0, CliHarness.run("learn", "--data", ring.toString(), "--out", out.toString(), "--periodic",
                PERIOD, "--no-grid", "--quiet").status());
        ObjectMapper om = new ObjectMapper();
        ObjectNode v2 = (ObjectNode) om.readTree(out.resolve("model.json").toFile());
        // the same model as format 1: no range, and it reads and acts (without wrapping)
        ObjectNode v1 = v2.deepCopy();
        v1.put("format", "qualmdp-model/1");
        ((ObjectNode) v1.at("/schema/variables/0")).remove("range");
        densify(v1, om);
        Path f1 = Files.writeString(tmp.resolve("v1.json"), om.writeValueAsString(v1));
        CliHarness.Result a1 = CliHarness.run("act", "--model", f1.toString(), "--state", "theta=0.5");
        assertEquals(0, a1.status(), a1.err());
        assertEquals(CliHarness.run("act", "--model", out.resolve("model.json").toString(), "--state", "theta=0.5")
                .out(), a1.out());
        assertOneLine(CliHarness.run("act", "--model", f1.toString(), "--state", "theta=7"), "outside");
        // hostile ranges, each one line naming the member
        String[][] bad = {
            {"/schema/variables/0/range/periodic", "\"yes\"", "periodic"},
            {"/schema/variables/0/range/lo", "3.5", "lo < hi"},
            {"/schema/variables/0/range/hi", "1.0", "is not the Q-tree's domain"},
            {"/schema/variables/0/range/lo", "\"-inf\"", "expected a finite number"},
            {"/dbns/0/cpts/0/rows/0/at", "[0, 0]", "expected a value index above 0"},
            {"/dbns/0/cpts/0/rows/0", "{\"at\": [0], \"p\": [2.0]}", "outside [0, 1]"},
            {"/dbns/0/cpts/0/rows/0", "{\"at\": [0], \"p\": [0.5]}", "sum to 0.5"},
            {"/dbns/0/cpts/0/rows/0", "{\"at\": [100000], \"p\": [1.0]}", "expected a value index above -1"},
        };
        for (String[] b : bad) {
            ObjectNode m = v2.deepCopy();
            String[] path = b[0].substring(1).split("/");
            JsonNode parent = m;
            for (int i = 0; i < path.length - 1; i++) {
                parent = path[i].matches("[0-9]+") ? parent.get(Integer.parseInt(path[i])) : parent.get(path[i]);
            }
            String leaf = path[path.length - 1];
            if (parent.isArray()) {
                ((com.fasterxml.jackson.databind.node.ArrayNode) parent).set(Integer.parseInt(leaf), om.readTree(b[1]));
            } else {
                ((ObjectNode) parent).set(leaf, om.readTree(b[1]));
            }
            Path f = Files.writeString(tmp.resolve("bad.json"), om.writeValueAsString(m));
            assertOneLine(CliHarness.run("act", "--model", f.toString(), "--state", "theta=0.5"), b[2],
                    b[0].startsWith("/dbns") ? "$.dbns[0].cpts[0].rows[0]" : "$.schema.variables[0].range");
        }
        ObjectNode early = v2.deepCopy();
        early.put("format", "qualmdp-model/1");
        Path f = Files.writeString(tmp.resolve("early.json"), om.writeValueAsString(early));
        assertOneLine(CliHarness.run("act", "--model", f.toString(), "--state", "theta=0.5"), "qualmdp-model/2");
    }

    /** Format 2's sparse CPT rows written out dense, as format 1 has them. */
    static void densify(ObjectNode model, ObjectMapper om) {
        Map<String, Integer> card = new java.util.HashMap<>();
        model.get("factors").forEach(f -> card.put(f.get("name").asText(), f.get("values").size()));
        for (JsonNode d : model.get("dbns")) {
            for (JsonNode c : d.get("cpts")) {
                String node = c.get("node").asText().replaceFirst("_t1$", "");
                var dense = om.createArrayNode();
                int sparse = 0;
                for (JsonNode row : c.get("rows")) {
                    double[] p = new double[card.get(node)];
                    for (int i = 0; i < row.get("at").size(); i++) {
                        p[row.get("at").get(i).asInt()] = row.get("p").get(i).asDouble();
                    }
                    var a = dense.addArray();
                    for (double x : p) {
                        a.add(x);
                    }
                    sparse++;
                }
                assertTrue(sparse > 0);
                ((ObjectNode) c).set("rows", dense);
            }
        }
    }

    @Test
    void badDeclarationsExitTwoWithOneLine() throws IOException {
        String o = tmp.resolve("bad").toString();
        String data = ring.toString();
        assertOneLine(CliHarness.run("learn", "--data", data, "--out", o, "--periodic", "theta=1"), "--periodic",
                "VAR=LO:HI");
        assertOneLine(CliHarness.run("learn", "--data", data, "--out", o, "--periodic", "theta=3:1"), "LO must be below");
        assertOneLine(CliHarness.run("learn", "--data", data, "--out", o, "--periodic", "theta=0:1e400"),
                "not a finite");
        assertOneLine(CliHarness.run("learn", "--data", data, "--out", o, "--bounds", "phi=0:1"), "--bounds",
                "'phi' is not a state variable", "theta");
        assertOneLine(CliHarness.run("learn", "--data", data, "--out", o, "--bounds", "theta=0:1", "--periodic",
                PERIOD), "declared twice");
        assertOneLine(CliHarness.run("learn", "--data", data, "--out", o, "--terminal-col", "done"), "--terminal-col",
                "'done'");
        assertOneLine(CliHarness.run("learn", "--data", data, "--out", o, "--grid-cell", "theta=-1"), "--grid-cell theta",
                "> 0");
        assertOneLine(CliHarness.run("learn", "--data", data, "--out", o, "--grid-cell", "phi=0.1"), "--grid-cell",
                "'phi' is not a variable of the grid");
        assertOneLine(CliHarness.run("learn", "--data", data, "--out", o, "--grid-cell", "big"), "--grid-cell",
                "not a decimal number");
        Path flags = Files.writeString(tmp.resolve("flags.csv"), "x_t,action,x_t1,reward,done\n0,a,1,0,0\n1,b,2,1,yes\n");
        assertOneLine(CliHarness.run("learn", "--data", flags.toString(), "--out", o, "--terminal-col", "done"),
                "flags.csv:3", "'done'", "'yes'", "expected 0 or 1");
        assertOneLine(CliHarness.run("learn", "--data", flags.toString(), "--out", o, "--terminal-col", "reward"),
                "--terminal-col", "reward column");
    }

    @Test
    void aStepLogTakesTheFlagOfTheEarlierRow() throws IOException {
        Path steps = Files.writeString(tmp.resolve("steps.csv"), "episode,x,cmd,r,done\n1,0,a,0,0\n1,1,b,1,1\n1,2,a,0,0\n"
                + "2,5,b,1,0\n2,6,a,0,0\n");
        TransitionDataset d = TransitionIO.read(steps, new LogFormat("cmd", "r", ',', java.util.List.of(), false, true,
                "episode", "done"));
        assertEquals(1, d.schema().size(), "the flag is not a state variable");
        assertEquals(3, d.size());
        assertFalse(d.terminal(0));
        assertTrue(d.terminal(1), "the transition from x=1 takes that row's flag");
        assertFalse(d.terminal(2));
    }

    @Test
    void anAngleThatWrapsUndeclaredIsWarnedAboutAndAVariableOfOneCellToo() {
        CliHarness.Result r = CliHarness.run("learn", "--data", ring.toString(), "--out", tmp.resolve("w1").toString(),
                "--quiet");
        assertEquals(0, r.status(), r.err());
        assertFalse(r.err().contains("--periodic theta"), "a counter that never wraps does not jump: " + r.err());
        CliHarness.Result wrapped = CliHarness.run("learn", "--data", wrappedRing().toString(), "--out",
                tmp.resolve("w2").toString(), "--quiet", "--grid-cell", "theta=7");
        assertEquals(0, wrapped.status(), wrapped.err());
        assertTrue(wrapped.err().contains("say --periodic theta=LO:HI"), wrapped.err());
        assertTrue(wrapped.err().contains("'theta' gets a single cell"), wrapped.err());
        CliHarness.Result declared = CliHarness.run("learn", "--data", wrappedRing().toString(), "--out",
                tmp.resolve("w3").toString(), "--quiet", "--periodic", PERIOD);
        assertEquals(0, declared.status(), declared.err());
        assertFalse(declared.err().contains("say --periodic"), declared.err());
    }

    /** The ring's log with its angle wrapped into [-π, π), as a logger of an angle writes it. */
    private static Path wrappedRing() {
        Path f = tmp.resolve("ring-wrapped.csv");
        if (!Files.exists(f)) {
            TransitionDataset d = DeclaredRanges.apply(TransitionIO.read(ring),
                    Map.of("theta", new VariableRange(-Math.PI, Math.PI, true)), "ring.csv", "--periodic").data();
            TransitionIO.write(d, "ring", f, true);
        }
        return f;
    }
}
