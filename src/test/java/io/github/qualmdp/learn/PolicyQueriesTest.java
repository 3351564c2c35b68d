package io.github.qualmdp.learn;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Policy queries answer as the compiled policy acts, and refuse every malformed or outside state. */
class PolicyQueriesTest {
    @TempDir
    static Path tmp;
    static World world;
    static CompiledPolicy policy;
    static PolicyQueries strict;
    static PolicyQueries clipping;

    @BeforeAll
    static void learnOnce() throws IOException {
        Scenario s = Scenarios.load("one-goal");
        world = new World(s);
        TransitionDataset data = Explorer.explore(world, 2_000, 40, 1, x -> { });
        Path f = tmp.resolve("model.json");
        ModelJson.write(Learner.qualitative(data, LearnOptions.defaults(s.discount())), Map.of(), f, false);
        policy = ModelJson.readPolicy(f);
        strict = new PolicyQueries(policy, false);
        clipping = new PolicyQueries(policy, true);
    }

    static String answer(PolicyQueries q, String csv) {
        StringWriter w = new StringWriter();
        q.answer(new ByteArrayInputStream(csv.getBytes(StandardCharsets.UTF_8)), "s.csv", w);
        return w.toString();
    }

    static String refused(PolicyQueries q, String csv) {
        InvalidInputException e = assertThrows(InvalidInputException.class, () -> answer(q, csv), csv);
        assertTrue(e.getMessage().startsWith("s.csv:"), e.getMessage());
        assertFalse(e.getMessage().contains("\n"), e.getMessage());
        return e.getMessage();
    }

    static String name(int bound) {
        return World.BOUND_VALUES.get(bound);
    }

    @Test
    void everyRowIsAnsweredAsThePolicyActsWhateverTheColumnOrderAndExtraColumns() {
        SplittableRandom rng = new SplittableRandom(5);
        StringBuilder csv = new StringBuilder("\uFEFFnote,boundY_t,y,x_t,boundX\r\n");
        StringBuilder expected = new StringBuilder("note,boundY_t,y,x_t,boundX,action\n");
        for (int i = 0; i < 3_000; i++) {
            double x = rng.nextDouble(0, 10);
            double y = i == 0 ? 10 : i == 1 ? 0 : rng.nextDouble(0, 10);
            double[] st = {x, y, world.boundX(x), world.boundY(y)};
            String row = (i % 3 == 0 ? "\"a, \"\"quoted\"\" note\"" : "n" + i) + "," + name((int) st[3]) + "," + y + ","
                    + x + "," + name((int) st[2]);
            csv.append(row).append(i % 2 == 0 ? "\r\n" : "\n");
            if (i % 500 == 0) {
                csv.append("\n");
            }
            expected.append(row).append(',').append(policy.actionNames().get(policy.act(st))).append('\n');
        }
        assertEquals(expected.toString(), answer(strict, csv.toString()));
    }

    @Test
    void statesOutsideTheDomainOrInfiniteAreRefusedWithLineAndColumnUnlessClipped() {
        String header = "x,y,boundX,boundY\n";
        String ok = "1,2,none,none\n";
        for (String bad : List.of("-50,2,none,none", "1,1e9,none,none", "Infinity,2,none,none", "1,1e400,none,none",
                "-Infinity,2,none,none", "10.000001,2,none,high")) {
            String m = refused(strict, header + ok + bad + "\n");
            assertTrue(m.startsWith("s.csv:3: column "), m);
            assertTrue(m.contains("domain") || m.contains("not finite"), m);
            assertTrue(m.contains("--clip"), m);
        }
        String m = refused(strict, header + "3,-50,none,none\n");
        assertTrue(m.startsWith("s.csv:2: column 2: y = '-50' is outside the model's domain [0.0, 10.0]"), m);
        PolicyQueries.Answered[] done = new PolicyQueries.Answered[1];
        StringWriter w = new StringWriter();
        done[0] = clipping.answer(new ByteArrayInputStream((header + ok + "-50,1e9,low,high\n1,Infinity,none,none\n")
                .getBytes(StandardCharsets.UTF_8)), "s.csv", w);
        assertEquals(new PolicyQueries.Answered(3, 2), done[0]);
        String[] lines = w.toString().split("\n");
        assertEquals("-50,1e9,low,high," + policy.actionNames().get(policy.act(new double[] {0, 10, 0, 2})), lines[2]);
        assertEquals("1,Infinity,none,none," + policy.actionNames().get(policy.act(new double[] {1, 10, 1, 1})),
                lines[3]);
    }

