package io.github.qualmdp.job;

import io.github.qualmdp.chart.Figures;
import io.github.qualmdp.chart.RunData;
import io.github.qualmdp.data.TransitionIO;
import io.github.qualmdp.eval.Ablation;
import io.github.qualmdp.eval.Experiment;
import io.github.qualmdp.eval.ModelLegend;
import io.github.qualmdp.eval.Oracle;
import io.github.qualmdp.eval.RunRecords;
import io.github.qualmdp.eval.RunReport;
import io.github.qualmdp.eval.Measurement;
import io.github.qualmdp.eval.ScenarioResult;
import io.github.qualmdp.files.Hashes;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.files.RunFolder;
import io.github.qualmdp.files.RunLayout;
import io.github.qualmdp.files.RunRecord;
import io.github.qualmdp.learn.Diagnostics;
import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.learn.ModelView;
import io.github.qualmdp.learn.Provenances;
import io.github.qualmdp.learn.RewardTime;
import io.github.qualmdp.learn.Stages;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.refine.RefineOptions;
import io.github.qualmdp.scenario.Area;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scorable;
import io.github.qualmdp.sim.World;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;

/**
 * The main job on a simulated system: explores it, learns the qualitative MDP and the grid baseline
 * from the same samples, solves both, scores them against the oracle and writes every file of a run
 * into a {@link RunFolder} ({@code output/<system>/} by default), its record {@code run.json} with
 * the manifest last: the use case of {@code qualmdp run} and of the viewer's run panel. The robot
 * world and a control system take the one path; what only the robot world has (its scenario file,
 * its oracle cache, the area figures, the ablation) is written where the system is one.
 */
public final class RunJob {
    /** Solves per model to time by default. */
    public static final int DEFAULT_REPEAT = 5;

    /**
     * What to run and where to write.
     *
     * @param system     the system explored and scored in
     * @param out        the output folder
     * @param force      write into a folder that qualmdp did not write
     * @param experiment for a robot world: exploration, grid cell, oracle, evaluation, solves, learning and
     *                   refinement (null for a control system)
     * @param control    for a control system: exploration, grid cells, oracle grid, evaluation, solves,
     *                   learning and refinement (null for a robot world)
     * @param ablation   with refinement, also refine with each criterion alone and score it (robot world)
     * @param exports    write the Weka GUI exports
     */
    public record Settings(SimulatedSystem system, Path out, boolean force, Experiment.Settings experiment,
                           Experiment.SystemSettings control, boolean ablation, boolean exports) {
        public Settings {
            Objects.requireNonNull(system, "system");
            Objects.requireNonNull(out, "out");
            if (system instanceof SimulatedSystem.Robot r) {
                Objects.requireNonNull(experiment, "experiment");
                requireFeasible(r.scenario(), experiment);
            } else {
                Objects.requireNonNull(control, "control");
                if (ablation) {
                    throw new InvalidInputException("run: --ablation is measured on a robot world only");
                }
            }
        }

        /**
         * The settings of a run of {@code system}, each exploration value not given (null) the
         * scenario's, the folder {@code output/<name>} unless {@code out} is given.
         */
        public static Settings of(SimulatedSystem.Robot system, Path out, boolean force, Integer transitions,
                                  Integer episodeLength, Long seed, double gridCell, int repeat, ModelSettings model,
                                  EvaluationSettings evaluation, RefineSettings refine, boolean ablation,
                                  boolean exports) {
            Scenario s = system.scenario();
            LearnOptions lo = model.options(s.discount());
            Oracle.Options oo = evaluation.oracle(s);
            io.github.qualmdp.eval.Evaluator.Options eo = evaluation.evaluation();
            GridCell.check("run: grid cell", gridCell);
            Experiment.Settings st;
            try {
                st = new Experiment.Settings(transitions != null ? transitions : s.exploration().transitions(),
                        episodeLength != null ? episodeLength : s.exploration().episodeLength(),
                        seed != null ? seed : s.exploration().seed(), gridCell, oo, eo, repeat, lo);
            } catch (IllegalArgumentException e) {
                throw new InvalidInputException("run: " + e.getMessage());
            }
            st = st.withRefine(refine.options());
            return new Settings(system, out != null ? out : RunLayout.defaultFolder(s.name()), force, st, null,
                    ablation, exports);
        }

        /**
         * The settings of a run of control system {@code system}: each exploration value not given
         * (null) the system's ({@link SimulatedSystem#defaultTransitions()}, ...), the grid baseline's
         * cells per variable {@link Experiment#defaultGridCells}, the oracle on the family's grid, the
         * folder {@code output/<name>} unless {@code out} is given. The oracle's cell and samples are
         * the robot world's: a control system's oracle solves on its own grid, so they are refused.
         */
        public static Settings of(SimulatedSystem.Control system, Path out, boolean force, Integer transitions,
                                  Integer episodeLength, Long seed, int repeat, ModelSettings model,
                                  EvaluationSettings evaluation, RefineSettings refine, boolean ablation,
                                  boolean exports) {
            if (evaluation.oracleCell() != null || evaluation.oracleSamples() != EvaluationSettings.DEFAULTS.oracleSamples()) {
                throw new InvalidInputException("run: --oracle-cell and --oracle-samples are a robot world's; "
                        + system.name() + "'s oracle solves on its family's grid");
            }
            io.github.qualmdp.sim.control.ControlSystem c = system.system();
            Experiment.SystemSettings st;
            try {
                st = new Experiment.SystemSettings(transitions != null ? transitions : system.defaultTransitions(),
                        episodeLength != null ? episodeLength : system.defaultEpisodeLength(),
                        seed != null ? seed : system.defaultSeed(), Experiment.defaultGridCells(c), c.oracleCells(),
                        io.github.qualmdp.eval.GridOracle.Options.defaults(), evaluation.evaluation(), repeat,
                        model.options(system.discount()), refine.options());
                io.github.qualmdp.scenario.Exploration.requireFits("--transitions", st.transitions());
            } catch (IllegalArgumentException e) {
                throw new InvalidInputException("run: " + e.getMessage());
            }
            return new Settings(system, out != null ? out : RunLayout.defaultFolder(system.name()), force, null, st,
                    ablation, exports);
        }

        /** Exploration transitions, whatever the system. */
        int transitions() {
            return experiment != null ? experiment.transitions() : control.transitions();
        }

        /** Exploration seed, whatever the system. */
        long seed() {
            return experiment != null ? experiment.seed() : control.seed();
        }

        /** Whether the run refines the qualitative model. */
        boolean refined() {
            return experiment != null ? experiment.refine() != null : control.refine() != null;
        }

        /** Refuses an oracle, an abstraction or a grid too large for the scenario, before any work. */
        private static void requireFeasible(Scenario s, Experiment.Settings st) {
            Oracle.requireFeasible(s, st.oracle());
            LearnOptions lo = st.learn();
            Learner.checkInputs(new World(s).schema(), lo.rewardVariables(), lo.maxRewardClasses(), lo.discretize(),
                    lo.limits());
            Area a = s.area();
            double[] lo0 = {a.xMin(), a.yMin()};
            double[] hi = {a.xMax(), a.yMax()};
            Learner.checkGrid(List.of("x", "y"), Box.domain(lo0, hi), st.gridCell(), lo.limits());
            Learner.requireGridFeasible(Learner.gridCells(lo0, hi, st.gridCell()), World.ACTIONS.size(),
                    st.gridCell());
            Scorable.require(s, st.oracle().cell(), lo.limits().shapes(), lo.limits().obstacles(),
                    "--limit NAME=N raises it");
        }
    }

