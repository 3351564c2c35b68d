package io.github.qualmdp.cli;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.TransitionIO;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.files.RunFolder;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code qualmdp explore}: random exploration of a scenario's world into an exploration ARFF. */
@Command(name = "explore", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        sortOptions = false,
        description = {
            "Explores a scenario's simulated world at random and writes the transitions as an ARFF file "
                + "(or CSV, for an --out name ending in .csv) (x_t, y_t, boundX_t, boundY_t, action, x_t1, y_t1, boundX_t1, boundY_t1, reward), "
                + "the input of 'qualmdp learn'. Episodes start at uniformly drawn free positions and take "
                + "uniformly random actions; the same scenario and seed give a byte-identical file.",
            ""},
        footer = {"", "Bundled scenarios: one-goal, multi-goal, goals-and-pits, mixed, u-trap, many-goals, walls-with-gaps.",
            "Example: qualmdp explore mixed --transitions 50000 --seed 7"})
public final class ExploreCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(index = "0", arity = "0..1", paramLabel = "SCENARIO", defaultValue = Scenarios.DEFAULT,
            description = ScenarioFlags.SCENARIO + " (default: ${DEFAULT-VALUE}).")
    String scenario;

    @Option(names = "--out", paramLabel = "FILE",
            description = "Output file: CSV when it ends in .csv, else ARFF (default: output/<scenario name>/exploration.arff).")
    Path out;

    @Option(names = "--seed", paramLabel = "N",
            description = "Seed of every random choice (default: the scenario's exploration.seed).")
    Long seed;

    @Option(names = "--transitions", paramLabel = "N",
            description = "Number of transitions (rows) to collect (default: the scenario's exploration.transitions).")
    Integer transitions;

    @Option(names = "--episode-length", paramLabel = "N",
            description = "Steps per episode before restarting at a random free position"
                    + " (default: the scenario's exploration.episodeLength).")
    Integer episodeLength;

    @Option(names = "--force", description = "Overwrite the output file if it exists.")
    boolean force;

    @Option(names = "--quiet", description = OutputFlags.QUIET)
    boolean quiet;

    @Override
    public Integer call() {
        Scenario s = Scenarios.load(scenario);
        int n = transitions != null ? transitions : s.exploration().transitions();
        int len = episodeLength != null ? episodeLength : s.exploration().episodeLength();
        long sd = seed != null ? seed : s.exploration().seed();
        if (n <= 0) {
            throw new picocli.CommandLine.ParameterException(spec.commandLine(),
                    "--transitions must be > 0, got " + n);
        }
        if (len <= 0) {
            throw new picocli.CommandLine.ParameterException(spec.commandLine(),
                    "--episode-length must be > 0, got " + len);
        }
        io.github.qualmdp.scenario.Exploration.requireFits(transitions != null ? "--transitions"
                : "the scenario's exploration.transitions", n);
        Path file = out != null ? out : defaultOut(s);
        OutputFiles.checkWritable(file, force);
        Path dir = file.toAbsolutePath().getParent();
        boolean created = !Files.isDirectory(dir);
        try {
            Files.createDirectories(dir);
        } catch (IOException e) {
            throw new InvalidInputException(file + ": cannot create its folder " + dir + ": " + e.getMessage(), e);
        }
        TransitionDataset data;
        boolean done = false;
        try {
            warnOfStrayTemporaries(dir, file.getFileName().toString());
            World w = new World(s);
            try (io.github.qualmdp.learn.Stages.Stage p = Progress.of(spec.commandLine().getErr(), quiet).live()
                    .begin("explore " + s.name(), n)) {
                data = Explorer.explore(w, n, len, sd, p::progress);
            }
            TransitionIO.write(data, s.name(), file, force);
            done = true;
        } finally {
            if (created && !done) {
                try {
                    Files.deleteIfExists(dir);
                } catch (IOException e) {
                    // not empty: leave it
                }
            }
        }
        spec.commandLine().getOut().println("explored " + s.name() + ": " + data.size()
                + " transitions (episodes of " + len + ", seed " + sd + ") -> " + file);
        spec.commandLine().getOut().flush();
        return 0;
    }

    /**
     * Names, in one warning line, the files next to the output named like its temporaries. They are
     * left in place: this process's own write deletes its temporary itself when it fails, and a name
     * alone does not prove a file a killed explore's rather than a user's.
     */
    private void warnOfStrayTemporaries(Path dir, String fileName) {
        List<String> strays = OutputFiles.temporariesOf(dir, fileName);
        if (strays.isEmpty()) {
            return;
        }
        String names = String.join(", ", strays.stream().map(n -> dir.resolve(n).toString()).toList());
        spec.commandLine().getErr().println("qualmdp: warning: " + names + (strays.size() == 1
                ? ": a temporary a killed run may have left; delete it if it is not yours"
                : ": temporaries a killed run may have left; delete them if they are not yours"));
        spec.commandLine().getErr().flush();
    }

    /** {@code output/<scenario name>/exploration.arff}, the name reduced to letters, digits, '.', '_' and '-'. */
    static Path defaultOut(Scenario s) {
        return RunFolder.defaultFolder(s.name()).resolve(RunFolder.EXPLORATION);
    }
}
