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
import io.github.qualmdp.eval.ScenarioResult;
import io.github.qualmdp.files.Hashes;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.files.RunFolder;
import io.github.qualmdp.files.RunRecord;
import io.github.qualmdp.learn.Diagnostics;
import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.learn.ModelView;
import io.github.qualmdp.learn.Provenances;
import io.github.qualmdp.learn.RewardTime;
import io.github.qualmdp.learn.Stages;
import io.github.qualmdp.qtree.Box;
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
 * into a {@link RunFolder} ({@code output/<scenario>/} by default), its record {@code run.json} with
 * the manifest last: the use case of {@code qualmdp run} and of the viewer's run panel.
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
     * @param experiment exploration, grid cell, oracle, evaluation, solves, learning and refinement
     * @param ablation   with refinement, also refine with each criterion alone and score it
     * @param exports    write the Weka GUI exports
     */
    public record Settings(SimulatedSystem system, Path out, boolean force, Experiment.Settings experiment,
                           boolean ablation, boolean exports) {
        public Settings {
            Objects.requireNonNull(system, "system");
            Objects.requireNonNull(out, "out");
            Objects.requireNonNull(experiment, "experiment");
            if (system instanceof SimulatedSystem.Robot r) {
                requireFeasible(r.scenario(), experiment);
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
            return new Settings(system, out != null ? out : RunFolder.defaultFolder(s.name()), force, st, ablation,
                    exports);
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
        if (settings.system() instanceof SimulatedSystem.Robot r) {
            return run(r);
        }
        throw new IllegalStateException("no run for " + settings.system());
    }

    private Result run(SimulatedSystem.Robot robot) {
        Scenario s = robot.scenario();
        Experiment.Settings st = settings.experiment();
        Path dir = settings.out();
        boolean refined = st.refine() != null;
        List<String> files = new ArrayList<>(List.of(RunFolder.EXPLORATION, RunFolder.SCENARIO, RunFolder.ORACLE,
                RunFolder.REPORT));
        files.addAll(RunFolder.modelFiles(World.ACTIONS, true, refined));
        files.addAll(RunFolder.runFigures(true, true, refined));
        files.add(RunFolder.DIAGNOSTICS);
        try (RunFolder.Session folder = RunFolder.open(dir, "run", RunFolder.RECORD, files, settings.force())) {
            reporter.live();
            reporter.note(String.format(Locale.ROOT, "scenario %s: exploring %d transitions (seed %d)", s.name(),
                    st.transitions(), st.seed()));
            Experiment.Outcome o = Experiment.run(s, st, folder.file(RunFolder.ORACLE), reporter);
            Map<String, Long> timings = new LinkedHashMap<>(o.timingsMillis());
            Diagnostics diagnostics;
            String sha;
            try (Stages.Stage x = reporter.begin("write models and exports", 0)) {
                long t0 = System.nanoTime();
                sha = writeModels(folder, robot, o);
                diagnostics = Diagnostics.of(o.data(), o.qualitative(), RewardTime.T.check(o.data(), o.qualitative()));
                diagnostics.write(folder.file(RunFolder.DIAGNOSTICS), true);
                timings.put("exports", millisSince(t0));
                t0 = System.nanoTime();
                List<Ablation.Row> ablation = settings.ablation() && refined ? Ablation.run(o, st, st.refine()) : null;
                OutputFiles.writeString(folder.file(RunFolder.REPORT), true,
                        RunReport.markdown(o, ablation, diagnostics, ModelLegend.markdown(o.grid().options(),
                                st.gridCell(), o.refinement() == null ? null : o.refinement().options())));
                timings.put("report", millisSince(t0));
            }
            try (Stages.Stage x = reporter.begin("figures", 0)) {
                // from the models in memory: the figures that redrawing the files just written gives
                long t0 = System.nanoTime();
                folder.wrote(Figures.writeRunFigures(dir, new RunData(dir, s, o.world(), ModelView.of(o.qualitative()),
                        ModelView.of(o.grid()), o.refined() == null ? null : ModelView.of(o.refined()), o.oracle())
                        .withDiagnostics(diagnostics)));
                timings.put("figures", millisSince(t0));
            }
            RunRecord record = folder.commit(RunRecords.run(o, st, sha, timings));
            return new Result(dir, record, o.result());
        }
    }

    /** Writes the exploration log, the models and their files and the scenario; returns the log's digest. */
    private String writeModels(RunFolder.Session folder, SimulatedSystem.Robot robot, Experiment.Outcome o) {
        Scenario s = robot.scenario();
        long seed = settings.experiment().seed();
        Path arff = folder.file(RunFolder.EXPLORATION);
        TransitionIO.writeArff(o.data(), s.name(), arff, true);
        String sha = Hashes.sha256(arff);
        int rows = o.data().size();
        RunFiles.writeQualitative(folder, o.data(), o.qualitative(),
                Provenances.of(sha, rows, seed, o.qualitative().options(), s), settings.exports());
        RunFiles.writeGrid(folder, o.grid(), Provenances.of(sha, rows, seed, o.grid().options(), s));
        if (o.refinement() != null) {
            RunFiles.writeRefined(folder, o.refinement(), Provenances.of(sha, rows, seed, o.refined().options(), s));
        }
        OutputFiles.writeString(folder.file(RunFolder.SCENARIO), true, robot.scenarioJson());
        return sha;
    }

    private static long millisSince(long t0) {
        return (System.nanoTime() - t0) / 1_000_000;
    }
}