    /** What a run made: the folder, its record and the scores. */
    public record Result(Path folder, RunRecord record, ScenarioResult scores) {
    }

    private final Settings settings;
    private final Reporter reporter;

    public RunJob(Settings settings, Reporter reporter) {
        this.settings = Objects.requireNonNull(settings, "settings");
        this.reporter = Objects.requireNonNull(reporter, "reporter");
    }

    /** Runs the job and writes the folder. */
    public Result run() {
        SimulatedSystem system = settings.system();
        boolean robot = system instanceof SimulatedSystem.Robot;
        boolean refined = settings.refined();
        Path dir = settings.out();
        List<String> files = new ArrayList<>(List.of(RunLayout.EXPLORATION));
        if (robot) {
            files.addAll(List.of(RunLayout.SCENARIO, RunLayout.ORACLE));
        }
        files.add(RunLayout.REPORT);
        files.addAll(RunLayout.modelFiles(system.dynamics().schema().actions(), true, refined));
        if (robot) {
            files.addAll(RunLayout.runFigures(true, true, refined));
        }
        files.add(RunLayout.DIAGNOSTICS);
        try (RunFolder.Session folder = RunFolder.open(dir, "run", RunLayout.RECORD, files, settings.force())) {
            reporter.live();
            reporter.note(String.format(Locale.ROOT, "%s %s: exploring %d transitions (seed %d)",
                    robot ? "scenario" : "system", system.name(), settings.transitions(), settings.seed()));
            Measurement o = measure(folder);
            Map<String, Long> timings = new LinkedHashMap<>(o.timingsMillis());
            Diagnostics diagnostics;
            String sha;
            try (Stages.Stage x = reporter.begin("write models and exports", 0)) {
                long t0 = System.nanoTime();
                sha = writeModels(folder, o);
                diagnostics = Diagnostics.of(o.data(), o.qualitative(), RewardTime.T.check(o.data(), o.qualitative()));
                diagnostics.write(folder.file(RunLayout.DIAGNOSTICS), true);
                timings.put("exports", millisSince(t0));
                t0 = System.nanoTime();
                writeReport(folder, o, diagnostics);
                timings.put("report", millisSince(t0));
            }
            if (o instanceof Experiment.Outcome robotRun) {
                writeFigures(folder, robotRun, diagnostics, timings);
            }
            RunRecord record = folder.commit(o instanceof Experiment.Outcome robotRun
                    ? RunRecords.run(robotRun, settings.experiment(), sha, timings)
                    : RunRecords.run((Experiment.SystemOutcome) o, settings.control(), sha, timings));
            return new Result(dir, record, o.result());
        }
    }

