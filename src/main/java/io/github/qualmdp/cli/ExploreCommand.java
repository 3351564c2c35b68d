package io.github.qualmdp.cli;

import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.job.ExploreJob;
import io.github.qualmdp.job.SimulatedSystem;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;

import java.nio.file.Path;
import java.util.concurrent.Callable;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code qualmdp explore}: parses the flags, runs the {@link ExploreJob} and says what it wrote. */
@Command(name = "explore", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        sortOptions = false,
        description = {
            "Explores a scenario's simulated world at random and writes the transitions as an ARFF file "
                + "(or CSV, for an --out name ending in .csv) (x_t, y_t, boundX_t, boundY_t, action, x_t1, y_t1, boundX_t1, boundY_t1, reward), "
                + "the input of 'qualmdp learn'. Episodes start at uniformly drawn free positions and take "
                + "uniformly random actions; the same scenario and seed give a byte-identical file. With --system, "
                + "a control system is explored instead, from its own starts, its log's columns its state variables.",
            ""},
        footer = {"", "Bundled scenarios: one-goal, multi-goal, goals-and-pits, mixed, u-trap, many-goals, walls-with-gaps.",
            "Example: qualmdp explore mixed --transitions 50000 --seed 7"})
public final class ExploreCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(index = "0", arity = "0..1", paramLabel = "SCENARIO", defaultValue = Scenarios.DEFAULT,
            description = ScenarioFlags.SCENARIO + " (default: ${DEFAULT-VALUE}).")
    String scenario;

    @Mixin
    SystemFlag system = new SystemFlag();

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

    @Mixin
    ForceFlag force = new ForceFlag();

    @Mixin
    QuietFlag quiet = new QuietFlag();

    @Override
    public Integer call() {
        SimulatedSystem s = system.resolve(spec, scenario, null);
        ExploreJob.Settings settings;
        try {
            settings = ExploreJob.Settings.of(s, transitions, episodeLength, seed, out, force.force);
        } catch (InvalidInputException e) {
            // a count out of range is a usage error here, as it always was: its line and the help hint
            throw new picocli.CommandLine.ParameterException(spec.commandLine(), e.getMessage());
        }
        ExploreJob.Result r = new ExploreJob(settings, quiet.progress(spec)).run();
        spec.commandLine().getOut().println("explored " + r.scenario() + ": " + r.transitions()
                + " transitions (episodes of " + r.episodeLength() + ", seed " + r.seed() + ") -> " + r.file());
        spec.commandLine().getOut().flush();
        return 0;
    }

    /** {@code output/<scenario name>/exploration.arff} ({@link ExploreJob#defaultOut}). */
    static Path defaultOut(Scenario s) {
        return ExploreJob.defaultOut(s);
    }
}
