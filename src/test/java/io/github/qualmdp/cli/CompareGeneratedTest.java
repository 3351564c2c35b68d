package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class CompareGeneratedTest {
    /** Tiny runs: few transitions, a coarse oracle, few episodes, one timed solve. */
    static final String[] TINY = {"--transitions", "1500", "--eval-episodes", "100", "--repeat", "1", "--oracle-cell", "0.25",
        "--oracle-samples", "8", "--refine-budget", "30"};

    static CliHarness.Result compare(Path out, String... args) {
        String[] all = new String[2 + TINY.length + args.length];
        all[0] = "compare";
        all[1] = "--out=" + out;
        System.arraycopy(TINY, 0, all, 2, TINY.length);
        System.arraycopy(args, 0, all, 2 + TINY.length, args.length);
        return CliHarness.run(all);
    }

    @Test
    void twoGeneratedWorldsGiveOneLineEachAndASummary(@TempDir Path tmp) throws IOException {
        Path out = tmp.resolve("cmp");
        CliHarness.Result r = compare(out, "--generated", "standard:2-3");
        assertEquals(0, r.status(), r.err());
        List<String> lines = r.out().lines().toList();
        assertTrue(lines.get(0).matches("standard-2 seed 2:  qualitative -?[0-9.]+  grid -?[0-9.]+  refined -?[0-9.]+  \\(.* s\\)"),
                lines.get(0));
        assertTrue(lines.get(1).startsWith("standard-3 seed 3:  qualitative "), lines.get(1));
        assertTrue(r.out().contains("### standard:2-3 (2 worlds)"), r.out());
        String summary = Files.readString(out.resolve("summary.md"));
        assertTrue(r.out().contains(summary), "the printed summary is the written one");
        List<String> rows = summary.lines().filter(l -> l.startsWith("| qualitative") || l.startsWith("| grid")
                || l.startsWith("| refined")).toList();
        assertEquals(3, rows.size(), summary);
        assertTrue(rows.get(1).contains("| – |"), "the grid is not compared with itself: " + rows.get(1));
        // one row per world and model in the CSV, each world explored with its own seed
        List<String> csv = Files.readAllLines(out.resolve("table.csv"));
        assertEquals(1 + 2 * 3, csv.size(), String.join("\n", csv));
        assertTrue(csv.get(1).startsWith("standard-2,qualitative,"));
        assertTrue(csv.get(4).startsWith("standard-3,qualitative,"));
        assertTrue(csv.stream().skip(1).allMatch(l -> l.endsWith(",1")), "one seed per world");
        List<String> sc = Files.readAllLines(out.resolve("summary.csv"));
        assertEquals(4, sc.size());
        assertTrue(sc.get(1).startsWith("standard:2-3,2,qualitative,"), sc.get(1));
        // the oracle of each world is cached in the folder, and a second run reuses it for the same scores
        assertTrue(Files.isRegularFile(out.resolve("oracle-standard-2.bin")));
        assertTrue(Files.isRegularFile(out.resolve("oracle-standard-3.bin")));
        long stamp = Files.getLastModifiedTime(out.resolve("oracle-standard-2.bin")).toMillis();
        CliHarness.Result again = compare(out, "--generated", "standard:2-3");
        assertEquals(0, again.status(), again.err());
        assertEquals(stamp, Files.getLastModifiedTime(out.resolve("oracle-standard-2.bin")).toMillis());
        assertEquals(csvScores(csv), csvScores(Files.readAllLines(out.resolve("table.csv"))));
    }

    private static List<String> csvScores(List<String> csv) {
        // scenario, model and the score columns (mean, se): timings differ between runs
        return csv.stream().map(l -> {
            String[] f = l.split(",");
            return f[0] + "," + f[1] + "," + f[8] + "," + f[9];
        }).toList();
    }

    @Test
    void namedScenariosAndGeneratedWorldsMixAndBadSetsAreRefused(@TempDir Path tmp) throws IOException {
        Path out = tmp.resolve("mix");
        Path cache = tmp.resolve("oracles");
        CliHarness.Result r = compare(out, "one-goal", "--seeds", "1", "--generated", "open:5", "--no-refine",
                "--oracle-cache", cache.toString());
        assertEquals(0, r.status(), r.err());
        assertTrue(r.out().contains("one-goal seed 1:"), r.out());
        assertTrue(r.out().contains("open-5 seed 1:"), "--seeds applies to generated worlds too: " + r.out());
        assertTrue(r.out().contains("| scenario | model |"), "the named scenarios' table is printed");
        assertFalse(r.out().contains("| open-5 |"), "generated worlds are summarized, not tabled, on screen");
        assertTrue(r.out().contains("### open:5 (1 world)"), r.out());
        assertTrue(Files.isRegularFile(cache.resolve("oracle-open-5.bin")));
        assertTrue(Files.isRegularFile(cache.resolve("oracle-one-goal.bin")));
        assertFalse(Files.exists(out.resolve("oracle-open-5.bin")));
        assertTrue(Files.readString(out.resolve("table.md")).contains("| open-5 |"));

        CliHarness.Result twice = compare(tmp.resolve("twice"), "--generated", "standard:1-2", "--generated", "standard:2");
        assertEquals(2, twice.status());
        assertTrue(twice.err().contains("standard-2 is given twice"), twice.err());
        CliHarness.Result bad = compare(tmp.resolve("bad"), "--generated", "forest:1");
        assertEquals(2, bad.status());
        assertTrue(bad.err().contains("no world family 'forest'"), bad.err());
    }
}
