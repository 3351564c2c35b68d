package io.github.qualmdp.cli;

import io.github.qualmdp.eval.ModelScore;
import io.github.qualmdp.eval.ScenarioResult;
import io.github.qualmdp.files.RunRecord;
import io.github.qualmdp.job.Flags;
import io.github.qualmdp.job.RunJob;
import io.github.qualmdp.job.SimulatedSystem;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code qualmdp run}: parses the flags into {@link RunJob.Settings} (the scenario's robot world, or
 * the control system of {@code --system}), runs the {@link RunJob} (explore, learn, solve, evaluate, write the run folder) and
 * prints the scores, or {@code --json}.
 */
@Command(name = Flags.RUN, mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = {"Runs the main job on a scenario (or, with --system, a control system): explore, learn, solve, evaluate.",
            "%nExplores the scenario at random, learns the qualitative MDP (J48 reward tree -> Q-tree -> one K2 "
                + "DBN per action -> value iteration) and the uniform-grid baseline from the same samples, solves "
                + "both, scores them against the oracle, and writes exploration.arff, the Weka exports, model.json, "
                + "grid-model.json, dbn-<action>.xml, report.md and run.json into the output folder (a scenario's run also "
                + "scenario.json, its oracle cache and the figures). Running it again replaces its own earlier folder.%n"})
public final class RunCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(index = "0", arity = "0..1", paramLabel = "SCENARIO",
            description = ScenarioFlags.SCENARIO + " (default: ${DEFAULT-VALUE}).")
    String scenario = SimulatedSystem.DEFAULT_SCENARIO;

    @Mixin
    SystemFlag system = new SystemFlag();

    @Option(names = Flags.OUT, paramLabel = "DIR", description = "Output folder (default: output/NAME, NAME the scenario's name).")
    Path out;

    @Option(names = Flags.SEED, paramLabel = "N", description = "Exploration seed (default: the scenario's).")
    Long seed;

    @Option(names = Flags.TRANSITIONS, paramLabel = "N", description = "Transitions to explore (default: the scenario's).")
    Integer transitions;

    @Option(names = "--episode-length", paramLabel = "N", description = "Steps per exploration episode (default: the scenario's).")
    Integer episodeLength;

    @Mixin
    GridCellFlag gridCell = new GridCellFlag();

    @Option(names = "--repeat", paramLabel = "N", description = "Solves per model to time; the median is reported (default: ${DEFAULT-VALUE}).")
    int repeat = RunJob.DEFAULT_REPEAT;

    @Mixin
    ForceFlag force = new ForceFlag();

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
    record Json(String folder, RunRecord record) {
    }

    @Override
    public Integer call() {
        // the scenario's text is read now, before the folder is opened: it may be the scenario.json the run replaces
        SimulatedSystem sys = system.resolve(spec, scenario, scenarioFlags.discount);
        Progress progress = output.progress(spec);
        RunJob.Settings settings = sys instanceof SimulatedSystem.Robot robot
                ? RunJob.Settings.of(robot, out, force.force, transitions, episodeLength, seed, gridCell.cell, repeat,
                        model.settings(), evaluation.settings(), refineFlags.settings(), ablationFlags.ablation,
                        exportFlags.exports())
                : RunJob.Settings.of((SimulatedSystem.Control) sys, out, force.force, transitions, episodeLength, seed,
                        repeat, model.settings(), evaluation.settings(), refineFlags.settings(), ablationFlags.ablation,
                        exportFlags.exports());
        RunJob.Result r = new RunJob(settings, progress).run();
        if (output.json) {
            OutputFlags.printJson(spec, new Json(r.folder().toString(), r.record()));
            return 0;
        }
        PrintWriter w = spec.commandLine().getOut();
        print(w, r.scores());
        w.printf("wrote %s%n", r.folder());
        w.flush();
        return 0;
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
