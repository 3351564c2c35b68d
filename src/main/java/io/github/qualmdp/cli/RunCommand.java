package io.github.qualmdp.cli;

import io.github.qualmdp.data.TransitionIO;
import io.github.qualmdp.eval.Evaluator;
import io.github.qualmdp.eval.Experiment;
import io.github.qualmdp.eval.ModelScore;
import io.github.qualmdp.eval.Oracle;
import io.github.qualmdp.eval.RunRecords;
import io.github.qualmdp.eval.RunReport;
import io.github.qualmdp.eval.ScenarioResult;
import io.github.qualmdp.files.Hashes;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.files.RunFolder;
import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.learn.ModelView;
import io.github.qualmdp.learn.Provenances;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.scenario.Area;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.World;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code qualmdp run}: the main job. Explores a scenario, learns the qualitative MDP and the grid
 * baseline from the same samples, solves both, scores them against the oracle and writes every
 * file of DESIGN.md §3 into a {@link RunFolder} ({@code output/<scenario>/} by default), its record
 * {@code run.json} with the manifest last: an earlier qualmdp run there is replaced, any other
 * non-empty folder needs {@code --force}.
 */
@Command(name = "run", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = {"Runs the main job on a scenario: explore, learn, solve, evaluate.",
            "%nExplores the scenario at random, learns the qualitative MDP (J48 reward tree -> Q-tree -> one K2 "
                + "DBN per action -> value iteration) and the uniform-grid baseline from the same samples, solves "
                + "both, scores them against the oracle, and writes exploration.arff, the Weka exports, model.json, "
                + "grid-model.json, dbn-<action>.xml, report.md and run.json into the output folder. Running it "
                + "again replaces its own earlier folder.%n"})
