package io.github.qualmdp.cli;

import io.github.qualmdp.files.RunRecord;
import io.github.qualmdp.job.LearnJob;
import io.github.qualmdp.learn.RewardTime;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code qualmdp learn}: parses the flags into {@link LearnJob.Settings}, runs the {@link LearnJob}
 * (the seven steps and the solution on a transition log alone, no simulator needed) and prints what
 * it made: a line per model, the reward tree and the folder, or {@code --json}.
 */
@Command(name = "learn", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = {"Learns and solves the qualitative MDP from a transition log (no simulator).",
            "%nReads an ARFF or CSV log of the exploration shape (name_t / name_t1 pairs, a nominal action, a "
                + "numeric reward), learns the qualitative MDP and the uniform-grid baseline, solves them and writes "
                + "a run folder without an oracle: model.json, grid-model.json, dbn-<action>.xml, the Weka exports, "
                + "diagnostics.json, report.md (Q-tree, policy and structures in words, samples per q-state and "
                + "action, unseen configurations), the figures (partition, reward tree, policy, values, coverage) "
                + "and run.json; with --refine also the refined q-states' model (refined-model.json) and its "
                + "figures. 'qualmdp view DIR' opens it.%n"})
public final class LearnCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Option(names = "--data", required = true, paramLabel = "LOG", description = "Transition log, ARFF or CSV.")
    Path data;

    @Option(names = "--out", required = true, paramLabel = "DIR", description = "Output folder.")
    Path out;

    @Option(names = "--reward-of", paramLabel = "t|t1", converter = RewardOfConverter.class, defaultValue = "t",
            description = "Which state the log's reward belongs to: t, the state left (qualmdp's and the simulator's "
                    + "convention), or t1, the state reached (reward on arrival); warns when the data fit the other "
                    + "much better (default: ${DEFAULT-VALUE}).")
    RewardTime rewardOf = RewardTime.T;

    @Option(names = "--discount", paramLabel = "GAMMA", description = "Discount factor in (0, 1) (default: ${DEFAULT-VALUE}).")
    double discount = LearnJob.DEFAULT_DISCOUNT;

    @Mixin
    GridCellFlag gridCell = new GridCellFlag();

    @Option(names = "--grid", negatable = true, defaultValue = "true", fallbackValue = "true",
            description = "Also learn the grid baseline (default); --no-grid skips it.")
    boolean grid;

    @Option(names = "--seed", paramLabel = "N", description = "The exploration seed, recorded as provenance only.")
    Long seed;

    @Mixin
    ForceFlag force = new ForceFlag();

    @Mixin
    ModelFlags model = new ModelFlags();

    @Mixin
    OutputFlags output = new OutputFlags();

    @Mixin
    LogFlags logFlags = new LogFlags();

    @Mixin
    ExportFlags exportFlags = new ExportFlags();

    @Mixin
    RefineFlags refineFlags = new RefineFlags();

    /** {@code t} or {@code t1}. */
    static final class RewardOfConverter implements picocli.CommandLine.ITypeConverter<RewardTime> {
        @Override
        public RewardTime convert(String value) {
            try {
                return RewardTime.parse(value);
            } catch (IllegalArgumentException e) {
                throw new picocli.CommandLine.TypeConversionException(e.getMessage());
            }
        }
    }

    /** What {@code learn --json} prints: the folder, its record ({@code run.json}) and the warnings. */
    record Json(String folder, RunRecord record, List<String> warnings) {
    }

    @Override
    public Integer call() {
        LearnJob.Settings settings = LearnJob.Settings.of(data, logFlags.settings(), out, force.force, rewardOf,
                discount, grid, gridCell.cell, seed, model.settings(), refineFlags.settings(), exportFlags.exports());
        LearnJob.Result r = new LearnJob(settings, output.progress(spec)).run();
        if (output.json) {
            OutputFlags.printJson(spec, new Json(r.folder().toString(), r.record(), r.warnings()));
            return 0;
        }
        PrintWriter w = spec.commandLine().getOut();
        for (LearnJob.ModelSummary m : r.models()) {
            w.printf(Locale.ROOT, "%-12s %5d q-states %6d states %8d transitions, %d sweeps, learn %.2f s, solve %.2e s%n",
                    m.label(), m.qStates(), m.states(), m.nonZeros(), m.sweeps(), m.learnSeconds(), m.solveSeconds());
        }
        if (r.rewardTreeSummary() != null) {
            w.println(r.rewardTreeSummary());
        }
        w.printf("wrote %s%n", r.folder());
        w.flush();
        return 0;
    }
}
