package io.github.qualmdp.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.files.InvalidInputException;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Collectors;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ScenariosTest {
    @Test
    void bundledNamesAreExactlyTheFilesOfTheScenariosFolder() throws IOException {
        try (Stream<Path> s = Files.list(Path.of("scenarios"))) {
            List<String> files = s.map(p -> p.getFileName().toString()).filter(n -> n.endsWith(".json"))
                    .map(n -> n.substring(0, n.length() - 5)).sorted().collect(Collectors.toList());
            assertEquals(files, Scenarios.bundledNames().stream().sorted().collect(Collectors.toList()));
        }
        assertTrue(Scenarios.bundledNames().contains(Scenarios.DEFAULT));
    }

    @Test
    void everyBundledScenarioLoadsAndFitsThePaper() {
        for (String name : Scenarios.bundledNames()) {
            Scenario s = Scenarios.load(name);
            assertEquals(name, s.name());
            assertFalse(s.description().isBlank(), name);
            assertEquals(new Area(0, 10, 0, 10), s.area(), name);
            assertEquals(0.5, s.step(), name);
            assertEquals(0.9, s.discount(), name);
            assertFalse(s.regions().isEmpty(), name);
            assertTrue(s.regions().stream().anyMatch(r -> r.reward() > 0), name + " has a goal");
            long circles = s.regions().stream().filter(r -> r.shape() instanceof Circle).count();
            assertTrue(circles <= 1, name);
            for (Region r : s.regions()) {
                Shape sh = r.shape();
                assertTrue(sh.maxX() - sh.minX() >= 1.2 && sh.maxY() - sh.minY() >= 1.2, name + " " + r.name());
                for (Shape o : s.obstacles()) {
                    // no region is hidden under an obstacle: its centre is free
                    double cx = (sh.minX() + sh.maxX()) / 2;
                    double cy = (sh.minY() + sh.maxY()) / 2;
                    assertFalse(o.contains(cx, cy), name + " " + r.name());
                }
            }
            // the same file read from disk gives the same scenario
            assertEquals(s, Scenarios.load("scenarios/" + name + ".json"));
        }
        Scenario mixed = Scenarios.load("mixed");
        assertTrue(mixed.obstacles().stream().anyMatch(o -> o.maxX() - o.minX() < 0.1 || o.maxY() - o.minY() < 0.1),
                "mixed has a thin wall");
        assertTrue(Scenarios.load("goals-and-pits").regions().stream().anyMatch(r -> r.reward() < 0));
    }

    @Test
    void unknownNameListsTheBundledOnes() {
        InvalidInputException e = assertThrows(InvalidInputException.class, () -> Scenarios.load("no-such-world"));
        assertTrue(e.getMessage().contains("no-such-world"));
        for (String n : Scenarios.bundledNames()) {
            assertTrue(e.getMessage().contains(n), e.getMessage());
        }
    }

    @Test
    void defaultsApplyToOmittedFields(@TempDir Path dir) throws IOException {
        Path f = dir.resolve("tiny.json");
        Files.writeString(f, "{\"area\": {\"xMin\": 0, \"xMax\": 4, \"yMin\": 0, \"yMax\": 3},"
                + " \"regions\": [{\"shape\": \"circle\", \"cx\": 2, \"cy\": 1.5, \"r\": 1, \"reward\": 2}],"
                + " \"exploration\": {\"transitions\": 77}}");
        Scenario s = Scenarios.load(f.toString());
        assertEquals("tiny", s.name());
        assertEquals("", s.description());
        assertEquals(Scenario.DEFAULT_STEP, s.step());
        assertEquals(Noise.defaults(), s.noise());
        assertEquals(new Point(0.25, 0.25), s.start());
        assertEquals(0, s.defaultReward());
        assertEquals("region1", s.regions().get(0).name());
        assertTrue(s.obstacles().isEmpty());
        assertTrue(s.boundSensors());
        assertEquals(Scenario.DEFAULT_DISCOUNT, s.discount());
        assertEquals(new Exploration(77, Exploration.DEFAULT_EPISODE_LENGTH, Exploration.DEFAULT_SEED),
                s.exploration());
    }
}