public final class RunCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(index = "0", arity = "0..1", paramLabel = "SCENARIO",
            description = ScenarioFlags.SCENARIO + " (default: ${DEFAULT-VALUE}).")
    String scenario = Scenarios.DEFAULT;

    @Option(names = "--out", paramLabel = "DIR", description = "Output folder (default: output/NAME, NAME the scenario's name).")
    Path out;

    @Option(names = "--seed", paramLabel = "N", description = "Exploration seed (default: the scenario's).")
    Long seed;

    @Option(names = "--transitions", paramLabel = "N", description = "Transitions to explore (default: the scenario's).")
    Integer transitions;

    @Option(names = "--episode-length", paramLabel = "N", description = "Steps per exploration episode (default: the scenario's).")
    Integer episodeLength;

    @Option(names = "--grid-cell", paramLabel = "M", description = "Cell size of the grid baseline in metres (default: ${DEFAULT-VALUE}).")
    double gridCell = 0.5;

    @Option(names = "--repeat", paramLabel = "N", description = "Solves per model to time; the median is reported (default: ${DEFAULT-VALUE}).")
    int repeat = 5;

    @Option(names = "--force", description = "Write into a folder that qualmdp did not write (its files are never "
            + "deleted; those of the same names are overwritten).")
    boolean force;

    @Mixin
    ModelFlags model = new ModelFlags();

    @Mixin
    EvaluationFlags evaluation = new EvaluationFlags();

    @Mixin
    RefineFlags refineFlags = new RefineFlags();

    @Mixin
    AblationFlags ablationFlags = new AblationFlags();

    @Mixin
    ScenarioFlags scenarioFlags = new ScenarioFlags();

    @Mixin
    OutputFlags output = new OutputFlags();

    @Mixin
    ExportFlags exportFlags = new ExportFlags();

    /** What {@code run --json} prints: the folder written and its record ({@code run.json}). */
    record Json(String folder, io.github.qualmdp.files.RunRecord record) {
    }

    @Override
    public Integer call() {
        PrintWriter w = spec.commandLine().getOut();
        Scenario s = scenarioFlags.apply(Scenarios.load(scenario));
        Progress progress = output.progress(spec);
        Path dir = out != null ? out : RunFolder.defaultFolder(s.name());
        Experiment.Settings st = settings(s).withRefine(refineFlags.options());
        Oracle.requireFeasible(s, st.oracle());
        checkLimits(s, st);
        Learner.requireGridFeasible(Learner.gridCells(new double[] {s.area().xMin(), s.area().yMin()},
                new double[] {s.area().xMax(), s.area().yMax()}, gridCell), World.ACTIONS.size(), gridCell);
        io.github.qualmdp.scenario.Scorable.require(s, st.oracle().cell(), st.learn().limits().shapes(),
                st.learn().limits().obstacles(), "--limit NAME=N raises it");
        boolean refined = st.refine() != null;
        List<String> files = new ArrayList<>(List.of(RunFolder.EXPLORATION, RunFolder.SCENARIO, RunFolder.ORACLE,
                RunFolder.REPORT));
        files.addAll(RunFolder.modelFiles(World.ACTIONS, true, refined));
        files.addAll(RunFolder.runFigures(true, true, refined));
        files.add(RunFolder.DIAGNOSTICS);
        // read before the folder is opened: a scenario file may be the scenario.json that the run replaces
        String scenarioText = scenarioFlags.discount == null ? Scenarios.text(scenario)
                : io.github.qualmdp.scenario.ScenarioWriter.json(s);
        io.github.qualmdp.files.RunRecord record;
        try (RunFolder.Session folder = RunFolder.open(dir, "run", RunFolder.RECORD, files, force)) {
            progress.live();
            progress.note(String.format(Locale.ROOT, "scenario %s: exploring %d transitions (seed %d)", s.name(),
                    st.transitions(), st.seed()));
            Experiment.Outcome o = Experiment.run(s, st, folder.file(RunFolder.ORACLE), progress);
            Map<String, Long> timings = new LinkedHashMap<>(o.timingsMillis());
            Path arff = folder.file(RunFolder.EXPLORATION);
            String sha;
            io.github.qualmdp.learn.Diagnostics diagnostics;
            try (io.github.qualmdp.learn.Stages.Stage x = progress.begin("write models and exports", 0)) {
                long t0 = System.nanoTime();
                TransitionIO.writeArff(o.data(), s.name(), arff, true);
                sha = Hashes.sha256(arff);
                int rows = o.data().size();
                RunFiles.writeQualitative(folder, o.data(), o.qualitative(),
                        Provenances.of(sha, rows, st.seed(), o.qualitative().options(), s), exportFlags.exports());
                RunFiles.writeGrid(folder, o.grid(), Provenances.of(sha, rows, st.seed(), o.grid().options(), s));
                if (o.refinement() != null) {
                    RunFiles.writeRefined(folder, o.refinement(),
                            Provenances.of(sha, rows, st.seed(), o.refined().options(), s));
                }
                OutputFiles.writeString(folder.file(RunFolder.SCENARIO), true, scenarioText);
                diagnostics = io.github.qualmdp.learn.Diagnostics.of(o.data(), o.qualitative(),
                        io.github.qualmdp.learn.RewardTime.T.check(o.data(), o.qualitative()));
                diagnostics.write(folder.file(RunFolder.DIAGNOSTICS), true);
                timings.put("exports", millisSince(t0));
                t0 = System.nanoTime();
                OutputFiles.writeString(folder.file(RunFolder.REPORT), true,
                        RunReport.markdown(o, ablationFlags.ablation(o, st), diagnostics,
                                io.github.qualmdp.eval.ModelLegend.markdown(o.grid().options(), st.gridCell(),
                                        o.refinement() == null ? null : o.refinement().options())));
                timings.put("report", millisSince(t0));
            }
            try (io.github.qualmdp.learn.Stages.Stage x = progress.begin("figures", 0)) {
                // from the models in memory: the figures that redrawing the files just written gives
                long t0 = System.nanoTime();
                folder.wrote(io.github.qualmdp.chart.Figures.writeRunFigures(dir, new io.github.qualmdp.chart.RunData(
                        dir, s, o.world(), ModelView.of(o.qualitative()), ModelView.of(o.grid()),
                        o.refined() == null ? null : ModelView.of(o.refined()), o.oracle())
                        .withDiagnostics(diagnostics)));
                timings.put("figures", millisSince(t0));
            }
            record = folder.commit(RunRecords.run(o, st, sha, timings));
            if (!output.json) {
                print(w, o.result());
            }
        }
        if (output.json) {
            OutputFlags.printJson(spec, new Json(dir.toString(), record));
            return 0;
        }
        w.printf("wrote %s%n", dir);
        w.flush();
        return 0;
    }

    private static long millisSince(long t0) {
        return (System.nanoTime() - t0) / 1_000_000;
    }

    private static void checkLimits(Scenario s, Experiment.Settings st) {
        LearnOptions lo = st.learn();
        Learner.checkInputs(new World(s).schema(), lo.rewardVariables(), lo.maxRewardClasses(), lo.discretize(),
                lo.limits());
        Area a = s.area();
        Learner.checkGrid(List.of("x", "y"), Box.domain(new double[] {a.xMin(), a.yMin()},
                new double[] {a.xMax(), a.yMax()}), st.gridCell(), lo.limits());
    }

    private Experiment.Settings settings(Scenario s) {
        LearnOptions lo = model.options(s.discount());
        Oracle.Options oo = evaluation.oracle(s);
        Evaluator.Options eo = evaluation.evaluation();
        try {
            return new Experiment.Settings(transitions != null ? transitions : s.exploration().transitions(),
                    episodeLength != null ? episodeLength : s.exploration().episodeLength(),
                    seed != null ? seed : s.exploration().seed(), gridCell, oo, eo, repeat, lo);
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException("run: " + e.getMessage());
        }
    }

    static void print(PrintWriter w, ScenarioResult r) {
        w.printf(Locale.ROOT, "oracle J = %.3f, random J = %.3f%n", r.oracle().mean(), r.random().mean());
        for (ModelScore m : r.models()) {
            // an undefined score (the oracle no better than random) is "n/a", as in report.md, never NaN
            w.printf(Locale.ROOT, "%-12s %5d q-states %6d states %8d transitions  solve %.2e s  J = %.3f  score = %s%n",
                    m.model(), m.qStates(), m.states(), m.nonZeros(), m.solveSeconds(), m.returns().mean(),
                    Double.isNaN(m.score()) ? "n/a" : String.format(Locale.ROOT, "%.3f", m.score()));
        }
    }
}
