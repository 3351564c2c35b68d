package io.github.qualmdp.bench;

import io.github.qualmdp.cli.ScenarioFlags;
import io.github.qualmdp.cli.VersionProvider;
import io.github.qualmdp.data.TransitionIO;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code BenchMain learn}: {@code learn} on a large log, in child JVMs measured from outside
 * (CPU time of the whole JVM, peak memory; {@link ChildRun}), optionally side by side with another
 * build's jar ({@code --baseline-jar}), alternating the two, the same number of runs each. The log
 * is explored once with this build and kept in the work folder for the next call.
 */
@Command(name = "learn", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = {"Times 'learn' on an explored log (ARFF or CSV) in child JVMs: CPU seconds (all threads),",
            "wall seconds and peak memory per run, medians, and the ratio to --baseline-jar run alternately."})
public final class BenchLearnCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(index = "0", arity = "0..1", paramLabel = "SCENARIO", defaultValue = Scenarios.DEFAULT,
            description = ScenarioFlags.SCENARIO + ", explored for the log (default: ${DEFAULT-VALUE}).")
    String scenario;

    @Option(names = "--transitions", paramLabel = "N", defaultValue = "1000000",
            description = "Transitions in the log (default: ${DEFAULT-VALUE}).")
    int transitions;

    @Option(names = "--format", paramLabel = "FMT", defaultValue = "arff",
            description = "Log format: arff or csv (default: ${DEFAULT-VALUE}).")
    String format;

    @Option(names = "--data", paramLabel = "LOG", description = "Use this log instead of exploring one.")
    Path data;

    @Option(names = "--repeat", paramLabel = "N", defaultValue = "3",
            description = "Runs of each build (default: ${DEFAULT-VALUE}).")
    int repetitions;

    @Option(names = "--baseline-jar", paramLabel = "JAR", description = "Another build to run alternately with this one.")
    Path baseline;

    @Option(names = "--xmx", paramLabel = "SIZE",
            description = "Heap limit of the child JVMs, e.g. 2g; without it, Java's own.")
    String xmx;

    @Option(names = "--work", paramLabel = "DIR", defaultValue = "output/bench-learn",
            description = "Folder for the log and the runs' output (default: ${DEFAULT-VALUE}).")
    Path work;

    @Option(names = "--learn-args", split = " ", paramLabel = "ARGS",
            description = "Extra arguments for learn on both sides (space-separated), e.g. \"--no-grid\".")
    List<String> learnArgs = new ArrayList<>();

    @Option(names = "--this-args", split = " ", paramLabel = "ARGS",
            description = "Extra arguments for learn on this build only (space-separated), e.g. \"--j48-sample 0\".")
    List<String> thisArgs = new ArrayList<>();

    @Override
    public Integer call() {
        PrintWriter out = spec.commandLine().getOut();
        if (!format.equals("arff") && !format.equals("csv")) {
            throw new InvalidInputException("--format: '" + format + "', expected arff or csv");
        }
        if (repetitions < 1) {
            throw new InvalidInputException("--repeat must be >= 1, got " + repetitions);
        }
        if (baseline != null && !Files.isRegularFile(baseline)) {
            throw InvalidInputException.at(baseline, "no such jar");
        }
        Path log = data != null ? data : explored(out);
        List<String> jvm = xmx == null ? List.of() : List.of("-Xmx" + xmx);
        double[][] cpu = new double[2][repetitions];
        long[] rss = new long[2];
        boolean failed = false;
        for (int rep = 0; rep < repetitions; rep++) {
            // alternate which build goes first, so that neither always runs on a warmer machine
            for (int k = 0; k < 2; k++) {
                int side = (rep % 2 == 0) ? k : 1 - k;
                if (side == 1 && baseline == null) {
                    continue;
                }
                // learn clears its own earlier run there (a folder qualmdp cannot prove its own is refused)
                Path dir = work.resolve("run-" + (side == 0 ? "this" : "baseline"));
                List<String> args = new ArrayList<>(List.of("learn", "--data", log.toString(), "--out", dir.toString()));
                args.addAll(learnArgs);
                if (side == 0) {
                    args.addAll(thisArgs);
                }
                List<String> cmd = side == 0 ? ChildRun.self(jvm, args) : ChildRun.jar(baseline, jvm, args);
                ChildRun.Result r = ChildRun.run(cmd, work);
                cpu[side][rep] = r.cpuSeconds();
                rss[side] = Math.max(rss[side], r.maxRssBytes());
                out.printf(Locale.ROOT, "%-8s run %d: %s%n", side == 0 ? "this" : "baseline", rep + 1, r.figures());
                if (r.status() != 0) {
                    failed = true;
                    out.println("  " + r.err().strip().replace("\n", "\n  "));
                } else if (rep == 0) {
                    r.out().lines().filter(l -> l.contains("q-states") || l.startsWith("reward tree"))
                            .forEach(l -> out.println("  " + l));
                }
                out.flush();
            }
        }
        double mine = ChildRun.median(cpu[0]);
        out.printf(Locale.ROOT, "learn %s (%s, %,d bytes)%s: this build median cpu %.2f s, peak RSS %d MB%n",
                log.getFileName(), format, size(log), xmx == null ? "" : " -Xmx" + xmx, mine, rss[0] >> 20);
        if (baseline != null) {
            double theirs = ChildRun.median(cpu[1]);
            out.printf(Locale.ROOT, "baseline %s: median cpu %.2f s, peak RSS %d MB; this build uses %s%n",
                    baseline.getFileName(), theirs, rss[1] >> 20, ChildRun.cpuAgainst(mine, theirs));
        }
        out.flush();
        return failed ? 1 : 0;
    }

    private Path explored(PrintWriter out) {
        Scenario s = Scenarios.load(scenario);
        Path log = work.resolve(String.format(Locale.ROOT, "%s-%d.%s", s.name().replaceAll("[^A-Za-z0-9._-]", "_"),
                transitions, format));
        if (!Files.isRegularFile(log)) {
            out.printf(Locale.ROOT, "exploring %s: %,d transitions -> %s%n", s.name(), transitions, log);
            out.flush();
            TransitionIO.write(Explorer.explore(new World(s), transitions, s.exploration().episodeLength(),
                    s.exploration().seed(), null), s.name(), log, false);
        }
        return log;
    }

    private static long size(Path p) {
        try {
            return Files.size(p);
        } catch (IOException e) {
            return -1;
        }
    }
}
