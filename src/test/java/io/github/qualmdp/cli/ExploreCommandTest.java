package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.TransitionIO;

import java.io.IOException;
import java.net.URISyntaxException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;


class ExploreCommandTest {
    static CliHarness.Result run(String... args) {
        return CliHarness.run(args);
    }

    static Path bad(String name) {
        try {
            return Path.of(ExploreCommandTest.class.getResource("/scenarios-bad/" + name).toURI());
        } catch (URISyntaxException e) {
            throw new IllegalStateException(e);
        }
    }

    static Stream<Arguments> badScenarios() {
        return Stream.of(
                Arguments.of("malformed.json", "malformed JSON"),
                Arguments.of("malformed-nested.json", "malformed-nested.json:3:89: malformed JSON"),
                Arguments.of("empty.json", "empty file"),
                Arguments.of("unknown-field.json", "unknown field 'stpe'"),
                Arguments.of("unknown-region-field.json", "unknown field 'regions[0].colour'"),
                Arguments.of("missing-area.json", "area: missing"),
                Arguments.of("x-min-not-below-max.json", "area: xMin"),
                Arguments.of("y-min-not-below-max.json", "area: yMin"),
                Arguments.of("step-zero.json", "step = 0"),
                Arguments.of("step-negative.json", "step = -0.5"),
                Arguments.of("step-not-a-number.json", "field 'step': expected a number"),
                Arguments.of("slip-above-one.json", "noise: slip = 1.5"),
                Arguments.of("slip-negative.json", "noise: slip = -0.1"),
                Arguments.of("sigma-negative.json", "noise: sigma = -0.05"),
                Arguments.of("discount-one.json", "discount = 1"),
                Arguments.of("discount-zero.json", "discount = 0"),
                Arguments.of("region-outside.json", "regions[0] (goal)"),
                Arguments.of("region-unknown-shape.json", "regions[0].shape"),
                Arguments.of("region-missing-reward.json", "regions[0].reward: missing"),
                Arguments.of("obstacle-outside.json", "obstacles[0]"),
                Arguments.of("start-in-obstacle.json", "start (4.12, 5.0) is inside obstacles[0]"),
                Arguments.of("start-outside.json", "start (-1.0, 5.0) is outside the area"),
                Arguments.of("no-free-space.json", "obstacles cover the whole area"),
                Arguments.of("transitions-zero.json", "exploration: transitions = 0"),
                Arguments.of("transitions-not-integer.json", "field 'exploration.transitions': expected an integer"),
                Arguments.of("episode-length-negative.json", "exploration: episodeLength = -3"),
                // issue 13, items 2, 10 and 14
                Arguments.of("name-climbs-out.json", "name '../../../../esc' must be a plain file name"),
                Arguments.of("name-a-number.json", "field 'name': expected a string"),
                Arguments.of("name-with-nul.json", "name 'a\\u0000b' must be a plain file name"),
                Arguments.of("name-dot-dot.json", "name '..' must be a plain file name"),
                Arguments.of("step-null.json", "field 'step' is null; give a value or leave the field out"),
                Arguments.of("step-larger-than-area.json", "step = 50.0 must be smaller than the area's sides"),
                Arguments.of("step-1e308.json", "step = 1.0E308 must be smaller than the area's sides"),
                Arguments.of("sigma-huge.json", "noise.sigma = 1000000.0 must be at most the step"),
                Arguments.of("area-1e308.json", "the area's sides Infinity x Infinity m must be finite"),
                Arguments.of("step-nan.json", "'NaN' is not a number JSON allows"),
                Arguments.of("sigma-infinity.json", "'Infinity' is not a number JSON allows"));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("badScenarios")
    void aBadScenarioIsBadInputNamingFileAndField(String file, String expected, @TempDir Path dir) {
        Path out = dir.resolve("e.arff");
        CliHarness.Result r = run("explore", bad(file).toString(), "--out", out.toString());
        assertEquals(Cli.BAD_INPUT, r.status(), r.err());
        String line = r.err().strip();
        assertEquals(1, line.lines().count(), "one line: " + line);
        assertTrue(line.startsWith("qualmdp: " + bad(file)), line);
        assertTrue(line.contains(expected), "expected '" + expected + "' in: " + line);
        assertFalse(Files.exists(out));
    }

    @Test
    void malformedJsonNamesLineAndColumn() {
        CliHarness.Result r = run("explore", bad("malformed.json").toString());
        assertTrue(r.err().matches("(?s)qualmdp: .*malformed\\.json:\\d+:\\d+: malformed JSON.*"), r.err());
    }

    @Test
    void writesTheArffAndRefusesToOverwriteWithoutForce(@TempDir Path dir) throws IOException {
        Path out = dir.resolve("sub/exploration.arff");
        CliHarness.Result r = run("explore", "one-goal", "--out", out.toString(), "--transitions", "500", "--seed", "3");
        assertEquals(0, r.status(), r.err());
        assertTrue(r.out().contains("500") && r.out().contains(out.toString()), r.out());
        TransitionDataset d = TransitionIO.read(out);
        assertEquals(500, d.size());
        byte[] first = Files.readAllBytes(out);

        CliHarness.Result again = run("explore", "one-goal", "--out", out.toString(), "--transitions", "600");
        assertEquals(Cli.BAD_INPUT, again.status());
        assertTrue(again.err().contains("--force"), again.err());
        assertArrayEquals(first, Files.readAllBytes(out), "untouched without --force");

        CliHarness.Result forced = run("explore", "one-goal", "--out", out.toString(), "--transitions", "600", "--force");
        assertEquals(0, forced.status(), forced.err());
        assertEquals(600, TransitionIO.read(out).size());
        try (Stream<Path> s = Files.list(out.getParent())) {
            assertEquals(1, s.count(), "no temporary files left behind");
        }
    }

    @Test
    void sameOptionsGiveTheSameFileAndTheScenarioSeedIsTheDefault(@TempDir Path dir) throws IOException {
        Path a = dir.resolve("a.arff");
        Path b = dir.resolve("b.arff");
        Path c = dir.resolve("c.arff");
        assertEquals(0, run("explore", "mixed", "--out", a.toString(), "--transitions", "300").status());
        assertEquals(0, run("explore", "scenarios/mixed.json", "--out", b.toString(), "--transitions", "300",
                "--seed", "1").status());
        assertEquals(0, run("explore", "mixed", "--out", c.toString(), "--transitions", "300", "--seed", "2")
                .status());
        assertArrayEquals(Files.readAllBytes(a), Files.readAllBytes(b));
        assertFalse(java.util.Arrays.equals(Files.readAllBytes(a), Files.readAllBytes(c)));
        assertTrue(Files.readString(a).startsWith("@relation mixed"));
    }

    @Test
    void badOptionsAndUnknownScenariosAreBadInput(@TempDir Path dir) {
        CliHarness.Result r = run("explore", "atlantis", "--out", dir.resolve("x.arff").toString());
        assertEquals(Cli.BAD_INPUT, r.status());
        assertTrue(r.err().contains("one-goal") && r.err().contains("mixed"), r.err());
        CliHarness.Result n = run("explore", "one-goal", "--out", dir.resolve("y.arff").toString(), "--transitions", "0");
        assertEquals(Cli.BAD_INPUT, n.status());
        assertTrue(n.err().contains("--transitions"), n.err());
    }

    @Test
    void helpDescribesTheCommand() {
        CliHarness.Result r = run("explore", "--help");
        assertEquals(0, r.status());
        for (String s : new String[] {"SCENARIO", "--out", "--seed", "--transitions", "--episode-length", "--force"}) {
            assertTrue(r.out().contains(s), s);
        }
    }

    @Test
    void defaultOutputIsUnderOutputNamedByTheScenario() {
        assertEquals(Path.of("output", "mixed", "exploration.arff"),
                ExploreCommand.defaultOut(io.github.qualmdp.scenario.Scenarios.load("mixed")));
    }
}
