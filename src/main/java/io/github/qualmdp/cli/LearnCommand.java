package io.github.qualmdp.cli;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.TransitionIO;
import io.github.qualmdp.files.Hashes;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.eval.RunRecords;
import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.files.RunFolder;
import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.learn.Provenances;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code qualmdp learn}: the seven steps and the solution on a transition log alone (a real
 * robot's, or one written by {@code explore}), no simulator needed. Writes the same model files
 * as {@code run} (and the grid baseline unless {@code --no-grid}) into a {@link RunFolder}, its
 * record {@code run.json} last.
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

    @Option(names = "--force", description = "Write into a folder that qualmdp did not write (its files are never "
            + "deleted; those of the same names are overwritten).")
    boolean force;

    @Mixin
    ModelFlags model = new ModelFlags();

    @Override
    public Integer call() {
        PrintWriter w = spec.commandLine().getOut();
        if (!(discount > 0 && discount < 1)) {
            throw new InvalidInputException("--discount must be in (0, 1), got " + discount);
        }
        if (!(gridCell > 0) || !Double.isFinite(gridCell)) {
            throw new InvalidInputException("--grid-cell must be a finite number > 0, got " + gridCell);
        }
        LearnOptions lo = model.options(discount);
        OutputFiles.checkFolder(out);
        TransitionDataset log = TransitionIO.read(data);
        try {
            io.github.qualmdp.qtree.RewardTree.resolveVariables(log.schema(), lo.rewardVariables());
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException(data + ": --reward-vars: " + e.getMessage());
        }
        if (grid) {
            Learner.checkGrid(log, gridCell, lo);
            Learner.requireGridFeasible(Learner.gridCells(log, gridCell, lo), log.schema().actions().size(), gridCell);
        }
        String sha = Hashes.sha256(data);
        List<String> files;
        try {
            files = RunFolder.modelFiles(log.schema().actions(), grid, false);
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException(data + ": " + e.getMessage());
        }
        try (RunFolder.Session folder = RunFolder.open(out, "learn", RunFolder.RECORD, files, force)) {
            List<LearnedModel> models = new ArrayList<>();
            LearnedModel q = Learner.qualitative(log, lo.withMotion(null));
            models.add(q);
            RunFiles.writeQualitative(folder, log, q, Provenances.of(sha, log.size(), seed, q.options()));
            report(w, q);
            if (grid) {
                LearnedModel g = Learner.grid(log, gridCell, lo);
                models.add(g);
                RunFiles.writeGrid(folder, g, Provenances.of(sha, log.size(), seed, g.options()));
                report(w, g);
            }
            folder.commit(RunRecords.learn(data.toString(), sha, log.size(), seed, discount, grid ? gridCell : null,
                    lo, models));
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
