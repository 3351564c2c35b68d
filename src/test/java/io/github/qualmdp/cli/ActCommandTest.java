package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code act}: --out for both inputs, --clip, and bad models or states as one line with exit 2. */
class ActCommandTest {
    static final String STATE = "x=1,y=2,boundX=none,boundY=none";

    @TempDir
    static Path tmp;
    static Path model;

    @BeforeAll
    static void learnOnce() {
        Path log = OneGoalLog.explore(tmp.resolve("e.arff"), 2000);
        CliHarness.Result r = CliHarness.run("learn", "--data", log.toString(), "--out", tmp.resolve("m").toString(),
                "--no-grid");
        assertEquals(0, r.status(), r.err());
        model = tmp.resolve("m").resolve("model.json");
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
    void oneStateGoesToOutWithTheForceRule() throws IOException {
        CliHarness.Result printed = CliHarness.run("act", "--model", model.toString(), "--state", STATE);
        assertEquals(0, printed.status(), printed.err());
        Path f = tmp.resolve("one.txt");
        CliHarness.Result written = CliHarness.run("act", "--model", model.toString(), "--state", STATE, "--out",
                f.toString());
        assertEquals(0, written.status(), written.err());
        assertEquals("", written.out());
        assertEquals(printed.out(), Files.readString(f));
        Files.writeString(f, "mine");
        assertOneLine(CliHarness.run("act", "--model", model.toString(), "--state", STATE, "--out", f.toString()),
                "--force");
        assertEquals("mine", Files.readString(f));
        assertEquals(0, CliHarness.run("act", "--model", model.toString(), "--state", STATE, "--out", f.toString(),
                "--force").status());
        assertEquals(printed.out(), Files.readString(f));
    }

    @Test
    void clippingSaysHowManyRowsAndWithoutItTheRowIsNamed() throws IOException {
        Path in = tmp.resolve("far.csv");
        Files.writeString(in, "x,y,boundX,boundY\n1,2,none,none\n-50,1e9,none,none\n");
        Path out = tmp.resolve("far-actions.csv");
        assertOneLine(CliHarness.run("act", "--model", model.toString(), "--states", in.toString(), "--out",
                out.toString()), "far.csv:3: column 1", "x = '-50'", "--clip");
        assertFalse(Files.exists(out), "nothing is written on an error");
        CliHarness.Result r = CliHarness.run("act", "--model", model.toString(), "--states", in.toString(), "--out",
                out.toString(), "--clip");
        assertEquals(0, r.status(), r.err());
        assertTrue(r.err().contains("clipped 1 of 2 rows"), r.err());
        assertEquals(3, Files.readAllLines(out).size());
        CliHarness.Result one = CliHarness.run("act", "--model", model.toString(), "--state",
                "x=Infinity,y=2,boundX=none,boundY=none", "--clip");
        assertEquals(0, one.status(), one.err());
        assertTrue(one.err().contains("clipped"), one.err());
    }

    @Test
    void aModelWhosePolicyIsNotAnArrayIsOneLine() throws IOException {
        Path bad = tmp.resolve("bad-policy.json");
        Files.writeString(bad, Files.readString(model).replaceFirst("\"policy\" : \\[", "\"policy\" : 7, \"x\" : ["));
        assertOneLine(CliHarness.run("act", "--model", bad.toString(), "--state", STATE), "bad-policy.json",
                "$.policy", "expected an array");
        assertOneLine(CliHarness.run("evaluate", "--model", bad.toString(), "one-goal"),
                "bad-policy.json", "$.policy");
        assertOneLine(CliHarness.run("act", "--model", tmp.toString(), "--state", STATE), "is not a file");
    }
}
