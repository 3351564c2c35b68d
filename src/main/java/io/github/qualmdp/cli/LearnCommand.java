package io.github.qualmdp.cli;

import io.github.qualmdp.files.RunRecord;
import io.github.qualmdp.job.DeclaredVariables;
import io.github.qualmdp.job.GridCellSpec;
import io.github.qualmdp.job.LearnJob;
import io.github.qualmdp.learn.RewardTime;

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

    @Option(names = GridCellFlag.NAME, paramLabel = "SIZE|VAR=SIZE,…", description = "Cell size of the grid "
            + "baseline, in the units of the log's numeric variables: one SIZE for every variable (0.5 is 50 cm of a "
            + "log in metres; say 500 for millimetres), or a size per variable, VAR=SIZE,VAR=SIZE (theta=0.314,"
            + "theta_dot=0.8; a variable not named gets the default below). Default: the data decide. A log whose "
            + "moves are a robot's (the motion check: a move's displacement does not depend on where it starts) gets "
            + "0.5 on every variable; any other gets 20 cells a side over each variable's range (its --bounds or "
            + "--periodic, else its observed range) on two variables, round(20^(2/d)) on d, about 400 cells in all, "
            + "since one size in the log's units gives a variable of small range (a car's velocity of range 0.14) a "
            + "single cell. The cells chosen are printed; a variable left a single cell is warned about.")
    String gridCell;

    @Option(names = DeclaredVariables.BOUNDS, split = ",", paramLabel = "VAR=LO:HI", description = "Declares a numeric "
            + "variable's bounds (repeatable, or a comma-separated list): they are the model's domain (the Q-tree's "
            + "bounds, the grid's, equal-width discretizers', and the states act accepts) instead of the observed "
            + "minimum and maximum. A value of the log outside them is clipped to them, counted in a warning: bounds "
            + "are the limits a user knows, and a value a little beyond is noise whose state is the edge (act --clip "
            + "does the same). Default: none, the observed range.")
    List<String> bounds = new ArrayList<>();

    @Option(names = DeclaredVariables.PERIODIC, split = ",", paramLabel = "VAR=LO:HI", description = "Declares that a "
            + "numeric variable lives on a circle of period HI - LO (an angle: theta=-3.14159265:3.14159265): its "
            + "values are wrapped into [LO, HI), its moves (the motion check and prior, the refinement's criteria) go "
            + "the short way round, boxes at both ends of the period are neighbours, and act wraps a state into the "
            + "period (theta=7 is 7 - 2π, never refused). The bounds are the period. Recorded in the model file "
            + "(format qualmdp-model/2). A variable that jumps by more than half its range in over 2%% of the "
            + "transitions is warned about. Default: none.")
    List<String> periodic = new ArrayList<>();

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
                discount, grid, gridCell == null ? null : GridCellSpec.parse(gridCell),
                DeclaredVariables.parse(bounds, periodic), seed, model.settings(), refineFlags.settings(),
                exportFlags.exports());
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
