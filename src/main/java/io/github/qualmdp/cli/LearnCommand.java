package io.github.qualmdp.cli;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.TransitionIO;
import io.github.qualmdp.files.Hashes;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.learn.Learner;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code qualmdp learn}: the seven steps and the solution on a transition log alone (a real
 * robot's, or one written by {@code explore}), no simulator needed. Writes the same model files
 * as {@code run} (and the grid baseline unless {@code --no-grid}), {@code run.json} last.
 */
@Command(name = "learn", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = {"Learns and solves the qualitative MDP from a transition log (no simulator).",
            "%nReads an ARFF or CSV log of the exploration shape (name_t / name_t1 pairs, a nominal action, a "
                + "numeric reward), learns the qualitative MDP and the uniform-grid baseline, solves them and writes "
                + "model.json, grid-model.json, dbn-<action>.xml, the Weka exports and run.json.%n"})
public final class LearnCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Option(names = "--data", required = true, paramLabel = "LOG", description = "Transition log, ARFF or CSV.")
    Path data;

    @Option(names = "--out", required = true, paramLabel = "DIR", description = "Output folder.")
    Path out;

    @Option(names = "--discount", paramLabel = "GAMMA", description = "Discount factor in (0, 1) (default: ${DEFAULT-VALUE}).")
    double discount = 0.9;

    @Option(names = "--grid-cell", paramLabel = "M", description = "Cell size of the grid baseline (default: ${DEFAULT-VALUE}).")
    double gridCell = 0.5;

    @Option(names = "--grid", negatable = true, defaultValue = "true", fallbackValue = "true",
            description = "Also learn the grid baseline (default); --no-grid skips it.")
    boolean grid;

    @Option(names = "--seed", paramLabel = "N", description = "The exploration seed, recorded as provenance only.")
    Long seed;

    @Option(names = "--force", description = "Write into a non-empty folder that holds no run.json.")
    boolean force;

    @Mixin
    ModelFlags model = new ModelFlags();

    @Override
    public Integer call() {
        PrintWriter w = spec.commandLine().getOut();
        if (!(discount > 0 && discount < 1)) {
            throw new InvalidInputException("--discount must be in (0, 1), got " + discount);
        }
        if (!(gridCell > 0)) {
            throw new InvalidInputException("--grid-cell must be > 0, got " + gridCell);
        }
        LearnOptions lo = model.options(discount);
        TransitionDataset log = TransitionIO.read(data);
        try {
            io.github.qualmdp.qtree.RewardTree.resolveVariables(log.schema(), lo.rewardVariables());
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException(data + ": --reward-vars: " + e.getMessage());
        }
        if (grid) {
            Learner.checkGrid(log, gridCell, lo);
        }
        OutputFiles.prepareFolder(out, RunFiles.MARKER, force);
        String sha = Hashes.sha256(data);
        LearnedModel q = Learner.qualitative(log, lo);
        RunFiles.writeQualitative(out, log, q, RunFiles.provenance(sha, log.size(), seed, lo));
        Map<String, Object> timings = new LinkedHashMap<>();
        timings.put("learnQualitative", q.learnNanos() / 1_000_000);
        timings.put("solveQualitative", q.solveNanos() / 1_000_000);
        report(w, q);
        if (grid) {
            LearnedModel g = Learner.grid(log, gridCell, lo);
            RunFiles.writeGrid(out, g, RunFiles.provenance(sha, log.size(), seed, lo));
            timings.put("learnGrid", g.learnNanos() / 1_000_000);
            timings.put("solveGrid", g.solveNanos() / 1_000_000);
            report(w, g);
        }
        Map<String, Object> j = new LinkedHashMap<>();
        j.put("format", "qualmdp-run/1");
        j.put("command", "learn");
        j.put("data", data.toString());
        j.put("dataSha256", sha);
        j.put("seed", seed);
        j.put("discount", discount);
        j.put("versions", RunFiles.versions());
        j.put("timingsMillis", timings);
        try {
            OutputFiles.writeString(out.resolve(RunFiles.MARKER), true,
                    new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT).writeValueAsString(j) + "\n");
        } catch (com.fasterxml.jackson.core.JsonProcessingException e) {
            throw new IllegalStateException(e);
        }
        w.printf("wrote %s%n", out);
        w.flush();
        return 0;
    }

    private static void report(PrintWriter w, LearnedModel m) {
        w.printf(Locale.ROOT, "%-12s %5d q-states %6d states %8d transitions, %d sweeps, learn %.2f s, solve %.2e s%n",
                m.kind().label(), m.qStates(), m.states(), m.nonZeros(), m.solution().iterations(),
                m.learnNanos() / 1e9, m.solveNanos() / 1e9);
    }
}
