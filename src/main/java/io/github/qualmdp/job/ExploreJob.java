package io.github.qualmdp.job;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.TransitionIO;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.files.RunLayout;
import io.github.qualmdp.learn.Stages;
import io.github.qualmdp.scenario.Exploration;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.sim.Explorer;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Objects;

/**
 * Random exploration of a simulated system (a scenario's robot world or a control system, through
 * the one seam {@code sim.DynamicSystem}) into an exploration log (ARFF, or CSV for a name ending
 * in {@code .csv}): the use case of {@code qualmdp explore}. The same system and seed give a
 * byte-identical file.
 */
public final class ExploreJob {
    /**
     * What to explore and where to write.
     *
     * @param system          the system explored
     * @param transitions     rows to collect, above 0
     * @param transitionsFrom where {@code transitions} came from, as an error names it ({@code --transitions}
     *                        or the system's default)
     * @param episodeLength steps per episode, above 0
     * @param seed          seed of every random choice
     * @param out           the output file
     * @param force         overwrite it if it exists
     */
    public record Settings(SimulatedSystem system, int transitions, String transitionsFrom, int episodeLength, long seed,
                           Path out, boolean force) {
        public Settings {
            Objects.requireNonNull(system, "system");
            Objects.requireNonNull(transitionsFrom, "transitionsFrom");
            Objects.requireNonNull(out, "out");
            if (transitions <= 0) {
                throw new InvalidInputException("--transitions must be > 0, got " + transitions);
            }
            if (episodeLength <= 0) {
                throw new InvalidInputException("--episode-length must be > 0, got " + episodeLength);
            }
        }

        /**
         * The settings, each value not given (null) the system's, the file
         * {@code output/<system name>/exploration.arff} by default.
         */
        public static Settings of(SimulatedSystem s, Integer transitions, Integer episodeLength, Long seed, Path out,
                                  boolean force) {
            Objects.requireNonNull(s, "system");
            return new Settings(s, transitions != null ? transitions : s.defaultTransitions(),
                    transitions != null ? "--transitions" : s.transitionsOrigin(),
                    episodeLength != null ? episodeLength : s.defaultEpisodeLength(),
                    seed != null ? seed : s.defaultSeed(), out != null ? out : defaultOut(s.name()), force);
        }

    }

    /** What was explored: the system's name, the rows, the episode length, the seed and the file. */
    public record Result(String scenario, int transitions, int episodeLength, long seed, Path file) {
    }

    private final Settings st;
    private final Reporter reporter;

    public ExploreJob(Settings settings, Reporter reporter) {
        this.st = Objects.requireNonNull(settings, "settings");
        this.reporter = Objects.requireNonNull(reporter, "reporter");
    }

    /**
     * Explores and writes the file (atomically: on an error, no file and no folder created for it); an
     * exploration the Java heap cannot hold is refused first.
     */
    public Result run() {
        Exploration.requireFits(st.transitionsFrom(), st.transitions());
        SimulatedSystem s = st.system();
        Path file = st.out();
        OutputFiles.checkWritable(file, st.force());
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
            try (Stages.Stage p = reporter.live().begin("explore " + s.name(), st.transitions())) {
                data = Explorer.explore(s.dynamics(), st.transitions(), st.episodeLength(), st.seed(), p::progress);
            }
            TransitionIO.write(data, s.name(), file, st.force());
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
        return new Result(s.name(), data.size(), st.episodeLength(), st.seed(), file);
    }

    /**
     * Names, in one warning, the files next to the output named like its temporaries. They are left
     * in place: this process's own write deletes its temporary itself when it fails, and a name alone
     * does not prove a file a killed explore's rather than a user's.
     */
    private void warnOfStrayTemporaries(Path dir, String fileName) {
        List<String> strays = OutputFiles.temporariesOf(dir, fileName);
        if (strays.isEmpty()) {
            return;
        }
        String names = String.join(", ", strays.stream().map(n -> dir.resolve(n).toString()).toList());
        reporter.warn(names + (strays.size() == 1
                ? ": a temporary a killed run may have left; delete it if it is not yours"
                : ": temporaries a killed run may have left; delete them if they are not yours"));
    }

    /** {@code output/<scenario name>/exploration.arff}, the name reduced to letters, digits, '.', '_' and '-'. */
    public static Path defaultOut(Scenario s) {
        return defaultOut(s.name());
    }

    /** {@code output/<name>/exploration.arff}, the name reduced to letters, digits, '.', '_' and '-'. */
    static Path defaultOut(String name) {
        return RunLayout.defaultFolder(name).resolve(RunLayout.EXPLORATION);
    }
}
