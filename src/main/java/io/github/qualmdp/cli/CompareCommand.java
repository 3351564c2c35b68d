package io.github.qualmdp.cli;

import io.github.qualmdp.eval.Ablation;
import io.github.qualmdp.eval.ComparisonTable;
import io.github.qualmdp.eval.ModelScore;
import io.github.qualmdp.eval.ScenarioResult;
import io.github.qualmdp.eval.WorldSummary;
import io.github.qualmdp.files.RunRecord;
import io.github.qualmdp.job.CompareJob;
import io.github.qualmdp.job.CompareSettings;
import io.github.qualmdp.job.SimulatedSystem;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.control.ControlSystem;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import java.util.stream.Collectors;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code qualmdp compare}: parses the flags into {@link CompareSettings} (the named scenarios,
 * the generated worlds and control systems of {@code --generated}), runs the {@link CompareJob}
 * (the paper's Table 1, measured) and prints a line or a block per run as it is made, then the
 * tables, the summaries of generated sets and the legend, or {@code --json}.
 */
@Command(name = "compare", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = {"Reproduces the paper's Table 1: qualitative MDP against the 50 cm grid (and refined q-states).",
            "%nFor every scenario and exploration seed, learns the models from the same samples, times their "
                + "solution (median of --repeat solves, flattening included) and scores them against the oracle; "
                + "a third row holds the refined q-states (--no-refine drops it). Prints the table as Markdown "
                + "and writes table.md and table.csv (and ablation.md with --ablation).",
            "%nWith --generated FAMILY:SEEDS, every generated world is a row of table.csv; the command prints one line "
                + "per world and a summary per set (mean score with its standard error across worlds, median, min, the "
                + "difference to the grid, the share of worlds more than 0.05 below it, states and solve-time ratios), "
                + "also written to summary.md and summary.csv.%n"})
public final class CompareCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(arity = "0..*", paramLabel = "SCENARIO", description = ScenarioFlags.SCENARIO
            + "; repeatable (default, without --generated: the paper's four, one-goal to mixed).")
    List<String> scenarios = new ArrayList<>();

    @Option(names = "--generated", paramLabel = "FAMILY:SEEDS", converter = GeneratedWorlds.Converter.class,
            description = {"Generated worlds of a family, e.g. standard:1001-1300 or walls:1,5,9, or control systems "
                + "of a family, e.g. pendulum:101-200 (repeatable; robot families: standard, open, walls; control "
                + "families: pendulum, mountain-car, double-integrator, cart-pole, each with its own discount, time step, "
                + "exploration episode length and oracle grid, " + CompareSettings.DEFAULT_SYSTEM_TRANSITIONS + " transitions unless "
                + "--transitions). Each world is explored once, with its own seed, unless --seeds is "
                + "given; each set gets a summary (summary.md, summary.csv) and one row per world in table.csv."})
    List<GeneratedWorlds> generated = new ArrayList<>();

    @Option(names = "--seeds", paramLabel = "SEEDS", converter = SeedList.Converter.class,
            description = "Exploration seeds: numbers and ranges, e.g. 1,2,3 or 1-9 (default: 1,2,3 for named scenarios, a generated world's own seed).")
    SeedList seeds;

    @Option(names = "--repeat", paramLabel = "N", description = "Solves per model to time; the median is reported (default: "
            + CompareSettings.DEFAULT_REPEAT + " for a named scenario, " + CompareSettings.DEFAULT_GENERATED_REPEAT + " for a generated world).")
    Integer repeat;

    @Option(names = "--oracle-cache", paramLabel = "DIR",
            description = "Folder of the cached oracles (oracle-<scenario>.bin, keyed by the scenario and the oracle's settings), "
                + "shared between compare folders (default: the output folder). A file of a cache's name there that is "
                + "not a qualmdp oracle cache is replaced only with --force.")
    Path oracleCache;

    @Option(names = "--transitions", paramLabel = "N", description = "Transitions per exploration (default: the scenario's).")
    Integer transitions;

    @Mixin
    GridCellFlag gridCell = new GridCellFlag();

    @Option(names = "--out", paramLabel = "DIR", description = "Output folder (default: output/compare).")
    Path out = Path.of("output", "compare");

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

    /**
     * What {@code compare --json} prints: the folder, its record ({@code compare.json}), every
     * scenario and seed measured, the table's rows, the summaries of generated sets and the ablations.
     */
    record Json(String folder, RunRecord record, List<ScenarioResult> runs, List<ComparisonTable.Row> table,
                List<WorldSummary> summaries, Map<String, List<List<Ablation.Row>>> ablations) {
    }

    @Option(names = "--no-refine", description = "Leave out the refined row (refinement is on by default; --refine CRITERION picks the criteria).")
    boolean noRefine;

    @Override
    public Integer call() {
        PrintWriter w = spec.commandLine().getOut();
        PrintWriter text = output.json ? new PrintWriter(java.io.Writer.nullWriter()) : w;
        CompareJob.Result r = new CompareJob(settings(), output.progress(spec)).run(m -> {
            if (m.set() != null) {
                text.println(worldLine(m.result(), m.seconds()));
            } else {
                text.printf(Locale.ROOT, "%s seed %d:%n", m.result().scenario(), m.result().seed());
                RunCommand.print(text, m.result());
            }
            if (m.ablation() != null) {
                text.print(Ablation.markdown(m.ablation()));
            }
            text.flush();
        });
        if (output.json) {
            OutputFlags.printJson(spec, new Json(r.folder().toString(), r.record(), r.results(), r.table().rows(),
                    r.summaries(), r.ablations()));
            return 0;
        }
        printTables(w, r);
        w.printf("wrote %s%n", r.folder());
        w.flush();
        return 0;
    }

    /** The comparison these flags ask for, checked ({@link CompareSettings}). */
    CompareSettings settings() {
        Double discount = scenarioFlags.discount;
        List<CompareSettings.Entry> entries = new ArrayList<>();
        List<String> names = scenarios.isEmpty() && generated.isEmpty() ? Scenarios.paperNames() : scenarios;
        for (String n : names) {
            entries.add(new CompareSettings.Entry(SimulatedSystem.Robot.load(n, discount),
                    seeds != null ? seeds.seeds() : CompareSettings.DEFAULT_SEEDS, null));
        }
        for (GeneratedWorlds g : generated) {
            for (Scenario s : g.worlds()) {
                entries.add(new CompareSettings.Entry(SimulatedSystem.Robot.of(s, discount),
                        seeds != null ? seeds.seeds() : List.of(s.exploration().seed()), g.label()));
            }
            for (ControlSystem c : g.systems()) {
                entries.add(new CompareSettings.Entry(new SimulatedSystem.Control(c),
                        seeds != null ? seeds.seeds() : List.of(c.seed()), g.label()));
            }
        }
        return new CompareSettings(entries, generated.stream().map(GeneratedWorlds::label).toList(), out, force.force,
                oracleCache, transitions, gridCell.cell, repeat, model.settings(), evaluation.settings(),
                noRefine ? null : refineFlags.settings().optionsOrDefault(), ablationFlags.ablation);
    }

    /** The tables after the runs: the named scenarios', each set's summary, the ablations, the legend. */
    private static void printTables(PrintWriter w, CompareJob.Result r) {
        if (!r.named().isEmpty()) {
            w.println();
            w.print(r.summaries().isEmpty() ? r.table().markdown() : ComparisonTable.of(r.named()).markdown());
        }
        for (WorldSummary ws : r.summaries()) {
            w.println();
            w.print(ws.markdown());
        }
        if (!r.ablations().isEmpty()) {
            w.println();
            w.print(Ablation.summary(r.ablations()));
        }
        w.println();
        w.print(r.legend());
        if (!r.summaries().isEmpty()) {
            w.println();
            w.println("time per stage over all runs (s): " + r.stageMillis().entrySet().stream()
                    .map(e -> e.getKey() + " " + String.format(Locale.ROOT, "%.1f", e.getValue() / 1000.0))
                    .collect(Collectors.joining(", ")));
        }
    }

    /** One line per generated world: name, seed, each model's normalized score, the seconds it took. */
    static String worldLine(ScenarioResult r, double seconds) {
        StringBuilder b = new StringBuilder(String.format(Locale.ROOT, "%s seed %d:", r.scenario(), r.seed()));
        for (ModelScore m : r.models()) {
            b.append(String.format(Locale.ROOT, "  %s %.3f", m.model(), m.score()));
        }
        return b.append(String.format(Locale.ROOT, "  (%.1f s)", seconds)).toString();
    }
}
