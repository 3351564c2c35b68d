package io.github.qualmdp.job;

import io.github.qualmdp.chart.Figures;
import io.github.qualmdp.data.DeclaredRanges;
import io.github.qualmdp.data.LogFormat;
import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.TransitionIO;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.data.VariableRange;
import io.github.qualmdp.eval.RunRecords;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.files.RunFolder;
import io.github.qualmdp.files.RunLayout;
import io.github.qualmdp.files.RunRecord;
import io.github.qualmdp.learn.Diagnostics;
import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.learn.ModelReport;
import io.github.qualmdp.learn.Provenances;
import io.github.qualmdp.learn.RewardTime;
import io.github.qualmdp.learn.Stages;
import io.github.qualmdp.mdp.Discount;
import io.github.qualmdp.qtree.RewardTree;
import io.github.qualmdp.refine.RefineOptions;
import io.github.qualmdp.refine.Refinement;
import io.github.qualmdp.refine.Refiner;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;
import java.util.stream.Stream;

/**
 * Learns and solves the qualitative MDP from a transition log alone (a real robot's, or one written
 * by {@code explore}), no simulator needed: the use case of {@code qualmdp learn}. Writes a run
 * folder without an oracle ({@link RunFolder}): the model files (and the grid baseline's unless
 * asked not to, and the refined q-states' with a refinement), the data's {@code diagnostics.json},
 * {@code report.md} and the figures that need no simulator; its record {@code run.json} last.
 */
public final class LearnJob {
    /**
     * The share of an even split of the rows below which an action is warned about: a tenth, far below
     * what a random exploration gives each action (about an even share), so that an action the robot
     * merely took less often passes and a name that a few rows misspell does not.
     */
    public static final double RARE_ACTION_SHARE = 0.1;

    /** Most state variables, and most values of a nominal one, that {@link #describe} names. */
    static final int DESCRIBED = 12;

    /** The discount of a log's MDPs unless one is given. */
    public static final double DEFAULT_DISCOUNT = Discount.DEFAULT;

    /**
     * What to learn from and where to write.
     *
     * @param data     the transition log, ARFF or CSV
     * @param format   how to read it
     * @param out      the output folder
     * @param force    write into a folder that qualmdp did not write
     * @param rewardOf which state the log's reward belongs to
     * @param discount the discount, in (0, 1)
     * @param grid     also learn the grid baseline
     * @param gridCell the grid baseline's cell, finite and above 0
     * @param seed     the exploration seed, recorded as provenance only (null: unknown)
     * @param learn    the learning options, of discount {@code discount}
     * @param refine   the refinement (null: none); needs the reward of the state left
     * @param exports  write the Weka GUI exports
     * @param gridSpec the grid baseline's cells as given (null: not given, the data decide; {@link GridCellSpec});
     *                 {@code gridCell} is its one size, or the default
     * @param ranges   the variables' declared bounds and periods ({@link DeclaredVariables}), by name
     */
    public record Settings(Path data, LogFormat format, Path out, boolean force, RewardTime rewardOf, double discount,
                           boolean grid, double gridCell, Long seed, LearnOptions learn, RefineOptions refine,
                           boolean exports, GridCellSpec gridSpec, Map<String, VariableRange> ranges) {
        public Settings {
            Objects.requireNonNull(data, "data");
            Objects.requireNonNull(format, "format");
            Objects.requireNonNull(out, "out");
            Objects.requireNonNull(rewardOf, "rewardOf");
            Objects.requireNonNull(learn, "learn");
            checkDiscount(discount);
            GridCell.check(Flags.GRID_CELL, gridCell);
            checkRefine(refine, rewardOf);
            ranges = java.util.Collections.unmodifiableMap(new java.util.LinkedHashMap<>(ranges));
        }

        /** Settings of a grid of one given size {@code gridCell} and no declared ranges. */
        public Settings(Path data, LogFormat format, Path out, boolean force, RewardTime rewardOf, double discount,
                        boolean grid, double gridCell, Long seed, LearnOptions learn, RefineOptions refine,
                        boolean exports) {
            this(data, format, out, force, rewardOf, discount, grid, gridCell, seed, learn, refine, exports,
                    new GridCellSpec(gridCell, Map.of()), Map.of());
        }

        /**
         * The settings with learning options {@code model} makes for {@code discount}, the discount
         * checked first (a bad one is named as {@code --discount}, not as the solver's).
         */
        public static Settings of(Path data, LogSettings log, Path out, boolean force, RewardTime rewardOf,
                                  double discount, boolean grid, double gridCell, Long seed, ModelSettings model,
                                  RefineSettings refine, boolean exports) {
            return of(data, log, out, force, rewardOf, discount, grid, new GridCellSpec(gridCell, Map.of()), Map.of(),
                    seed, model, refine, exports);
        }

        /**
         * {@link #of(Path, LogSettings, Path, boolean, RewardTime, double, boolean, double, Long, ModelSettings,
         * RefineSettings, boolean)} with the grid's cells as given ({@code gridSpec}, null: not given) and the
         * variables' declared ranges.
         */
        public static Settings of(Path data, LogSettings log, Path out, boolean force, RewardTime rewardOf,
                                  double discount, boolean grid, GridCellSpec gridSpec, Map<String, VariableRange> ranges,
                                  Long seed, ModelSettings model, RefineSettings refine, boolean exports) {
            checkDiscount(discount);
            double gridCell = gridSpec != null && gridSpec.all() != null ? gridSpec.all() : GridCell.DEFAULT;
            GridCell.check(Flags.GRID_CELL, gridCell);
            RefineOptions r = refine.options();
            checkRefine(r, rewardOf);
            LearnOptions learn = model.options(discount);
            return new Settings(data, log.format(), out, force, rewardOf, discount, grid, gridCell, seed, learn, r,
                    exports, gridSpec, ranges);
        }

        private static void checkRefine(RefineOptions refine, RewardTime rewardOf) {
            if (refine != null && rewardOf != RewardTime.T) {
                throw new InvalidInputException("--refine needs the reward of the state left (--reward-of t): the "
                        + "refinement reads each row's reward as that of its state at t");
            }
        }

        private static void checkDiscount(double discount) {
            try {
                Discount.check("--discount", discount);
            } catch (IllegalArgumentException e) {
                throw new InvalidInputException(e.getMessage());
            }
        }
    }

