package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.learn.ModelReport;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

/** report.md lists a Q-tree of a few q-states whole, and names the file of a larger one instead. */
class ReportBoundTest {
    @TempDir
    Path tmp;

    @Test
    void aSmallTreeIsInTheReportAsInQtreeTxt() throws IOException {
        Path log = OneGoalLog.explore(tmp.resolve("e.arff"), 2000);
        CliHarness.Result r = CliHarness.run("learn", "--data", log.toString(), "--out", tmp.resolve("l").toString(),
                "--no-grid", "--quiet");
        assertEquals(0, r.status(), r.err());
        String tree = Files.readString(tmp.resolve("l/qtree.txt"));
        String report = Files.readString(tmp.resolve("l/report.md"));
        assertTrue(report.contains("## Q-tree (qualitative model)\n\n```\n" + tree + "```\n"), report);
    }

    @Test
    void aTreeOfThousandsOfLeavesIsNamedNotListed() throws IOException {
        Path log = tmp.resolve("pendulum.csv");
        CliHarness.Result e = CliHarness.run("explore", "--system", "pendulum:1", "--transitions", "4000", "--out",
                log.toString());
        assertEquals(0, e.status(), e.err());
        CliHarness.Result r = CliHarness.run("learn", "--data", log.toString(), "--out", tmp.resolve("l").toString(),
                "--no-grid", "--quiet");
        assertEquals(0, r.status(), r.err());
        String tree = Files.readString(tmp.resolve("l/qtree.txt"));
        long leaves = tree.lines().filter(l -> l.contains("q")).count();
        assertTrue(leaves > ModelReport.MAX_LISTED, "the smooth reward's tree has " + leaves + " lines");
        String report = Files.readString(tmp.resolve("l/report.md"));
        assertFalse(report.contains(tree.lines().skip(tree.lines().count() / 2).findFirst().orElseThrow()),
                "a line from the middle of the tree is in the report");
        assertTrue(report.contains("more than the " + ModelReport.MAX_LISTED + " a report lists: the tree is in "
                + "`qtree.txt` and `qtree.json`."), report.substring(0, Math.min(report.length(), 3000)));
        assertTrue(report.length() < 200_000, "report.md is " + report.length() + " characters");
    }
}
