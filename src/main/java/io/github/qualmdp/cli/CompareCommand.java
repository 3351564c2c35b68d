package io.github.qualmdp.cli;

import io.github.qualmdp.chart.Figures;
import io.github.qualmdp.eval.Ablation;
import io.github.qualmdp.eval.ComparisonTable;
import io.github.qualmdp.eval.Experiment;
import io.github.qualmdp.eval.Oracle;
import io.github.qualmdp.eval.RunRecords;
import io.github.qualmdp.eval.ScenarioResult;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.files.RunFolder;
import io.github.qualmdp.learn.Learner;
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
 * {@code qualmdp compare}: the paper's Table 1, measured. For every scenario and exploration
 * seed, learns the qualitative MDP and the grid baseline from the same samples, times their
 * solution (median of {@code --repeat} solves, flattening included) and scores them against the
 * oracle; writes {@code table.md}, {@code table.csv} and the charts into a {@link RunFolder}, its
 * record {@code compare.json} (with the manifest) last.
 */
@Command(name = "compare", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = {"Reproduces the paper's Table 1: qualitative MDP against the 50 cm grid (and refined q-states).",
            "%nFor every scenario and exploration seed, learns the models from the same samples, times their "
                + "solution (median of --repeat solves, flattening included) and scores them against the oracle; "
                + "a third row holds the refined q-states (--no-refine drops it). Prints the table as Markdown "
                + "and writes table.md and table.csv (and ablation.md with --ablation).%n"})
public final class CompareCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(arity = "0..*", paramLabel = "SCENARIO", description = "Scenario files or bundled names (default: the paper's four; the bundled harder ones are u-trap, many-goals, walls-with-gaps).")
    List<String> scenarios = new ArrayList<>();

    @Option(names = "--seeds", split = ",", paramLabel = "N", description = "Exploration seeds (default: 1,2,3).")
    List<Long> seeds = new ArrayList<>(List.of(1L, 2L, 3L));

    @Option(names = "--repeat", paramLabel = "N", description = "Solves per model to time; the median is reported (default: ${DEFAULT-VALUE}).")
    int repeat = 11;

    @Option(names = "--transitions", paramLabel = "N", description = "Transitions per exploration (default: the scenario's).")
    Integer transitions;

    @Option(names = "--grid-cell", paramLabel = "M", description = "Cell size of the grid baseline (default: ${DEFAULT-VALUE}).")
    double gridCell = 0.5;

    @Option(names = "--out", paramLabel = "DIR", description = "Output folder (default: output/compare).")
    Path out = Path.of("output", "compare");

    @Option(names = "--force", description = "Write into a folder that qualmdp did not write (its files are never "
            + "deleted; those of the same names are overwritten).")
    boolean force;

    @Mixin
    ModelFlags model = new ModelFlags();

    @Mixin
    EvaluationFlags evaluation = new EvaluationFlags();

    @Mixin
    RefineFlags refineFlags = new RefineFlags();

    @Option(names = "--no-refine", description = "Leave out the refined row (refinement is on by default; --refine CRITERION picks the criteria).")
    boolean noRefine;

    @Override
    public Integer call() {
        PrintWriter w = spec.commandLine().getOut();
        List<String> names = scenarios.isEmpty() ? Scenarios.paperNames() : scenarios;
        if (seeds.isEmpty()) {
            throw new InvalidInputException("--seeds: give at least one seed");
        }
        List<Scenario> loaded = names.stream().map(Scenarios::load).toList();
        io.github.qualmdp.refine.RefineOptions refine = noRefine ? null : refineFlags.optionsOrDefault();
        List<String> files = new ArrayList<>(List.of(RunFolder.TABLE_MD, RunFolder.TABLE_CSV, RunFolder.ABLATION_MD));
        files.addAll(RunFolder.comparisonFigures());
        for (Scenario s : loaded) {
            files.add(RunFolder.compareOracle(s.name()));
            Oracle.requireFeasible(s, evaluation.oracle(s));
            Learner.requireGridFeasible(Learner.gridCells(new double[] {s.area().xMin(), s.area().yMin()},
                    new double[] {s.area().xMax(), s.area().yMax()}, gridCell), World.ACTIONS.size(), gridCell);
        }
        List<ScenarioResult> results = new ArrayList<>();
        Map<String, List<List<Ablation.Row>>> ablations = new LinkedHashMap<>();
        ComparisonTable t;
        try (RunFolder.Session folder = RunFolder.open(out, "compare", RunFolder.COMPARE_RECORD, files, force)) {
            for (Scenario s : loaded) {
                for (long seed : seeds) {
                    Experiment.Settings st;
                    try {
                        st = new Experiment.Settings(transitions != null ? transitions : s.exploration().transitions(),
                                s.exploration().episodeLength(), seed, gridCell, evaluation.oracle(s),
                                evaluation.evaluation(), repeat,
                                model.options(s.discount())).withRefine(refine);
                    } catch (IllegalArgumentException e) {
                        throw new InvalidInputException("compare: " + e.getMessage());
                    }
                    Experiment.Outcome o = Experiment.run(s, st, folder.file(RunFolder.compareOracle(s.name())),
                            x -> { });
                    results.add(o.result());
                    w.printf(Locale.ROOT, "%s seed %d:%n", s.name(), seed);
                    RunCommand.print(w, o.result());
                    List<Ablation.Row> ab = refineFlags.ablation(o, st);
                    if (ab != null) {
                        ablations.computeIfAbsent(s.name(), k -> new ArrayList<>()).add(ab);
                        w.print(Ablation.markdown(ab));
                    }
                    w.flush();
                }
            }
            t = ComparisonTable.of(results);
            OutputFiles.writeString(folder.file(RunFolder.TABLE_MD), true, t.markdown());
            OutputFiles.writeString(folder.file(RunFolder.TABLE_CSV), true, t.csv());
            if (!ablations.isEmpty()) {
                OutputFiles.writeString(folder.file(RunFolder.ABLATION_MD), true, Ablation.summary(ablations));
            }
            folder.wrote(Figures.writeComparisonFigures(folder.file(RunFolder.TABLE_CSV), out));
            folder.commit(RunRecords.compare(loaded, seeds, transitions, gridCell, repeat,
                    refine == null ? null : refine.toString()));
        }
        w.println();
        w.print(t.markdown());
        if (!ablations.isEmpty()) {
            w.println();
            w.print(Ablation.summary(ablations));
        }
        w.printf("wrote %s%n", out);
        w.flush();
        return 0;
    }
}
