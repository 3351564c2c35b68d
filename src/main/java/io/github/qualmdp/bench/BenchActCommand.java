package io.github.qualmdp.bench;

import io.github.qualmdp.cli.VersionProvider;
import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.learn.CompiledPolicy;
import io.github.qualmdp.learn.ModelJson;
import io.github.qualmdp.learn.PolicyQueries;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.QTree;

import java.io.BufferedReader;
import java.io.BufferedWriter;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Locale;
import java.util.SplittableRandom;
import java.util.concurrent.Callable;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code BenchMain act}: the speed of policy queries. Draws states uniformly inside a model's
 * domain into a temporary CSV, then times in this JVM reading the model and answering the file:
 * the first (cold) call, which is what one {@code act} call pays after the JVM starts, and the
 * median of warm repetitions, beside the time to read the same file's lines alone. The thread's CPU
 * time is printed beside the wall time: on a loaded machine it is the steadier figure. Then, unless
 * {@code --no-processes}, the costs a controller meets from outside ({@link StreamBench}): today's
 * {@code act --state} and {@code act --states} beside {@code act --stream}'s round trip and batch.
 */
@Command(name = "act", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = {"Times policy queries: reading a model and answering a CSV of random states inside its domain",
            "(cold, then the median of warm repetitions), beside reading the file's lines alone;",
            "then, in child JVMs, act --state, act --states and act --stream (round trip and batch) side by side."})
