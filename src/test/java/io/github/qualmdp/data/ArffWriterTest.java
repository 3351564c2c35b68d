package io.github.qualmdp.data;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

import weka.core.Attribute;
import weka.core.DenseInstance;
import weka.core.Instances;
import weka.core.converters.ArffLoader;
import weka.core.converters.ArffSaver;

/** Our ARFF writer against Weka's ArffSaver (full precision) and ArffLoader. */
class ArffWriterTest {
    static byte[] saver(Instances inst) throws IOException {
        WekaSupport.init();
        ArffSaver s = new ArffSaver();
        s.setMaxDecimalPlaces(340);
        s.setInstances(inst);
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        s.setDestination(out);
        s.writeBatch();
        return out.toByteArray();
    }

    static byte[] ours(Instances inst) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ArffWriter.write(out, inst);
        return out.toByteArray();
    }

    static Instances load(byte[] arff) throws IOException {
        WekaSupport.init();
        ArffLoader l = new ArffLoader();
        l.setSource(new ByteArrayInputStream(arff));
        return l.getDataSet();
    }

    /** Same header, same values bit for bit (NaN = missing), same weights. */
    static void assertSameInstances(Instances a, Instances b) {
        assertEquals(a.relationName(), b.relationName());
        assertTrue(a.equalHeaders(b), a.equalHeadersMsg(b));
        assertEquals(a.numInstances(), b.numInstances());
        for (int r = 0; r < a.numInstances(); r++) {
            for (int c = 0; c < a.numAttributes(); c++) {
                assertEquals(Double.doubleToLongBits(a.instance(r).value(c)), Double.doubleToLongBits(b.instance(r).value(c)),
                        "row " + r + " attribute " + a.attribute(c).name() + ": " + a.instance(r).value(c) + " vs "
                                + b.instance(r).value(c));
            }
            assertEquals(Double.doubleToLongBits(a.instance(r).weight()), Double.doubleToLongBits(b.instance(r).weight()));
        }
    }

    private static double awkward(SplittableRandom r) {
        return switch (r.nextInt(8)) {
            case 0 -> r.nextDouble() * 10;
            case 1 -> -r.nextDouble() * 1e-5;
            case 2 -> r.nextInt(21) - 10;
            case 3 -> Math.scalb(r.nextDouble(), r.nextInt(200) - 100);
            case 4 -> -0.0;
            case 5 -> r.nextDouble() * 1e22;
            case 6 -> Double.longBitsToDouble(r.nextLong() & 0x7fefffffffffffffL);
            default -> r.nextInt(1000) / 100.0;
        };
    }

    private static Instances random(long seed, int rows, boolean onlyJavaShortest) {
        SplittableRandom r = new SplittableRandom(seed);
        ArrayList<Attribute> atts = new ArrayList<>();
        atts.add(new Attribute("x t"));
        atts.add(new Attribute("it's", new ArrayList<>(List.of("a b", "c,d", "e'f", "?", "plain", "{x}", "%p",
                "tab\there", "", "ü\"q\\"))));
        atts.add(new Attribute("y"));
        atts.add(new Attribute("class", new ArrayList<>(List.of("0", "10", "-5"))));
        Instances inst = new Instances("rel with space", atts, rows);
        for (int i = 0; i < rows; i++) {
            double[] v = new double[4];
            for (int c : new int[] {0, 2}) {
                do {
                    v[c] = awkward(r);
                } while (onlyJavaShortest && !ShortestDecimalTest.jdkPlain(v[c]).equals(ShortestDecimal.toString(v[c])));
            }
            v[1] = r.nextInt(10);
            v[3] = r.nextInt(3);
            if (r.nextInt(20) == 0) {
                v[r.nextInt(4)] = Double.NaN;
            }
            DenseInstance in = new DenseInstance(1.0, v);
            if (r.nextInt(10) == 0) {
                double w;
                do {
                    w = r.nextInt(3) == 0 ? r.nextInt(5) + 2 : 1 + r.nextDouble() * 10;
                } while (onlyJavaShortest && !ShortestDecimalTest.jdkPlain(w).equals(ShortestDecimal.toString(w)));
                in.setWeight(w);
            }
            inst.add(in);
        }
        return inst;
    }

    @Test
    void byteIdenticalToArffSaverWhenJavaPrintsTheShortestDigits() throws IOException {
        for (long seed = 1; seed <= 5; seed++) {
            Instances inst = random(seed, 2000, true);
            assertArrayEquals(saver(inst), ours(inst), "seed " + seed);
        }
    }

    @Test
    void wekaReadsBackExactlyWhatItsSaverWouldHaveWritten() throws IOException {
        for (long seed = 11; seed <= 15; seed++) {
            Instances inst = random(seed, 3000, false);
            Instances fromOurs = load(ours(inst));
            assertSameInstances(load(saver(inst)), fromOurs);
            assertSameInstances(inst, fromOurs);
        }
    }

    @Test
    void theExplorationArffIsTheSaversUpToShorterNumbers() throws IOException {
        TransitionDataset d = Explorer.explore(new World(Scenarios.load("mixed")), 5000, 40, 3, null);
        Instances inst = TransitionIO.toInstances(d, "mixed");
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ArffWriter.write(out, "mixed", TransitionIO.columns(d));
        byte[] ours = out.toByteArray();
        byte[] theirs = saver(inst);
        assertSameInstances(load(theirs), load(ours));
        String[] a = new String(theirs, StandardCharsets.UTF_8).split("\n");
        String[] b = new String(ours, StandardCharsets.UTF_8).split("\n");
        assertEquals(a.length, b.length);
        int differ = 0;
        for (int i = 0; i < a.length; i++) {
            if (!a[i].equals(b[i])) {
                differ++;
                String[] fa = a[i].split(",");
                String[] fb = b[i].split(",");
                for (int f = 0; f < fa.length; f++) {
                    if (!fa[f].equals(fb[f])) {
                        assertEquals(Double.parseDouble(fa[f]), Double.parseDouble(fb[f]));
                        assertTrue(fb[f].length() < fa[f].length(), fb[f] + " vs " + fa[f]);
                    }
                }
            }
        }
        assertTrue(differ < a.length / 100, differ + " lines differ");
    }

    @Test
    void csvRoundTripsThroughOurReader() throws IOException {
        TransitionDataset d = Explorer.explore(new World(Scenarios.load("mixed")), 3000, 40, 4, null);
        java.nio.file.Path dir = java.nio.file.Files.createTempDirectory("qualmdp-csv");
        try {
            java.nio.file.Path f = dir.resolve("log.csv");
            TransitionIO.writeCsv(d, f, false);
            TransitionDataset back = TransitionIO.read(f);
            assertEquals(d.schema().attributeNames(), back.schema().attributeNames());
            for (int v = 0; v < d.schema().size(); v++) {
                StateVariable a = d.schema().variable(v);
                StateVariable b = back.schema().variable(v);
                for (int r = 0; r < d.size(); r++) {
                    if (a.isNumeric()) {
                        assertEquals(d.valueT(v, r), back.valueT(v, r));
                        assertEquals(d.valueT1(v, r), back.valueT1(v, r));
                    } else {
                        assertEquals(a.values().get((int) d.valueT(v, r)), b.values().get((int) back.valueT(v, r)));
                        assertEquals(a.values().get((int) d.valueT1(v, r)), b.values().get((int) back.valueT1(v, r)));
                    }
                }
            }
            assertArrayEquals(d.rewards(), back.rewards());
        } finally {
            try (var s = java.nio.file.Files.walk(dir)) {
                s.sorted(java.util.Comparator.reverseOrder()).forEach(p -> p.toFile().delete());
            }
        }
    }
}
