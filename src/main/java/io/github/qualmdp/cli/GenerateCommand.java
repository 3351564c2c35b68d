package io.github.qualmdp.cli;

import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.ScenarioWriter;
import io.github.qualmdp.scenario.WorldFamily;
import io.github.qualmdp.scenario.WorldGenerator;

import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code qualmdp generate}: writes the generated worlds of a family for a list of seeds, one
 * scenario file {@code DIR/<family>-<seed>.json} per seed (atomically; an existing file only with
 * {@code --force}, and then no file is written unless all may be), and prints one line per world.
 */
@Command(name = "generate", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = {"Writes generated worlds: one scenario file DIR/<family>-<seed>.json per seed.",
            "%nA world is a function of its family and seed (byte-identical files); its exploration seed is its "
                + "own seed. Every world has its start in free space, connected free space and every goal and pit "
                + "reachable from the start.%n"})
public final class GenerateCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Option(names = "--family", paramLabel = "F",
            description = "World family: standard, open (no obstacles) or walls (3-6 structures) (default: ${DEFAULT-VALUE}).")
    String family = WorldFamily.DEFAULT;

    @Option(names = "--seeds", required = true, paramLabel = "SEEDS", converter = SeedList.Converter.class,
            description = "Seeds of the worlds: numbers and inclusive ranges, e.g. 1-100, 1,5,9 or 1001-1300.")
    SeedList seeds;

    @Option(names = "--out", required = true, paramLabel = "DIR", description = "Folder of the scenario files.")
    Path out;

    @Option(names = "--force", description = "Overwrite world files that exist.")
    boolean force;

    @Override
    public Integer call() {
        PrintWriter w = spec.commandLine().getOut();
        WorldFamily f;
        try {
            f = WorldFamily.named(family);
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException("--family: " + e.getMessage());
        }
        if (Files.exists(out) && !Files.isDirectory(out)) {
            throw new InvalidInputException(out + ": is a file, expected a folder");
        }
        List<Path> targets = new ArrayList<>();
        for (long s : seeds.seeds()) {
            Path target = out.resolve(WorldGenerator.name(f, s) + ".json");
            OutputFiles.checkWritable(target, force);
            targets.add(target);
        }
        List<Scenario> worlds = new GeneratedWorlds(f, null, seeds).worlds();
        for (int i = 0; i < worlds.size(); i++) {
            Scenario s = worlds.get(i);
            OutputFiles.writeString(targets.get(i), force, ScenarioWriter.json(s));
            long goals = s.regions().stream().filter(r -> r.reward() > 0).count();
            long pits = s.regions().stream().filter(r -> r.reward() < 0).count();
            w.printf(Locale.ROOT, "%s: %d %s, %d %s, %d %s -> %s%n", s.name(), goals, goals == 1 ? "goal" : "goals",
                    pits, pits == 1 ? "pit" : "pits", s.obstacles().size(),
                    s.obstacles().size() == 1 ? "obstacle" : "obstacles", targets.get(i));
        }
        w.printf(Locale.ROOT, "wrote %d %s of family %s to %s%n", worlds.size(), worlds.size() == 1 ? "world" : "worlds",
                f.name(), out);
        w.flush();
        return 0;
    }
}