    /** Explores, learns, solves and scores: the robot world with its oracle cached in the folder. */
    private Measurement measure(RunFolder.Session folder) {
        if (settings.system() instanceof SimulatedSystem.Robot r) {
            return Experiment.run(r.scenario(), settings.experiment(), folder.file(RunLayout.ORACLE), reporter);
        }
        SimulatedSystem.Control c = (SimulatedSystem.Control) settings.system();
        return Experiment.run(c.system(), c.discount(), settings.control(), reporter);
    }

    /** Writes {@code report.md}: the scores, the models, the diagnostics and (robot world) the ablation. */
    private void writeReport(RunFolder.Session folder, Measurement o, Diagnostics diagnostics) {
        Experiment.Settings st = settings.experiment();
        List<Ablation.Row> ablation = settings.ablation() && o instanceof Experiment.Outcome robotRun
                && st.refine() != null ? Ablation.run(robotRun, st, st.refine()) : null;
        RefineOptions refine = o.refinement() == null ? null : o.refinement().options();
        String legend = st != null ? ModelLegend.markdown(o.grid().options(), st.gridCell(), refine)
                : ModelLegend.markdown(o.grid().options(), "grid of round(20^(2/d)) cells a side over each of the d "
                        + "variables' bounds", refine) + CompareSettings.SYSTEMS_LEGEND;
        OutputFiles.writeString(folder.file(RunLayout.REPORT), true, RunReport.markdown(o, ablation, diagnostics,
                legend));
    }

    /** Draws the robot world's figures from the models in memory: those that redrawing the files just written gives. */
    private void writeFigures(RunFolder.Session folder, Experiment.Outcome o, Diagnostics diagnostics,
                              Map<String, Long> timings) {
        Path dir = settings.out();
        try (Stages.Stage x = reporter.begin("figures", 0)) {
            long t0 = System.nanoTime();
            folder.wrote(Figures.writeRunFigures(dir, new RunData(dir, o.scenario(), o.world(),
                    ModelView.of(o.qualitative()), ModelView.of(o.grid()),
                    o.refined() == null ? null : ModelView.of(o.refined()), o.oracle()).withDiagnostics(diagnostics)));
            timings.put("figures", millisSince(t0));
        }
    }

    /**
     * Writes the exploration log, the models and their files (and a robot world's scenario); returns
     * the log's digest.
     */
    private String writeModels(RunFolder.Session folder, Measurement o) {
        long seed = settings.seed();
        Path arff = folder.file(RunLayout.EXPLORATION);
        TransitionIO.writeArff(o.data(), o.name(), arff, true);
        String sha = Hashes.sha256(arff);
        int rows = o.data().size();
        Scenario s = settings.system() instanceof SimulatedSystem.Robot r ? r.scenario() : null;
        RunFiles.writeQualitative(folder, o.data(), o.qualitative(),
                provenance(sha, rows, seed, o.qualitative().options(), s), settings.exports());
        RunFiles.writeGrid(folder, o.grid(), provenance(sha, rows, seed, o.grid().options(), s));
        if (o.refinement() != null) {
            RunFiles.writeRefined(folder, o.refinement(), provenance(sha, rows, seed, o.refined().options(), s));
        }
        if (settings.system() instanceof SimulatedSystem.Robot r) {
            OutputFiles.writeString(folder.file(RunLayout.SCENARIO), true, r.scenarioJson());
        }
        return sha;
    }

    /** A model's provenance: the log, the seed, the options, and the scenario when there is one. */
    private static io.github.qualmdp.files.Provenance provenance(String sha, int rows, long seed, LearnOptions o,
                                                               Scenario s) {
        return s != null ? Provenances.of(sha, rows, seed, o, s) : Provenances.of(sha, rows, seed, o);
    }

    private static long millisSince(long t0) {
        return (System.nanoTime() - t0) / 1_000_000;
    }
}
