package io.github.qualmdp.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.math.BigDecimal;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ScenarioWriterTest {
    private static Scenario read(String json) {
        return ScenarioReader.read(new ByteArrayInputStream(json.getBytes(StandardCharsets.UTF_8)), "test", "test");
    }

    @Test
    void generatedWorldsReadBackEqual(@TempDir Path dir) throws Exception {
        for (WorldFamily f : WorldFamily.all()) {
            for (Scenario w : GeneratedFixtures.worlds(f, f.name().equals("standard") ? 100 : 20)) {
                String json = ScenarioWriter.json(w);
                assertEquals(w, read(json), w.name());
                assertEquals(json, ScenarioWriter.json(read(json)), w.name() + ": writing is a fixed point");
            }
        }
        // through a file, as the CLI reads it
        Scenario w = WorldGenerator.generate(WorldFamily.standard(), 5);
        Path p = dir.resolve("w.json");
        Files.writeString(p, ScenarioWriter.json(w));
        assertEquals(w, Scenarios.load(p.toString()));
    }

    @Test
    void bundledScenariosReadBackEqual() {
        for (String name : Scenarios.bundledNames()) {
            Scenario s = Scenarios.load(name);
            assertEquals(s, read(ScenarioWriter.json(s)), name);
        }
    }

    @Test
    void awkwardValuesReadBackEqual() {
        Scenario s = new Scenario("a \"quoted\" name with ünïcode",
                "line one\nline two\u0001, a back\\slash\tand a tab",
                new Area(-1e-7, 0.1 + 0.2, -3.5e20, 1e22), 1.0 / 7, new Noise(0, 0), new Point(1e-8, 0), -0.0,
                List.of(new Region("r", new Circle(0.1, 1e21, Double.MIN_VALUE), -1.7976931348623157e308),
                        new Region("s", new Rect(0, 0.3, 0, 1e-7), 1e-300)),
                List.of(), false, 0.9999999999999999, new Exploration(1, 1, Long.MIN_VALUE));
        Scenario back = read(ScenarioWriter.json(s));
        assertEquals(s, back);
        assertEquals(Double.doubleToRawLongBits(-0.0), Double.doubleToRawLongBits(back.defaultReward()));
    }

    @Test
    void numbersAreShortestThatReadBack() {
        assertEquals("0", ScenarioWriter.number(0));
        assertEquals("-0.0", ScenarioWriter.number(-0.0));
        assertEquals("10", ScenarioWriter.number(10));
        assertEquals("-7", ScenarioWriter.number(-7));
        assertEquals("0.15", ScenarioWriter.number(3 / 20.0));
        assertEquals("0.30000000000000004", ScenarioWriter.number(0.1 + 0.2));
        assertEquals("0.05", ScenarioWriter.number(0.5 / 10));
        assertEquals("20000", ScenarioWriter.number(20000));
        assertEquals("10000000000000000000000", ScenarioWriter.number(1e22));
        assertEquals("1E+25", ScenarioWriter.number(1e25));
        assertEquals("0.0000001", ScenarioWriter.number(1e-7));
        assertEquals("-1.5E-300", ScenarioWriter.number(-1.5e-300));
        assertThrows(IllegalArgumentException.class, () -> ScenarioWriter.number(Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> ScenarioWriter.number(Double.POSITIVE_INFINITY));
        SplittableRandom rng = new SplittableRandom(3);
        for (int i = 0; i < 20_000; i++) {
            double v = i % 2 == 0 ? Double.longBitsToDouble(rng.nextLong()) : (rng.nextDouble() - 0.5) * 100;
            if (!Double.isFinite(v)) {
                continue;
            }
            String t = ScenarioWriter.number(v);
            assertEquals(v, Double.parseDouble(t), t);
            // no shorter decimal reads back: one significant digit fewer, rounded either way, is another double
            BigDecimal d = new BigDecimal(t);
            int digits = d.stripTrailingZeros().precision();
            if (digits > 1) {
                BigDecimal exact = new BigDecimal(v);
                for (java.math.RoundingMode m : List.of(java.math.RoundingMode.FLOOR, java.math.RoundingMode.CEILING)) {
                    double shorter = exact.round(new java.math.MathContext(digits - 1, m)).doubleValue();
                    assertTrue(shorter != v, t + " has a shorter form");
                }
            }
        }
    }
}
