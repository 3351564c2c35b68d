package io.github.qualmdp.data;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

import java.io.IOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import weka.core.Attribute;
import weka.core.Instances;
import weka.core.converters.ArffLoader;

class TransitionIOTest {
    private static TransitionDataset data;

    @BeforeAll
    static void explore() {
        data = Explorer.explore(new World(Scenarios.load("mixed")), 20_000, 40, 1, null);
    }

    private static Instances load(Path file) throws IOException {
        WekaSupport.init();
        ArffLoader loader = new ArffLoader();
        loader.setFile(file.toFile());
        return loader.getDataSet();
    }

    @Test
    void arffOpensInWekaWithTheExpectedAttributesAndExactNumbers(@TempDir Path dir) throws IOException {
        Path f = dir.resolve("exploration.arff");
        TransitionIO.writeArff(data, "mixed", f, false);
        Instances inst = load(f);
        assertEquals("mixed", inst.relationName());
        List<String> names = new ArrayList<>();
        for (int a = 0; a < inst.numAttributes(); a++) {
            names.add(inst.attribute(a).name());
        }
        assertEquals(List.of("x_t", "y_t", "boundX_t", "boundY_t", "action", "x_t1", "y_t1", "boundX_t1",
                "boundY_t1", "reward"), names);
        for (int a : new int[] {0, 1, 5, 6, 9}) {
            assertTrue(inst.attribute(a).isNumeric(), names.get(a));
        }
        for (int a : new int[] {2, 3, 7, 8}) {
            assertEquals(List.of("low", "none", "high"), values(inst.attribute(a)), names.get(a));
        }
        assertEquals(List.of("right", "left", "up", "down"), values(inst.attribute(4)));
        assertEquals(data.size(), inst.numInstances());
        int[] tCols = {0, 1, 2, 3};
        int[] t1Cols = {5, 6, 7, 8};
        for (int r = 0; r < data.size(); r++) {
            for (int v = 0; v < 4; v++) {
                assertEquals(data.valueT(v, r), inst.instance(r).value(tCols[v]), "row " + r + " " + names.get(tCols[v]));
                assertEquals(data.valueT1(v, r), inst.instance(r).value(t1Cols[v]), "row " + r);
            }
            assertEquals(data.action(r), (int) inst.instance(r).value(4));
            assertEquals(data.reward(r), inst.instance(r).value(9));
        }
    }

    @Test
    void smallAndAwkwardNumbersSurviveTheRoundTrip(@TempDir Path dir) {
        TransitionSchema s = new TransitionSchema(List.of(StateVariable.numeric("x")), List.of("go"));
        double[] values = {0.012345678901234567, 1e-7, 3.3e-5 + 1e-21, 0.1 + 0.2, 123456.78901234567, -4.9e-3,
                Math.nextUp(0.0), 9.999999999999998, 0};
        TransitionDataset.Builder b = new TransitionDataset.Builder(s, values.length);
        for (double v : values) {
            b.add(new double[] {v}, 0, new double[] {-v}, v / 3);
        }
        Path f = dir.resolve("odd.arff");
        TransitionIO.writeArff(b.build(), "odd", f, false);
        TransitionDataset back = TransitionIO.read(f);
        assertArrayEquals(values, back.columnT(0));
        for (int r = 0; r < values.length; r++) {
            assertEquals(-values[r], back.valueT1(0, r));
            assertEquals(values[r] / 3, back.reward(r));
        }
    }

    @Test
    void readRoundTripsArffAndCsvOfTheSameShape(@TempDir Path dir) throws IOException {
        TransitionDataset d = data.head(3000);
        Path arff = dir.resolve("e.arff");
        TransitionIO.writeArff(d, "mixed", arff, false);
        assertSame(d, TransitionIO.read(arff));
        Path csv = dir.resolve("e.csv");
        TransitionSchema s = d.schema();
        try (Writer w = Files.newBufferedWriter(csv, StandardCharsets.UTF_8)) {
            w.write(String.join(",", s.attributeNames()) + "\n");
            for (int r = 0; r < d.size(); r++) {
                List<String> cells = new ArrayList<>();
                for (int v = 0; v < s.size(); v++) {
                    cells.add(cell(s.variable(v), d.valueT(v, r)));
                }
                cells.add(s.actions().get(d.action(r)));
                for (int v = 0; v < s.size(); v++) {
                    cells.add(cell(s.variable(v), d.valueT1(v, r)));
                }
                cells.add(Double.toString(d.reward(r)));
                w.write(String.join(",", cells) + "\n");
            }
        }
        TransitionDataset fromCsv = TransitionIO.read(csv);
        // CSV nominal values come in order of first appearance: compare by name, not index
        assertEquals(s.attributeNames(), fromCsv.schema().attributeNames());
        assertEquals(d.size(), fromCsv.size());
        for (int r = 0; r < d.size(); r++) {
            for (int v = 0; v < s.size(); v++) {
                assertEquals(cell(s.variable(v), d.valueT(v, r)), cell(fromCsv.schema().variable(v), fromCsv.valueT(v, r)));
                assertEquals(cell(s.variable(v), d.valueT1(v, r)), cell(fromCsv.schema().variable(v), fromCsv.valueT1(v, r)));
            }
            assertEquals(s.actions().get(d.action(r)), fromCsv.schema().actions().get(fromCsv.action(r)));
            assertEquals(d.reward(r), fromCsv.reward(r));
        }
    }

    private static String cell(StateVariable v, double value) {
        return v.isNumeric() ? Double.toString(value) : v.values().get((int) value);
    }

    private static void assertSame(TransitionDataset a, TransitionDataset b) {
        assertEquals(a.schema(), b.schema());
        assertEquals(a.size(), b.size());
        for (int v = 0; v < a.schema().size(); v++) {
            assertArrayEquals(a.columnT(v), b.columnT(v));
            assertArrayEquals(a.columnT1(v), b.columnT1(v));
        }
        assertArrayEquals(a.actions(), b.actions());
        assertArrayEquals(a.rewards(), b.rewards());
    }

    @Test
    void sameSeedGivesByteIdenticalArffOtherSeedDoesNot(@TempDir Path dir) throws IOException {
        World w = new World(Scenarios.load("goals-and-pits"));
        Path a = dir.resolve("a.arff");
        Path b = dir.resolve("b.arff");
        Path c = dir.resolve("c.arff");
        TransitionIO.writeArff(Explorer.explore(w, 4000, 40, 7, null), "goals-and-pits", a, false);
        TransitionIO.writeArff(Explorer.explore(w, 4000, 40, 7, null), "goals-and-pits", b, false);
        TransitionIO.writeArff(Explorer.explore(w, 4000, 40, 8, null), "goals-and-pits", c, false);
        assertArrayEquals(Files.readAllBytes(a), Files.readAllBytes(b));
        assertFalse(Arrays.equals(Files.readAllBytes(a), Files.readAllBytes(c)));
    }

    private static List<String> values(Attribute att) {
        List<String> out = new ArrayList<>();
        for (int i = 0; i < att.numValues(); i++) {
            out.add(att.value(i));
        }
        return out;
    }
}
