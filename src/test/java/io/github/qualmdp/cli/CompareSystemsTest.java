package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code compare --generated} on control systems: the same table, summary and record as robot worlds. */
class CompareSystemsTest {
    private static CliHarness.Result compare(Path out, String... sets) {
        String[] base = {"compare", "--out=" + out, "--transitions", "3000", "--eval-episodes", "60", "--repeat", "1",
            "--refine-budget", "24"};
        String[] all = new String[base.length + sets.length];
        System.arraycopy(base, 0, all, 0, base.length);
        System.arraycopy(sets, 0, all, base.length, sets.length);
        return CliHarness.run(all);
    }

    @Test
    void aControlFamilyIsComparedAsGeneratedWorldsAre(@TempDir Path tmp) throws IOException {
        Path out = tmp.resolve("cmp");
        CliHarness.Result r = compare(out, "--generated", "double-integrator:3", "--generated", "mountain-car:2");
        assertEquals(0, r.status(), r.err());
        List<String> lines = r.out().lines().filter(l -> l.contains(" seed ")).toList();
        assertTrue(lines.get(0).matches("double-integrator-3 seed 3:  qualitative -?[0-9.]+  grid -?[0-9.]+  refined "
                + "-?[0-9.]+  \\(.* s\\)"), lines.get(0));
        assertTrue(lines.get(1).startsWith("mountain-car-2 seed 2:  qualitative "), lines.get(1));
        assertTrue(r.out().contains("### double-integrator:3 (1 world)"), r.out());
        assertTrue(r.out().contains("**control systems**"), "the legend says how their models differ");
        List<String> csv = Files.readAllLines(out.resolve("table.csv"));
        assertEquals(1 + 2 * 3, csv.size(), String.join("\n", csv));
        assertTrue(csv.get(3).startsWith("double-integrator-3,refined,"), csv.get(3));
        // the refined model keeps its budget whatever size J48's tree of a smooth reward is
        assertTrue(Double.parseDouble(csv.get(3).split(",")[2]) <= 24, csv.get(3));
        String record = Files.readString(out.resolve("compare.json"));
        assertTrue(record.contains("\"system\"") && record.contains("mountain-car-2"), record);
        // the same command gives the same scores
        Path again = tmp.resolve("again");
        assertEquals(0, compare(again, "--generated", "double-integrator:3", "--generated", "mountain-car:2").status());
        List<String> csv2 = Files.readAllLines(again.resolve("table.csv"));
        for (int i = 0; i < csv.size(); i++) {
            String[] a = csv.get(i).split(",");
            String[] b = csv2.get(i).split(",");
            assertEquals(a[8], b[8], "score of row " + i);
        }
    }

    @Test
    void anUnknownFamilyNamesTheControlFamiliesToo(@TempDir Path tmp) {
        CliHarness.Result r = compare(tmp.resolve("x"), "--generated", "pendulm:1");
        assertEquals(2, r.status());
        assertTrue(r.err().contains("no world family 'pendulm'") && r.err().contains("pendulum, mountain-car"), r.err());
    }

    @Test
    void aDegenerateScenarioIsRefusedBeforeAnyWorkAsRunRefusesIt(@TempDir Path tmp) throws Exception {
        Path scenario = Path.of(CompareSystemsTest.class.getResource("/cli/no-regions.json").toURI());
        Path out = tmp.resolve("cmp");
        CliHarness.Result r = CliHarness.run("compare", scenario.toString(), "--out=" + out, "--transitions", "500");
        assertEquals(2, r.status(), r.out() + r.err());
        assertTrue(r.err().contains("has no regions") && r.err().contains("normalized score is undefined"), r.err());
        assertTrue(!Files.exists(out), "nothing written");
    }
}
