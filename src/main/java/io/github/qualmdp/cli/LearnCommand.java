package io.github.qualmdp.cli;

import io.github.qualmdp.data.LogFormat;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.TransitionIO;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.eval.RunRecords;
import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.files.RunFolder;
import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.learn.Provenances;
import io.github.qualmdp.learn.Diagnostics;
import io.github.qualmdp.learn.ModelReport;
import io.github.qualmdp.learn.RewardTime;
import io.github.qualmdp.learn.Stages;
import io.github.qualmdp.chart.Figures;
import io.github.qualmdp.files.RunRecord;
import io.github.qualmdp.mdp.Discount;
import io.github.qualmdp.refine.RefineOptions;
import io.github.qualmdp.refine.Refinement;
import io.github.qualmdp.refine.Refiner;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import java.util.stream.Stream;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code qualmdp learn}: the seven steps and the solution on a transition log alone (a real
 * robot's, or one written by {@code explore}), no simulator needed. Writes a run folder without an
 * oracle ({@link RunFolder}): the model files of {@code run} (and the grid baseline unless
 * {@code --no-grid}, and the refined q-states' with {@code --refine}), the data's
 * {@code diagnostics.json}, {@code report.md} and the figures that need no simulator; its record
 * {@code run.json} last.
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
    double discount = Discount.DEFAULT;

    @Option(names = "--grid-cell", paramLabel = "M", description = "Cell size of the grid baseline, in the units of "
            + "the log's numeric variables, the same on each (0.5 is 50 cm of a log in metres; say 500 for millimetres) "
            + "(default: ${DEFAULT-VALUE}).")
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
        PrintWriter w = spec.commandLine().getOut();
        try {
            Discount.check("--discount", discount);
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException(e.getMessage());
        }
        if (!(gridCell > 0) || !Double.isFinite(gridCell)) {
            throw new InvalidInputException("--grid-cell must be a finite number > 0, got " + gridCell);
        }
        RefineOptions refine = refineFlags.options();
        if (refine != null && rewardOf != RewardTime.T) {
            throw new InvalidInputException("--refine needs the reward of the state left (--reward-of t): the "
                    + "refinement reads each row's reward as that of its state at t");
        }
        Progress progress = output.progress(spec);
        LearnOptions lo = model.options(discount);
        OutputFiles.checkFolder(out);
        TransitionDataset log;
        List<String> readNotes = new ArrayList<>();
        LogFormat format = logFlags.format();
        try (Stages.Stage st = progress.begin("read " + data.getFileName(), 0)) {
            log = TransitionIO.read(data, format, readNotes::add);
        }
        try {
            io.github.qualmdp.qtree.RewardTree.resolveVariables(log.schema(), lo.rewardVariables());
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException(data + ": --reward-vars: " + e.getMessage());
        }
        if (grid) {
            Learner.checkGrid(log, gridCell, lo);
            Learner.requireGridFeasible(Learner.gridCells(log, gridCell, lo), log.schema().actions().size(), gridCell);
        }
        String sha = TransitionIO.sha256(data);
        List<String> files;
        try {
            files = new ArrayList<>(RunFolder.modelFiles(log.schema().actions(), grid, refine != null));
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException(data + ": " + e.getMessage());
        }
        files.addAll(List.of(RunFolder.DIAGNOSTICS, RunFolder.REPORT));
        files.addAll(RunFolder.runFigures(false, grid, false, refine != null, true));
        List<String> warnings = new ArrayList<>();
        for (String warning : Stream.concat(readNotes.stream(), rareActions(log).stream()).toList()) {
            warnings.add(warning);
            spec.commandLine().getErr().println("qualmdp: warning: " + data + ": " + warning);
            spec.commandLine().getErr().flush();
        }
        RunRecord record;
        List<LearnedModel> models = new ArrayList<>();
        try (RunFolder.Session folder = RunFolder.open(out, "learn", RunFolder.RECORD, files, force, List.of(data))) {
            progress.live();
            if (!output.quiet) {
                // once every input is accepted: an input fault stays one line on stderr
                spec.commandLine().getErr().println("qualmdp: " + logFlags.describe(data.toString(), log));
                spec.commandLine().getErr().flush();
            }
            TransitionDataset rewards = rewardOf.rewardSamples(log);
            LearnedModel q = Learner.qualitative(log, rewards, lo.withMotion(null), progress);
            models.add(q);
            RewardTime.Fit fit;
            try (Stages.Stage st = progress.begin("reward time check (J48 at t and t+1)", 0)) {
                fit = rewardOf.check(log, q);
            }
            if (fit.warning() != null) {
                warnings.add(fit.warning());
                spec.commandLine().getErr().println("qualmdp: warning: " + data + ": " + fit.warning());
                spec.commandLine().getErr().flush();
            }
            // refined before any file is written: a refinement the data cannot carry leaves no half folder
            Refinement rf = null;
            if (refine != null) {
                try (Stages.Stage st = progress.begin("refine", 0)) {
                    rf = Refiner.refine(q, log, refine, lo);
                } catch (IllegalArgumentException e) {
                    throw new InvalidInputException(data + ": --refine: the reference grid it learns: " + e.getMessage());
                }
            }
            RunFiles.writeQualitative(folder, log, q, Provenances.of(sha, log.size(), seed, q.options(), rewardOf),
                    exportFlags.exports());
            if (grid) {
                LearnedModel g = Learner.grid(log, rewards, gridCell, lo, progress);
                models.add(g);
                RunFiles.writeGrid(folder, g, Provenances.of(sha, log.size(), seed, g.options(), rewardOf));
            }
            if (rf != null) {
                models.add(rf.model());
                RunFiles.writeRefined(folder, rf, Provenances.of(sha, log.size(), seed, rf.model().options(), rewardOf));
            }
            Diagnostics d = Diagnostics.of(log, q, fit);
            d.write(folder.file(RunFolder.DIAGNOSTICS), true);
            OutputFiles.writeString(folder.file(RunFolder.REPORT), true,
                    ModelReport.learn(data.toString(), discount, models, d));
            try (Stages.Stage st = progress.begin("figures", 0)) {
                folder.wrote(Figures.writeRunFigures(out));
            }
            record = folder.commit(RunRecords.learn(data.toString(), sha, log.size(), format, seed, discount,
                    grid ? gridCell : null, lo, rewardOf, refine, models));
        }
        if (output.json) {
            OutputFlags.printJson(spec, new Json(out.toString(), record, warnings));
            return 0;
        }
        for (LearnedModel m : models) {
            report(w, m);
        }
        if (models.get(0).rewardTree() != null) {
            w.println(models.get(0).rewardTree().summary());
        }
        w.printf("wrote %s%n", out);
        w.flush();
        return 0;
    }

    /**
     * The share of an even split of the rows below which an action is warned about: a tenth, far below
     * what a random exploration gives each action (about an even share), so that an action the robot
     * merely took less often passes and a name that a few rows misspell does not.
     */
    static final double RARE_ACTION_SHARE = 0.1;

    /**
     * One warning per action of {@code log} with fewer rows than {@value #RARE_ACTION_SHARE} of an even
     * share (rows / actions): its DBN is learned from a tenth of what the others have, and in a log of
     * a real robot such an action is most often a misspelt name in the action column, which the log's
     * reader takes for an action of its own.
     */
    static List<String> rareActions(TransitionDataset log) {
        List<String> actions = log.schema().actions();
        int[] count = new int[actions.size()];
        for (int a : log.actions()) {
            count[a]++;
        }
        double even = (double) log.size() / actions.size();
        List<String> out = new ArrayList<>();
        for (int a = 0; a < count.length; a++) {
            if (count[a] < RARE_ACTION_SHARE * even) {
                out.add(String.format(Locale.ROOT, "action '%s' has %d of the %d rows (an even share is %.0f): its DBN "
                        + "rests on those alone; check the action column for a misspelt name", actions.get(a), count[a],
                        log.size(), even));
            }
        }
        return out;
    }

    private static void report(PrintWriter w, LearnedModel m) {
        w.printf(Locale.ROOT, "%-12s %5d q-states %6d states %8d transitions, %d sweeps, learn %.2f s, solve %.2e s%n",
                m.kind().label(), m.qStates(), m.states(), m.nonZeros(), m.solution().iterations(),
                m.learnNanos() / 1e9, m.solveNanos() / 1e9);
    }
}