    @Test
    void malformedValuesHeadersAndRowsAreRefused() {
        String header = "x,y,boundX,boundY\n";
        for (String v : List.of("0x1p2", "10d", "1f", "NaN", "", " ", "1e", "e5", ".", "1..2", "+-1", "１")) {
            String m = refused(strict, header + v + ",2,none,none\n");
            assertTrue(m.startsWith("s.csv:2: column 1: x = '") && m.contains("not a decimal number"), m);
        }
        assertTrue(refused(strict, header + "1,2,sideways,none\n").contains("boundX = 'sideways' is not one of"));
        assertTrue(refused(strict, "x,y,boundX,x_t,boundY\n1,2,none,1,none\n").contains("columns 1 and 4 both name"));
        assertTrue(refused(strict, "x,y,y,boundX,boundY\n").contains("columns 2 and 3 both name state variable 'y'"));
        assertTrue(refused(strict, "x,y,boundX,boundY,action\n").contains("already named 'action'"));
        assertTrue(refused(strict, "x,y,boundX\n1,2,none\n").contains("no column for state variable 'boundY'"));
        // a European export of the states: the header is one field, and the refusal says why
        String semi = refused(strict, "x;y;boundX;boundY\n1,5;2;none;none\n");
        assertTrue(semi.contains("no column for state variable 'x'") && semi.contains("comma-separated")
                && semi.contains("holds ';'"), semi);
        assertTrue(refused(strict, "x\ty\tboundX\tboundY\n").contains("holds tabs"));
        assertTrue(refused(strict, header + "1,2,none\n").contains("s.csv:2: 3 fields, the header has 4"));
        assertTrue(refused(strict, header + "1,2,none,none,5\n").contains("5 fields"));
        assertTrue(refused(strict, "").contains("s.csv:1: empty file"));
        assertTrue(refused(strict, header + "\"1,2,none,none\n").contains("s.csv:2: unterminated quote"));
        StringWriter w = new StringWriter();
        byte[] latin1 = (header + "1,2,none,none\n3,4,none,none # caf\u00e9\n").getBytes(StandardCharsets.ISO_8859_1);
        InvalidInputException e = assertThrows(InvalidInputException.class,
                () -> strict.answer(new ByteArrayInputStream(latin1), "s.csv", w));
        assertEquals("s.csv:3: not UTF-8 text", e.getMessage());
        String longLine = header + "1,2,none,none," + "z".repeat(PolicyQueries.MAX_LINE) + "\n";
        assertTrue(refused(strict, longLine).contains("s.csv:2: line longer than"));
    }

    @Test
    void oneStateIsParsedStrictly() {
        PolicyQueries.State s = strict.parseState("y=2.5,x_t=1,boundX=low,boundY=none", "--state");
        assertEquals(List.of(1.0, 2.5, 0.0, 1.0), java.util.Arrays.stream(s.values()).boxed().toList());
        assertFalse(s.clipped());
        for (String[] bad : new String[][] {
            {"x=1,y=2,boundX=none", "no value for 'boundY'"},
            {"x=1,y=2,boundX=none,boundY=none,z=3", "'z' is not a state variable"},
            {"x=1,x_t=2,y=2,boundX=none,boundY=none", "x is given twice"},
            {"x=1,y=2,boundX=none,boundY", "'boundY' is not VAR=VALUE"},
            {"", "is not VAR=VALUE"},
            {"x=-50,y=2,boundX=none,boundY=none", "outside the model's domain"},
            {"x=1e400,y=2,boundX=none,boundY=none", "not finite"},
            {"x=0x1p2,y=2,boundX=none,boundY=none", "not a decimal number"},
        }) {
            InvalidInputException e = assertThrows(InvalidInputException.class, () -> strict.parseState(bad[0],
                    "--state"), bad[0]);
            assertTrue(e.getMessage().startsWith("--state: ") && e.getMessage().contains(bad[1]), e.getMessage());
        }
        PolicyQueries.State c = clipping.parseState("x=-50,y=1e9,boundX=none,boundY=none", "--state");
        assertTrue(c.clipped());
        assertEquals(0.0, c.values()[0]);
        assertEquals(10.0, c.values()[1]);
    }

    @Test
    void aFileIsAnsweredAndAMissingOneNamed() throws IOException {
        Path f = tmp.resolve("states.csv");
        Files.writeString(f, "x,y,boundX,boundY\n1,2,none,none\n");
        StringWriter w = new StringWriter();
        assertEquals(new PolicyQueries.Answered(1, 0), strict.answer(f, w));
        InvalidInputException e = assertThrows(InvalidInputException.class,
                () -> strict.answer(tmp.resolve("none.csv"), new StringWriter()));
        assertEquals(tmp.resolve("none.csv") + ": no such file", e.getMessage());
        e = assertThrows(InvalidInputException.class, () -> strict.answer(tmp, new StringWriter()));
        assertTrue(e.getMessage().contains("is not a file"), e.getMessage());
    }
}
