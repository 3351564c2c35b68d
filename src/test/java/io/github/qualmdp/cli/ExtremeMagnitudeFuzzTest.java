package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertFalse;

import io.github.qualmdp.data.TransitionIO;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.SplittableRandom;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.lifecycle.AfterContainer;
import net.jqwik.api.lifecycle.BeforeContainer;

/**
 * Issue 36: logs of extreme magnitudes through {@code learn}, the grid baseline on: positions
 * scaled by powers of ten from 1e-320 (subnormal) to 1e308, or shifted far from 0, rewards scaled
 * from 1e-300 to 1e308, some rows' values made subnormal or huge. Every one ends within
 * {@value Fuzz#SECONDS} s in exit 0 (no NaN or infinity printed) or exit 2 with one line naming the
 * log or the option at fault; never exit 1, a trace or a hang.
 */
class ExtremeMagnitudeFuzzTest {
    static Path dir;
    static String base;

    @BeforeContainer
    static void setUp() throws IOException {
        dir = Fuzz.tempDir("qualmdp-magnitude-fuzz");
        Path f = dir.resolve("base.csv");
        TransitionIO.writeCsv(Explorer.explore(new World(Scenarios.load("one-goal")), 400, 40, 5, null), f, false);
        base = Files.readString(f);
    }

    @AfterContainer
    static void tearDown() {
        Fuzz.delete(dir);
    }

    static final double[] POSITION = {1e-320, 1e-310, 1e-300, 1e-200, 1e-100, 1e-10, 1, 1e10, 1e100, 1e200, 1e300, 1e307,
        1.7e307};
    static final double[] SHIFT = {0, 0, 0, 1e15, -1e15, 1e100, 1e300};
    static final double[] REWARD = {1e-300, 1e-10, 1, 1e10, 1e100, 1e101, 1e300, 1e308};

    /** The base log with x, y (columns 0, 1, 5, 6) times a power of ten plus a shift, rewards times another. */
    static String scaled(long seed) {
        SplittableRandom r = new SplittableRandom(seed);
        double f = POSITION[r.nextInt(POSITION.length)];
        double shift = SHIFT[r.nextInt(SHIFT.length)];
        double g = REWARD[r.nextInt(REWARD.length)];
        boolean odd = r.nextInt(4) == 0;
        StringBuilder b = new StringBuilder();
        String[] lines = base.split("\n");
        b.append(lines[0]).append('\n');
        for (int i = 1; i < lines.length; i++) {
            String[] c = lines[i].split(",", -1);
            for (int k : new int[] {0, 1, 5, 6}) {
                c[k] = Double.toString(Double.parseDouble(c[k]) * f + shift);
            }
            c[9] = Double.toString(Double.parseDouble(c[9]) * g);
            if (odd && r.nextInt(50) == 0) {
                // one value of its own magnitude
                c[new int[] {0, 1, 5, 6}[r.nextInt(4)]] = r.nextBoolean() ? "4.9e-324" : "1.7976931348623157e308";
            }
            b.append(String.join(",", c)).append('\n');
        }
        return b.toString();
    }

    @Property(tries = 16, seed = "308")
    void aLogOfExtremeMagnitudesLearnsOrIsRefusedInOneLine(@ForAll long seed) throws IOException {
        Path f = dir.resolve("log.csv");
        Files.writeString(f, scaled(seed));
        CliHarness.Result r = Fuzz.run("learn", "--data", f.toString(), "--out", dir.resolve("out").toString(), "--force",
                "--no-exports", "--quiet");
        Fuzz.assertAnsweredOrRefused(r, "", "seed " + seed);
        if (r.status() != 0) {
            assertFalse(!r.err().contains(f.toString()) && !r.err().contains("--"),
                    () -> "names neither the log nor an option: " + r.err());
        }
        assertFalse(r.out().contains("NaN") || r.out().contains("Infinity"), r.out());
    }
}