public final class BenchActCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Option(names = "--model", required = true, paramLabel = "MODEL", description = "A model.json written by run or learn.")
    Path model;

    @Option(names = "--rows", paramLabel = "N", defaultValue = "100000", description = "States to answer (default: ${DEFAULT-VALUE}).")
    int rows;

    @Option(names = "--repeat", paramLabel = "N", defaultValue = "5",
            description = "Warm runs after the cold one (default: ${DEFAULT-VALUE}).")
    int repetitions;

    @Option(names = "--seed", paramLabel = "N", defaultValue = "1", description = "Seed of the states (default: ${DEFAULT-VALUE}).")
    long seed;

    @Option(names = "--processes", negatable = true, defaultValue = "true", fallbackValue = "true",
            description = "Also time child JVMs as a controller meets them: act --state (a JVM a call), act --states on "
                + "the same states, act --stream's start-up, one-line round trip and piped batch (default: "
                + "${DEFAULT-VALUE}; --no-processes for the in-process figures alone).")
    boolean processes;

    @Option(names = "--calls", paramLabel = "N", defaultValue = "3",
            description = "act --state calls timed, each its own JVM (default: ${DEFAULT-VALUE}: each costs a start-up).")
    int calls;

    @Option(names = "--round-trips", paramLabel = "N", defaultValue = "1000",
            description = "One-line round trips timed on act --stream (default: ${DEFAULT-VALUE}).")
    int roundTrips;

    @Override
    public Integer call() {
        if (rows < 1 || repetitions < 1 || calls < 1 || roundTrips < 1) {
            throw new InvalidInputException("--rows, --repeat, --calls and --round-trips must be at least 1");
        }
        PrintWriter out = spec.commandLine().getOut();
        long t0 = System.nanoTime();
        long c0 = cpu();
        CompiledPolicy policy = ModelJson.readPolicy(model);
        double readColdCpu = (cpu() - c0) / 1e6;
        double readCold = ms(t0);
        PolicyQueries q = new PolicyQueries(policy, false);
        Path csv;
        try {
            csv = Files.createTempFile("qualmdp-bench-act-", ".csv");
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        try {
            writeStates(policy, csv);
            t0 = System.nanoTime();
            c0 = cpu();
            q.answer(csv, new BufferedWriter(Writer.nullWriter(), 1 << 16));
            double coldCpu = (cpu() - c0) / 1e6;
            double cold = ms(t0);
            double[] warm = new double[repetitions];
            double[] warmCpu = new double[repetitions];
            double[] lines = new double[repetitions];
            double[] read = new double[repetitions];
            long sink = 0;
            for (int i = 0; i < repetitions; i++) {
                t0 = System.nanoTime();
                c0 = cpu();
                sink += q.answer(csv, new BufferedWriter(Writer.nullWriter(), 1 << 16)).rows();
                warmCpu[i] = (cpu() - c0) / 1e6;
                warm[i] = ms(t0);
                t0 = System.nanoTime();
                try (BufferedReader r = Files.newBufferedReader(csv, StandardCharsets.UTF_8)) {
                    while (r.readLine() != null) {
                        sink++;
                    }
                }
                lines[i] = ms(t0);
                t0 = System.nanoTime();
                sink += ModelJson.readPolicy(model).states();
                read[i] = ms(t0);
            }
            double w = median(warm);
            double l = median(lines);
            out.printf(Locale.ROOT, "model %s: %d factored states; read cold %.0f ms (cpu %.0f), warm median %.1f ms%n",
                    model, policy.states(), readCold, readColdCpu, median(read));
            out.printf(Locale.ROOT, "answer %,d states: cold %.0f ms (cpu %.0f), warm median %.0f ms (cpu %.0f) over %d runs"
                    + " (%,.0f states/s)%n", rows, cold, coldCpu, w, median(warmCpu), repetitions, rows / (w / 1e3));
            out.printf(Locale.ROOT, "reading the file's lines alone: median %.0f ms (answering / reading = %.1f)%n", l,
                    w / l);
            if (sink == 42) {
                out.println();
            }
            out.flush();
            if (processes) {
                new StreamBench(model, csv, csv.resolveSibling(csv.getFileName() + ".runs")).run(calls, roundTrips, out);
            }
            return 0;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        } finally {
            try {
                Files.deleteIfExists(csv.resolveSibling(csv.getFileName() + ".runs"));
                Files.deleteIfExists(csv);
            } catch (IOException e) {
                // a temporary file left behind is harmless
            }
        }
    }

    /** Uniform states: Q-tree variables inside the domain, other numeric ones around the cut points. */
    private void writeStates(CompiledPolicy policy, Path csv) throws IOException {
        TransitionSchema schema = policy.abstraction().schema();
        QTree qt = policy.abstraction().qtree();
        int[] idx = qt.schemaIndex(schema);
        double[] lo = new double[schema.size()];
        double[] hi = new double[schema.size()];
        Arrays.fill(hi, 1);
        Box d = qt.domain();
        for (int v = 0; v < idx.length; v++) {
            lo[idx[v]] = d.lo(v);
            hi[idx[v]] = d.hi(v);
        }
        policy.abstraction().discretizers().forEach(disc -> {
            double[] c = disc.cuts();
            int i = schema.indexOf(disc.variable());
            if (c.length > 0) {
                lo[i] = c[0] - 1;
                hi[i] = c[c.length - 1] + 1;
            }
        });
        SplittableRandom rng = new SplittableRandom(seed);
        try (BufferedWriter w = Files.newBufferedWriter(csv, StandardCharsets.UTF_8)) {
            w.write(String.join(",", schema.variables().stream().map(StateVariable::name).toList()));
            w.write('\n');
            for (int r = 0; r < rows; r++) {
                for (int v = 0; v < schema.size(); v++) {
                    StateVariable sv = schema.variable(v);
                    if (v > 0) {
                        w.write(',');
                    }
                    w.write(sv.isNumeric() ? Double.toString(lo[v] + rng.nextDouble() * (hi[v] - lo[v]))
                            : sv.values().get(rng.nextInt(sv.values().size())));
                }
                w.write('\n');
            }
        }
    }

    /** This thread's CPU time in ns (0 where the JVM does not measure it): robust to a loaded machine. */
    private static long cpu() {
        java.lang.management.ThreadMXBean b = java.lang.management.ManagementFactory.getThreadMXBean();
        return b.isCurrentThreadCpuTimeSupported() ? b.getCurrentThreadCpuTime() : 0;
    }

    private static double ms(long t0) {
        return (System.nanoTime() - t0) / 1e6;
    }

    private static double median(double[] a) {
        double[] s = a.clone();
        Arrays.sort(s);
        return s[s.length / 2];
    }
}