    /**
     * A model learned, as a line of the report says it: its label, sizes, value-iteration sweeps and
     * the seconds spent learning and solving it.
     */
    public record ModelSummary(String label, int qStates, int states, long nonZeros, int sweeps, double learnSeconds,
                               double solveSeconds) {
        static ModelSummary of(LearnedModel m) {
            return new ModelSummary(m.kind().label(), m.qStates(), m.states(), m.nonZeros(), m.solution().iterations(),
                    m.learnNanos() / 1e9, m.solveNanos() / 1e9);
        }
    }

    /**
     * What a learn run made: the folder, its record, the warnings about the log, the models learned
     * (the qualitative one first) and the reward tree's summary (null when there is none).
     */
    public record Result(Path folder, RunRecord record, List<String> warnings, List<ModelSummary> models,
                         String rewardTreeSummary) {
        public Result {
            warnings = List.copyOf(warnings);
            models = List.copyOf(models);
        }
    }

    private final Settings st;
    private final Reporter reporter;

    public LearnJob(Settings settings, Reporter reporter) {
        this.st = Objects.requireNonNull(settings, "settings");
        this.reporter = Objects.requireNonNull(reporter, "reporter");
    }

    /** Reads the log, checks it against the settings, learns, solves and writes the folder. */
    public Result run() {
        Path data = st.data();
        LearnOptions lo = st.learn();
        OutputFiles.checkFolder(st.out());
        TransitionDataset log;
        List<String> readNotes = new ArrayList<>();
        try (Stages.Stage s = reporter.begin("read " + data.getFileName(), 0)) {
            log = TransitionIO.read(data, st.format(), readNotes::add);
        }
        DeclaredRanges.Applied ranged = DeclaredRanges.apply(log, st.ranges(), data.toString(),
                DeclaredVariables.BOUNDS + "/" + DeclaredVariables.PERIODIC);
        log = ranged.data();
        readNotes.addAll(ranged.notes());
        try {
            RewardTree.resolveVariables(log.schema(), lo.rewardVariables());
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException(data + ": --reward-vars: " + e.getMessage());
        }
        readNotes.addAll(PeriodHint.of(log));
        GridCellSpec.Resolved gridCells = null;
        if (st.grid()) {
            gridCells = GridCellSpec.resolve(st.gridSpec(), log, lo);
            if (gridCells.all() != null) {
                Learner.checkGrid(log, gridCells.all(), lo);
                Learner.requireGridFeasible(Learner.gridCells(log, gridCells.all(), lo), log.schema().actions().size(),
                        gridCells.all());
            } else {
                readNotes.add(gridCells.note());
            }
            readNotes.addAll(gridCells.singleCells(log, lo));
        }
        String sha = TransitionIO.sha256(data);
        List<String> files = files(log);
        List<String> warnings = new ArrayList<>();
        for (String warning : Stream.concat(readNotes.stream(), rareActions(log).stream()).toList()) {
            warn(warnings, warning);
        }
        List<LearnedModel> models = new ArrayList<>();
        RunRecord record;
        try (RunFolder.Session folder = RunFolder.open(st.out(), "learn", RunLayout.RECORD, files, st.force(),
                List.of(data))) {
            reporter.live();
            // once every input is accepted: an input fault stays one line on stderr
            reporter.note(describe(data.toString(), log, st.format()));
            record = learnInto(folder, log, sha, models, warnings, gridCells);
        }
        return new Result(st.out(), record, warnings, models.stream().map(ModelSummary::of).toList(),
                models.get(0).rewardTree() == null ? null : models.get(0).rewardTree().summary());
    }

