package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.scenario.ScenarioWriter;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.scenario.WorldFamily;
import io.github.qualmdp.scenario.WorldGenerator;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class GenerateCommandTest {
    @TempDir
    Path tmp;

    @Test
    void writesOneFilePerSeedAndPrintsOneLinePerWorld() throws IOException {
        Path dir = tmp.resolve("worlds");
        CliHarness.Result r = CliHarness.run("generate", "--seeds", "1-3,9", "--out", dir.toString());
        assertEquals(0, r.status(), r.err());
        List<String> lines = r.out().lines().toList();
        assertEquals(5, lines.size(), r.out());
        for (int i = 0; i < 4; i++) {
            long seed = List.of(1L, 2L, 3L, 9L).get(i);
            Path f = dir.resolve("standard-" + seed + ".json");
            String expected = ScenarioWriter.json(WorldGenerator.generate(WorldFamily.standard(), seed));
            assertEquals(expected, Files.readString(f), f + " is the generator's world, byte for byte");
            assertEquals(WorldGenerator.generate(WorldFamily.standard(), seed), Scenarios.load(f.toString()));
            assertTrue(lines.get(i).matches("standard-" + seed + ": \\d+ goals?, \\d+ pits?, \\d+ obstacles? -> .*"),
                    lines.get(i));
        }
        assertEquals("wrote 4 worlds of family standard to " + dir, lines.get(4));
        try (var s = Files.list(dir)) {
            assertEquals(4, s.count(), "no temporary files left");
        }
    }

    @Test
    void refusesToOverwriteWithoutForceAndWritesNothingThen() throws IOException {
        Path dir = tmp.resolve("w");
        Files.createDirectories(dir);
        Path mine = dir.resolve("standard-2.json");
        Files.writeString(mine, "my own file");
        CliHarness.Result r = CliHarness.run("generate", "--seeds", "1-3", "--out", dir.toString());
        assertEquals(2, r.status());
        assertEquals("qualmdp: " + mine + ": exists; pass --force to overwrite it", r.err().strip());
        assertEquals("my own file", Files.readString(mine));
        assertTrue(!Files.exists(dir.resolve("standard-1.json")), "nothing is written when one file may not be");
        CliHarness.Result forced = CliHarness.run("generate", "--seeds", "1-3", "--out", dir.toString(), "--force");
        assertEquals(0, forced.status(), forced.err());
        assertEquals(ScenarioWriter.json(WorldGenerator.generate(WorldFamily.standard(), 2)), Files.readString(mine));
    }

    @Test
    void otherFamiliesAndBadInput() throws IOException {
        Path dir = tmp.resolve("f");
        CliHarness.Result r = CliHarness.run("generate", "--family", "open", "--seeds", "4", "--out", dir.toString());
        assertEquals(0, r.status(), r.err());
        assertTrue(r.out().startsWith("open-4: "), r.out());
        assertTrue(r.out().contains(", 0 obstacles -> "), r.out());
        CliHarness.Result bad = CliHarness.run("generate", "--family", "forest", "--seeds", "4", "--out", dir.toString());
        assertEquals(2, bad.status());
        assertEquals("qualmdp: --family: no world family 'forest' (families: standard, open, walls)", bad.err().strip());
        for (String seeds : List.of("5-2", "x", "1,,2", "-3", "1-3,2", "")) {
            CliHarness.Result b = CliHarness.run("generate", "--seeds=" + seeds, "--out", dir.toString());
            assertEquals(2, b.status(), seeds);
            assertTrue(b.err().startsWith("qualmdp: Invalid value for option '--seeds'"), seeds + ": " + b.err());
        }
        Path file = tmp.resolve("a-file");
        Files.writeString(file, "x");
        CliHarness.Result notDir = CliHarness.run("generate", "--seeds", "1", "--out", file.toString());
        assertEquals(2, notDir.status());
        assertEquals("qualmdp: " + file + ": is a file, expected a folder", notDir.err().strip());
    }

    @Test
    void seedListsTakeNumbersAndRanges() {
        assertEquals(List.of(1L, 2L, 3L), SeedList.parse("1-3").seeds());
        assertEquals(List.of(1L, 5L, 9L), SeedList.parse("1,5,9").seeds());
        assertEquals(List.of(7L, 1001L, 1002L, 0L), SeedList.parse(" 7, 1001-1002 ,0").seeds());
        assertEquals(300, SeedList.parse("1001-1300").seeds().size());
        assertThrows(IllegalArgumentException.class, () -> SeedList.parse("3-1"));
        assertThrows(IllegalArgumentException.class, () -> SeedList.parse("1-3,3"));
        assertThrows(IllegalArgumentException.class, () -> SeedList.parse("1-"));
        assertThrows(IllegalArgumentException.class, () -> SeedList.parse("0-100000"));
        GeneratedWorlds g = GeneratedWorlds.parse("walls:4-5");
        assertEquals(WorldFamily.walls(), g.family());
        assertEquals(List.of(4L, 5L), g.seeds().seeds());
        assertEquals("walls:4-5", g.label());
        assertEquals(WorldFamily.standard(), GeneratedWorlds.parse("1-2").family());
        assertThrows(IllegalArgumentException.class, () -> GeneratedWorlds.parse("forest:1-2"));
    }
}
