package io.github.qualmdp.bench;

import io.github.qualmdp.cli.ScenarioFlags;
import io.github.qualmdp.cli.VersionProvider;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.TransitionIO;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Locale;
import java.util.concurrent.Callable;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code BenchMain explore}: speed of random exploration and of writing its ARFF in this JVM;
 * with {@code --baseline-jar}, the whole {@code explore} command in child JVMs, this build and the
 * baseline alternately, measured from outside ({@link ChildRun}: CPU time of every thread).
 */
@Command(name = "explore", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = {"Times the random exploration of a scenario (default 1,000,000 transitions): warm-up,",
            "then repetitions; prints the median time and rows/s, then the time to write the ARFF",
            "(to a temporary file, deleted afterwards). With --baseline-jar, also runs 'explore' to an ARFF",
            "in child JVMs, this build and the baseline alternately, and prints their CPU time and ratio."})
public final class BenchExploreCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(index = "0", arity = "0..1", paramLabel = "SCENARIO", defaultValue = "mixed",
            description = ScenarioFlags.SCENARIO + " (default: ${DEFAULT-VALUE}).")
    String scenario;

    @Option(names = "--transitions", paramLabel = "N", defaultValue = "1000000",
            description = "Transitions per run (default: ${DEFAULT-VALUE}).")
    int transitions;

    @Option(names = "--repeat", paramLabel = "N", defaultValue = "5",
            description = "Timed runs after the warm-up (default: ${DEFAULT-VALUE}).")
    int repetitions;

    @Option(names = "--no-write", description = "Skip timing the ARFF writing.")
    boolean noWrite;

    @Option(names = "--baseline-jar", paramLabel = "JAR",
            description = "Another build whose 'explore' command is timed against this build's in child JVMs.")
    Path baseline;

    @Option(names = "--work", paramLabel = "DIR", defaultValue = "output/bench-explore",
            description = "Folder for the child runs' files (default: ${DEFAULT-VALUE}).")
    Path work;

    @Override
    public Integer call() {
        Scenario s = Scenarios.load(scenario);
        World w = new World(s);
        PrintWriter out = spec.commandLine().getOut();
        int len = s.exploration().episodeLength();
        long sink = 0;
        for (int i = 0; i < 2; i++) {
            sink += Explorer.explore(w, transitions, len, i, null).size();
        }
        double[] secs = new double[Math.max(1, repetitions)];
        TransitionDataset last = null;
        for (int i = 0; i < secs.length; i++) {
            long t0 = System.nanoTime();
            last = Explorer.explore(w, transitions, len, 100 + i, null);
            secs[i] = (System.nanoTime() - t0) / 1e9;
            sink += last.size();
        }
        Arrays.sort(secs);
        double med = secs[secs.length / 2];
        out.printf(Locale.ROOT, "explore %s: %,d transitions, median %.3f s over %d runs (min %.3f, max %.3f),"
                        + " %,.0f rows/s%n", s.name(), transitions, med, secs.length, secs[0],
                secs[secs.length - 1], transitions / med);
        if (!noWrite) {
            try {
                Path tmp = Files.createTempFile("qualmdp-bench-", ".arff");
                try {
                    long t0 = System.nanoTime();
                    TransitionIO.writeArff(last, s.name(), tmp, true);
                    double ws = (System.nanoTime() - t0) / 1e9;
                    out.printf(Locale.ROOT, "write ARFF: %.3f s, %,d bytes (%,.0f rows/s)%n", ws, Files.size(tmp),
                            transitions / ws);
                } finally {
                    Files.deleteIfExists(tmp);
                }
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }
        if (sink == 42) {
            out.println();
        }
        out.flush();
        if (baseline != null) {
            return children(s, out);
        }
        return 0;
    }

    /** {@code explore} to an ARFF in child JVMs, alternately this build and the baseline. */
    private int children(Scenario s, PrintWriter out) {
        if (!Files.isRegularFile(baseline)) {
            throw io.github.qualmdp.files.InvalidInputException.at(baseline, "no such jar");
        }
        int reps = Math.max(1, repetitions);
        double[][] cpu = new double[2][reps];
        boolean failed = false;
        // the children's logs go to a folder of this run's own: files of the user's in --work stay as they are
        Path files;
        try {
            files = Files.createTempDirectory(Files.createDirectories(work), "bench-explore-");
        } catch (IOException e) {
            throw new io.github.qualmdp.files.InvalidInputException(work + ": cannot make a folder there: "
                    + e.getMessage(), e);
        }
        Path mineFile = files.resolve("this.arff");
        Path theirsFile = files.resolve("baseline.arff");
        boolean same;
        try {
            for (int rep = 0; rep < reps; rep++) {
                for (int k = 0; k < 2; k++) {
                    int side = rep % 2 == 0 ? k : 1 - k;
                    Path file = side == 0 ? mineFile : theirsFile;
                    java.util.List<String> args = java.util.List.of("explore", scenario, "--transitions",
                            Integer.toString(transitions), "--out", file.toString(), "--force");
                    ChildRun.Result r = ChildRun.run(side == 0 ? ChildRun.self(java.util.List.of(), args)
                            : ChildRun.jar(baseline, java.util.List.of(), args), work);
                    cpu[side][rep] = r.cpuSeconds();
                    failed |= r.status() != 0;
                    out.printf(Locale.ROOT, "explore %-8s run %d: %s%n", side == 0 ? "this" : "baseline", rep + 1,
                            r.figures());
                    out.flush();
                }
            }
            same = Files.isRegularFile(mineFile) && Files.isRegularFile(theirsFile)
                    && Arrays.equals(Files.readAllBytes(mineFile), Files.readAllBytes(theirsFile));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        } finally {
            try {
                Files.deleteIfExists(mineFile);
                Files.deleteIfExists(theirsFile);
                Files.deleteIfExists(files);
            } catch (IOException e) {
                // a file left in the run's own folder: harmless
            }
        }
        double mine = ChildRun.median(cpu[0]);
        double theirs = ChildRun.median(cpu[1]);
        out.printf(Locale.ROOT, "explore %s %,d transitions to ARFF: this build median cpu %.2f s, baseline %.2f s: "
                + "%s; the two files are %s%n", s.name(), transitions, mine, theirs, ChildRun.cpuAgainst(mine, theirs),
                same ? "byte-identical" : "different");
        out.flush();
        return failed ? 1 : 0;
    }
}
