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

    /** The scenario every bad case edits: valid as it is (the scenarios-bad cases change one field each). */
    static final String BASE = resource("/scenarios-bad/base.json");

    static String resource(String name) {
        try {
            return Files.readString(Path.of(ExploreCommandTest.class.getResource(name).toURI()));
        } catch (IOException | URISyntaxException e) {
            throw new IllegalStateException(e);
        }
    }

    /** {@link #BASE} with its one occurrence of {@code field} replaced by {@code edited}. */
    static String edit(String field, String edited) {
        int at = BASE.indexOf(field);
        if (at < 0 || BASE.indexOf(field, at + 1) >= 0) {
            throw new IllegalArgumentException("not one '" + field + "' in the base scenario");
        }
        return BASE.substring(0, at) + edited + BASE.substring(at + field.length());
    }

    /** The bad scenario {@code name} written into {@code dir}: its text, and the fault its message names. */
    static Path bad(Path dir, String name, String text) {
        try {
            return Files.writeString(dir.resolve(name), text);
        } catch (IOException e) {
            throw new IllegalStateException(e);
        }
    }

    static Arguments badCase(String name, String field, String edited, String expected) {
        return Arguments.of(name, edit(field, edited), expected);
    }

    static final String STEP = "\"step\": 0.5,";
    static final String NOISE = "\"noise\": {\"slip\": 0.1, \"sigma\": 0.05}";
    static final String AREA = "\"area\": {\"xMin\": 0, \"xMax\": 10, \"yMin\": 0, \"yMax\": 10}";
    static final String START = "\"start\": {\"x\": 0.25, \"y\": 0.25}";
    static final String GOAL = "\"name\": \"goal\", \"shape\": \"rect\", \"xMin\": 7.3, \"xMax\": 9.1, \"yMin\": 7.7, \"yMax\": 9.4, \"reward\": 10";
    static final String WALL = "{\"shape\": \"rect\", \"xMin\": 4.1, \"xMax\": 4.15, \"yMin\": 3.9, \"yMax\": 10}";
    static final String EXPLORATION = "\"transitions\": 200, \"episodeLength\": 40";
    static final String NAME = "\"name\": \"bad\"";

    static Stream<Arguments> badScenarios() {
        return Stream.of(
                badCase("malformed.json", STEP, "\"step\": 0.5", "malformed JSON"),
                // a fault inside a nested object, named by its own line and column
                Arguments.of("malformed-nested.json", "{\n  \"area\": {\"xMin\": 0, \"xMax\": 10, \"yMin\": 0, \"yMax\": 10},\n"
                        + "  \"regions\": [{\"shape\": \"rect\", \"xMin\": 1, \"xMax\": 3, \"yMin\": 1, \"yMax\": 3, \"reward\": 1,}]\n}\n",
                        "malformed-nested.json:3:89: malformed JSON"),
                Arguments.of("empty.json", "", "empty file"),
                badCase("unknown-field.json", STEP, "\"stpe\": 0.5,", "unknown field 'stpe'"),
                badCase("unknown-region-field.json", GOAL, GOAL + ", \"colour\": \"blue\"", "unknown field 'regions[0].colour'"),
                badCase("missing-area.json", "  " + AREA + ",\n", "", "area: missing"),
                badCase("x-min-not-below-max.json", AREA, AREA.replace("\"xMin\": 0", "\"xMin\": 10"), "area: xMin"),
                badCase("y-min-not-below-max.json", AREA, AREA.replace("\"yMin\": 0", "\"yMin\": 11"), "area: yMin"),
                badCase("step-zero.json", STEP, "\"step\": 0,", "step = 0"),
                badCase("step-negative.json", STEP, "\"step\": -0.5,", "step = -0.5"),
                badCase("step-not-a-number.json", STEP, "\"step\": \"half a metre\",", "field 'step': expected a number"),
                badCase("slip-above-one.json", NOISE, NOISE.replace("0.1", "1.5"), "noise: slip = 1.5"),
                badCase("slip-negative.json", NOISE, NOISE.replace("0.1", "-0.1"), "noise: slip = -0.1"),
                badCase("sigma-negative.json", NOISE, NOISE.replace("0.05", "-0.05"), "noise: sigma = -0.05"),
                badCase("discount-one.json", "\"discount\": 0.9", "\"discount\": 1", "discount = 1"),
                badCase("discount-zero.json", "\"discount\": 0.9", "\"discount\": 0", "discount = 0"),
                badCase("region-outside.json", GOAL, GOAL.replace("9.1", "10.1"), "regions[0] (goal)"),
                badCase("region-unknown-shape.json", GOAL, GOAL.replace("rect", "box"), "regions[0].shape"),
                badCase("region-missing-reward.json", GOAL, GOAL.replace(", \"reward\": 10", ""), "regions[0].reward: missing"),
                badCase("obstacle-outside.json", WALL, WALL.replace("\"yMax\": 10", "\"yMax\": 10.5"), "obstacles[0]"),
                badCase("start-in-obstacle.json", START, "\"start\": {\"x\": 4.12, \"y\": 5}", "start (4.12, 5.0) is inside obstacles[0]"),
                badCase("start-outside.json", START, "\"start\": {\"x\": -1, \"y\": 5}", "start (-1.0, 5.0) is outside the area"),
                badCase("no-free-space.json", WALL, "{\"shape\": \"rect\", \"xMin\": 0, \"xMax\": 6, \"yMin\": 0, \"yMax\": 10}, "
                        + "{\"shape\": \"circle\", \"cx\": 8, \"cy\": 5, \"r\": 0.5}, "
                        + "{\"shape\": \"rect\", \"xMin\": 5.5, \"xMax\": 10, \"yMin\": 0, \"yMax\": 10}", "obstacles cover the whole area"),
                badCase("transitions-zero.json", EXPLORATION, "\"transitions\": 0, \"episodeLength\": 40", "exploration: transitions = 0"),
                badCase("transitions-not-integer.json", EXPLORATION, "\"transitions\": 200.5, \"episodeLength\": 40",
                        "field 'exploration.transitions': expected an integer"),
                badCase("episode-length-negative.json", EXPLORATION, "\"transitions\": 200, \"episodeLength\": -3",
                        "exploration: episodeLength = -3"),
                // issue 13, items 2, 10 and 14
                badCase("name-climbs-out.json", NAME, "\"name\": \"../../../../esc\"", "name '../../../../esc' must be a plain file name"),
                badCase("name-a-number.json", NAME, "\"name\": 42", "field 'name': expected a string"),
                badCase("name-with-nul.json", NAME, "\"name\": \"a\\u0000b\"", "name 'a\\u0000b' must be a plain file name"),
                badCase("name-dot-dot.json", NAME, "\"name\": \"..\"", "name '..' must be a plain file name"),
                badCase("step-null.json", STEP, "\"step\": null,", "field 'step' is null; give a value or leave the field out"),
                badCase("step-larger-than-area.json", STEP, "\"step\": 50,", "step = 50.0 must be smaller than the area's sides"),
                badCase("step-1e308.json", STEP, "\"step\": 1e308,", "step = 1.0E308 must be smaller than the area's sides"),
                badCase("sigma-huge.json", NOISE, NOISE.replace("0.05", "1000000"), "noise.sigma = 1000000.0 must be at most the step"),
                badCase("area-1e308.json", AREA, "\"area\": {\"xMin\": -1e308, \"xMax\": 1e308, \"yMin\": -1e308, \"yMax\": 1e308}",
                        "the area's sides Infinity x Infinity m must be finite"),
                badCase("step-nan.json", STEP, "\"step\": NaN,", "'NaN' is not a number JSON allows"),
                badCase("sigma-infinity.json", NOISE, NOISE.replace("0.05", "Infinity"), "'Infinity' is not a number JSON allows"));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("badScenarios")
    void aBadScenarioIsBadInputNamingFileAndField(String file, String text, String expected, @TempDir Path dir) {
        Path out = dir.resolve("e.arff");
        Path scenario = bad(dir, file, text);
        CliHarness.Result r = run("explore", scenario.toString(), "--out", out.toString());
        assertEquals(Cli.BAD_INPUT, r.status(), r.err());
        String line = r.err().strip();
        assertEquals(1, line.lines().count(), "one line: " + line);
        assertTrue(line.startsWith("qualmdp: " + scenario), line);
        assertTrue(line.contains(expected), "expected '" + expected + "' in: " + line);
        assertFalse(Files.exists(out));
    }

    @Test
    void malformedJsonNamesLineAndColumn(@TempDir Path dir) {
        CliHarness.Result r = run("explore", bad(dir, "malformed.json", edit(STEP, "\"step\": 0.5")).toString());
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