    private List<String> files(TransitionDataset log) {
        boolean refined = st.refine() != null;
        List<String> files;
        try {
            files = new ArrayList<>(RunLayout.modelFiles(log.schema().actions(), st.grid(), refined));
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException(st.data() + ": " + e.getMessage());
        }
        files.addAll(List.of(RunLayout.DIAGNOSTICS, RunLayout.REPORT));
        files.addAll(RunLayout.runFigures(false, st.grid(), false, refined, true));
        return files;
    }

    private void warn(List<String> warnings, String warning) {
        warnings.add(warning);
        reporter.warn(st.data() + ": " + warning);
    }

    private RunRecord learnInto(RunFolder.Session folder, TransitionDataset log, String sha, List<LearnedModel> models,
                                List<String> warnings, GridCellSpec.Resolved gridCells) {
        LearnOptions lo = st.learn();
        RewardTime rewardOf = st.rewardOf();
        TransitionDataset rewards = rewardOf.rewardSamples(log);
        LearnedModel q = Learner.qualitative(log, rewards, lo.withMotion(null), reporter);
        models.add(q);
        RewardTime.Fit fit;
        try (Stages.Stage s = reporter.begin("reward time check (J48 at t and t+1)", 0)) {
            fit = rewardOf.check(log, q);
        }
        if (fit.warning() != null) {
            warn(warnings, fit.warning());
        }
        // refined before any file is written: a refinement the data cannot carry leaves no half folder
        Refinement rf = null;
        if (st.refine() != null) {
            try (Stages.Stage s = reporter.begin("refine", 0)) {
                rf = Refiner.refine(q, log, st.refine(), lo);
            } catch (IllegalArgumentException e) {
                throw new InvalidInputException(st.data() + ": --refine: the reference grid it learns: "
                        + e.getMessage());
            }
        }
        Long seed = st.seed();
        RunFiles.writeQualitative(folder, log, q, Provenances.of(sha, log.size(), seed, q.options(), rewardOf),
                st.exports());
        if (st.grid()) {
            LearnedModel g = gridCells.all() != null ? Learner.grid(log, rewards, gridCells.all(), lo, reporter)
                    : Learner.grid(log, rewards, gridCells.cells(), lo, reporter);
            models.add(g);
            RunFiles.writeGrid(folder, g, Provenances.of(sha, log.size(), seed, g.options(), rewardOf));
        }
        if (rf != null) {
            models.add(rf.model());
            RunFiles.writeRefined(folder, rf, Provenances.of(sha, log.size(), seed, rf.model().options(), rewardOf));
        }
        Diagnostics d = Diagnostics.of(log, q, fit);
        d.write(folder.file(RunLayout.DIAGNOSTICS), true);
        OutputFiles.writeString(folder.file(RunLayout.REPORT), true,
                ModelReport.learn(st.data().toString(), st.discount(), models, d));
        try (Stages.Stage s = reporter.begin("figures", 0)) {
            folder.wrote(Figures.writeRunFigures(st.out()));
        }
        return folder.commit(RunRecords.learn(st.data().toString(), sha, log.size(), st.format(), seed, st.discount(),
                st.grid() ? gridCells.all() : null, lo, rewardOf, st.refine(), models));
    }

    /**
     * One warning per action of {@code log} with fewer rows than {@value #RARE_ACTION_SHARE} of an even
     * share (rows / actions): its DBN is learned from a tenth of what the others have, and in a log of
     * a real robot such an action is most often a misspelt name in the action column, which the log's
     * reader takes for an action of its own.
     */
    public static List<String> rareActions(TransitionDataset log) {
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

    /**
     * What the reader took each column for, in one line: the state variables (numeric, or nominal with
     * their first values), the action with its values, the reward and the ignored columns, so that a
     * column read as something not meant (a battery level as a state variable, a position as labels)
     * is seen before the model is learned from it.
     */
    public static String describe(String file, TransitionDataset log, LogFormat format) {
        TransitionSchema s = log.schema();
        StringBuilder b = new StringBuilder(String.format(Locale.ROOT, "read %s: %,d transitions; state", file,
                log.size()));
        List<StateVariable> vars = s.variables();
        for (int i = 0; i < vars.size() && i < DESCRIBED; i++) {
            StateVariable v = vars.get(i);
            b.append(i == 0 ? " " : ", ").append(v.name()).append(v.isNumeric() ? " (numeric)"
                    : " (nominal: " + first(v.values()) + ")");
        }
        if (vars.size() > DESCRIBED) {
            b.append(", … (").append(vars.size()).append(" in all)");
        }
        b.append("; action ").append(s.actionName()).append(" (").append(first(s.actions())).append(")");
        b.append("; reward ").append(s.rewardName());
        List<String> ignore = format.ignoredColumns();
        b.append("; ignored ").append(ignore.isEmpty() ? "none" : String.join(", ", ignore));
        return b.toString();
    }

    private static String first(List<String> values) {
        List<String> shown = values.size() > DESCRIBED ? values.subList(0, DESCRIBED) : values;
        return String.join(", ", shown) + (values.size() > DESCRIBED ? ", … " + values.size() + " values" : "");
    }
}
