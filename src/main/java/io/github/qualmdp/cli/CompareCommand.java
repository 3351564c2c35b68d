package io.github.qualmdp.cli;

import io.github.qualmdp.chart.Figures;
import io.github.qualmdp.eval.Ablation;
import io.github.qualmdp.eval.ComparisonTable;
import io.github.qualmdp.eval.Experiment;
import io.github.qualmdp.eval.ModelLegend;
import io.github.qualmdp.eval.ModelScore;
import io.github.qualmdp.eval.Oracle;
import io.github.qualmdp.eval.OracleCache;
import io.github.qualmdp.eval.RunRecords;
import io.github.qualmdp.eval.ScenarioResult;
import io.github.qualmdp.eval.WorldSummary;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.files.RunFolder;
import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.refine.RefineOptions;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.World;
import io.github.qualmdp.sim.control.ControlSystem;

import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.Callable;
import java.util.stream.Collectors;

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
 * record {@code compare.json} (with the manifest) last. Sets of generated worlds ({@code --generated standard:1001-1300}) print one line per world and
 * a {@link WorldSummary} per set (also in {@code summary.md} and {@code summary.csv}); their
 * per-world rows go to the tables. Comparison figures are drawn for at most
 * {@value #MAX_FIGURE_SCENARIOS} scenarios.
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

    /** Exploration seeds of a named scenario when {@code --seeds} is not given. */
    static final List<Long> DEFAULT_SEEDS = List.of(1L, 2L, 3L);
    /** Most scenarios in a table whose comparison figures are drawn (one group of bars each). */
    static final int MAX_FIGURE_SCENARIOS = 12;

    @Parameters(arity = "0..*", paramLabel = "SCENARIO", description = ScenarioFlags.SCENARIO
            + "; repeatable (default, without --generated: the paper's four, one-goal to mixed).")
    List<String> scenarios = new ArrayList<>();

    @Option(names = "--generated", paramLabel = "FAMILY:SEEDS", converter = GeneratedWorlds.Converter.class,
            description = {"Generated worlds of a family, e.g. standard:1001-1300 or walls:1,5,9, or control systems "
                + "of a family, e.g. pendulum:101-200 (repeatable; robot families: standard, open, walls; control "
                + "families: pendulum, mountain-car, double-integrator, cart-pole, each with its own discount, time step, "
                + "exploration episode length and oracle grid, " + DEFAULT_SYSTEM_TRANSITIONS + " transitions unless "
                + "--transitions). Each world is explored once, with its own seed, unless --seeds is "
                + "given; each set gets a summary (summary.md, summary.csv) and one row per world in table.csv."})
    List<GeneratedWorlds> generated = new ArrayList<>();

    @Option(names = "--seeds", paramLabel = "SEEDS", converter = SeedList.Converter.class,
            description = "Exploration seeds: numbers and ranges, e.g. 1,2,3 or 1-9 (default: 1,2,3 for named scenarios, a generated world's own seed).")
    SeedList seeds;

    /** Solves per model to time for a named scenario when {@code --repeat} is not given. */
    static final int DEFAULT_REPEAT = 11;
    /**
     * Solves per model to time for a generated world when {@code --repeat} is not given: a set
     * reports the median over its worlds of the solve-time ratio, which needs no 11 solves a world.
     */
    static final int DEFAULT_GENERATED_REPEAT = 3;

    @Option(names = "--repeat", paramLabel = "N", description = "Solves per model to time; the median is reported (default: "
            + DEFAULT_REPEAT + " for a named scenario, " + DEFAULT_GENERATED_REPEAT + " for a generated world).")
    Integer repeat;

    @Option(names = "--oracle-cache", paramLabel = "DIR",
            description = "Folder of the cached oracles (oracle-<scenario>.bin, keyed by the scenario and the oracle's settings), "
                + "shared between compare folders (default: the output folder). A file of a cache's name there that is "
                + "not a qualmdp oracle cache is replaced only with --force.")
    Path oracleCache;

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
    record Json(String folder, io.github.qualmdp.files.RunRecord record, List<ScenarioResult> runs,
                List<ComparisonTable.Row> table, List<WorldSummary> summaries,
                Map<String, List<List<Ablation.Row>>> ablations) {
    }

    @Option(names = "--no-refine", description = "Leave out the refined row (refinement is on by default; --refine CRITERION picks the criteria).")
    boolean noRefine;

    /**
     * A scenario to run, with its exploration seeds and the generated set it belongs to (null:
     * named); or, with {@code scenario} null, a control system of a generated set.
     */
    private record Job(Scenario scenario, ControlSystem system, List<Long> seeds, String set) {
        String name() {
            return scenario != null ? scenario.name() : system.name();
        }
    }

    @Override
    public Integer call() {
        PrintWriter w = spec.commandLine().getOut();
        List<String> names = scenarios.isEmpty() && generated.isEmpty() ? Scenarios.paperNames() : scenarios;
        List<Job> jobs = new ArrayList<>();
        for (String n : names) {
            jobs.add(new Job(scenarioFlags.apply(Scenarios.load(n)), null, seeds != null ? seeds.seeds() : DEFAULT_SEEDS,
                    null));
        }
        for (GeneratedWorlds g : generated) {
            for (Scenario s : g.worlds()) {
                jobs.add(new Job(scenarioFlags.apply(s), null,
                        seeds != null ? seeds.seeds() : List.of(s.exploration().seed()), g.label()));
            }
            for (ControlSystem c : g.systems()) {
                jobs.add(new Job(null, c, seeds != null ? seeds.seeds() : List.of(c.seed()), g.label()));
            }
        }
        Set<String> seen = new HashSet<>();
        for (Job j : jobs) {
            if (!seen.add(j.name())) {
                throw new InvalidInputException("compare: scenario " + j.name()
                        + " is given twice (its rows and oracle cache would mix)");
            }
        }
        if (oracleCache != null && Files.exists(oracleCache) && !Files.isDirectory(oracleCache)) {
            throw new InvalidInputException(oracleCache + ": is a file, expected a folder (--oracle-cache)");
        }
        if (oracleCache != null && oracleCache.toAbsolutePath().normalize().equals(out.toAbsolutePath().normalize())) {
            oracleCache = null; // the output folder's own caches, which its manifest lists
        }
        RefineOptions refine = noRefine ? null : refineFlags.optionsOrDefault();
        String legend = ModelLegend.markdown(model.options(0.9), gridCell, refine);
        if (jobs.stream().anyMatch(j -> j.system() != null)) {
            legend += SYSTEMS_LEGEND;
        }
        List<String> files = new ArrayList<>(List.of(RunFolder.TABLE_MD, RunFolder.TABLE_CSV, RunFolder.ABLATION_MD,
                RunFolder.SUMMARY_MD, RunFolder.SUMMARY_CSV));
        files.addAll(RunFolder.comparisonFigures());
        for (Job j : jobs) {
            Scenario s = j.scenario();
            if (s == null) {
                continue; // a control system's oracle is solved in the run, from its own grid
            }
            if (oracleCache == null) {
                files.add(RunFolder.compareOracle(s.name()));
            } else {
                checkCache(oracleCache.resolve(RunFolder.compareOracle(s.name())));
            }
            Oracle.requireFeasible(s, evaluation.oracle(s));
            io.github.qualmdp.learn.Limits limits = model.options(s.discount()).limits();
            io.github.qualmdp.scenario.Scorable.require(s, evaluation.oracle(s).cell(), limits.shapes(),
                    limits.obstacles(), "--limit NAME=N raises it");
            Learner.requireGridFeasible(Learner.gridCells(new double[] {s.area().xMin(), s.area().yMin()},
                    new double[] {s.area().xMax(), s.area().yMax()}, gridCell), World.ACTIONS.size(), gridCell);
        }
        List<ScenarioResult> results = new ArrayList<>();
        List<ScenarioResult> named = new ArrayList<>();
        Map<String, List<ScenarioResult>> bySet = new LinkedHashMap<>();
        generated.forEach(g -> bySet.put(g.label(), new ArrayList<>()));
        Map<String, Long> stageMillis = new LinkedHashMap<>();
        Map<String, List<List<Ablation.Row>>> ablations = new LinkedHashMap<>();
        Set<Long> usedSeeds = new LinkedHashSet<>();
        ComparisonTable t;
        List<WorldSummary> summaries = new ArrayList<>();
        Progress progress = output.progress(spec);
        PrintWriter text = output.json ? new PrintWriter(java.io.Writer.nullWriter()) : w;
        io.github.qualmdp.files.RunRecord record;
        try (RunFolder.Session folder = RunFolder.open(out, "compare", RunFolder.COMPARE_RECORD, files, force)) {
            progress.live();
            for (Job job : jobs) {
                Scenario s = job.scenario();
                if (s == null) {
                    for (long seed : job.seeds()) {
                        usedSeeds.add(seed);
                        long t0 = System.nanoTime();
                        progress.note(job.name() + " seed " + seed);
                        Experiment.SystemOutcome o = Experiment.run(job.system(), job.system().discount(),
                                systemSettings(job.system(), seed, solveRepeats(job), refine), progress);
                        results.add(o.result());
                        o.timingsMillis().forEach((k, v) -> stageMillis.merge(k, v, Long::sum));
                        bySet.get(job.set()).add(o.result());
                        text.println(worldLine(o.result(), (System.nanoTime() - t0) / 1e9));
                        text.flush();
                    }
                    continue;
                }
                for (long seed : job.seeds()) {
                    usedSeeds.add(seed);
                    Experiment.Settings st;
                    try {
                        st = new Experiment.Settings(transitions != null ? transitions : s.exploration().transitions(),
                                s.exploration().episodeLength(), seed, gridCell, evaluation.oracle(s),
                                evaluation.evaluation(), solveRepeats(job), model.options(s.discount()))
                                .withRefine(refine);
                    } catch (IllegalArgumentException e) {
                        throw new InvalidInputException("compare: " + e.getMessage());
                    }
                    long t0 = System.nanoTime();
                    Path cache = oracleCache != null ? oracleCache.resolve(RunFolder.compareOracle(s.name()))
                            : folder.file(RunFolder.compareOracle(s.name()));
                    progress.note(s.name() + " seed " + seed);
                    Experiment.Outcome o = Experiment.run(s, st, cache, progress);
                    results.add(o.result());
                    o.timingsMillis().forEach((k, v) -> stageMillis.merge(k, v, Long::sum));
                    if (job.set() != null) {
                        bySet.get(job.set()).add(o.result());
                        text.println(worldLine(o.result(), (System.nanoTime() - t0) / 1e9));
                    } else {
                        named.add(o.result());
                        text.printf(Locale.ROOT, "%s seed %d:%n", s.name(), seed);
                        RunCommand.print(text, o.result());
                    }
                    List<Ablation.Row> ab = ablationFlags.ablation(o, st);
                    if (ab != null) {
                        ablations.computeIfAbsent(s.name(), k -> new ArrayList<>()).add(ab);
                        text.print(Ablation.markdown(ab));
                    }
                    text.flush();
                }
            }
            t = ComparisonTable.of(results);
            OutputFiles.writeString(folder.file(RunFolder.TABLE_MD), true, t.markdown() + "\n" + legend);
            OutputFiles.writeString(folder.file(RunFolder.TABLE_CSV), true, t.csv());
            bySet.forEach((label, rs) -> summaries.add(WorldSummary.of(label, rs)));
            if (!summaries.isEmpty()) {
                OutputFiles.writeString(folder.file(RunFolder.SUMMARY_MD), true,
                        summaries.stream().map(WorldSummary::markdown).collect(Collectors.joining("\n"))
                                + "\n" + legend);
                OutputFiles.writeString(folder.file(RunFolder.SUMMARY_CSV), true, WorldSummary.csvHeader()
                        + summaries.stream().map(WorldSummary::csvRows).collect(Collectors.joining()));
            }
            if (!ablations.isEmpty()) {
                OutputFiles.writeString(folder.file(RunFolder.ABLATION_MD), true, Ablation.summary(ablations));
            }
            if (jobs.size() <= MAX_FIGURE_SCENARIOS) {
                try (io.github.qualmdp.learn.Stages.Stage x = progress.begin("figures", 0)) {
                    folder.wrote(Figures.writeComparisonFigures(folder.file(RunFolder.TABLE_CSV), out));
                }
            }
            record = folder.commit(RunRecords.compare(jobs.stream().map(Job::scenario).filter(x -> x != null).toList(),
                    jobs.stream().map(Job::system).filter(x -> x != null).toList(), List.copyOf(usedSeeds),
                    transitions, gridCell, repeat != null ? repeat : DEFAULT_REPEAT,
                    refine == null ? null : refine.toString()));
        }
        if (output.json) {
            OutputFlags.printJson(spec, new Json(out.toString(), record, results, t.rows(), summaries, ablations));
            return 0;
        }
        if (!named.isEmpty()) {
            w.println();
            w.print(summaries.isEmpty() ? t.markdown() : ComparisonTable.of(named).markdown());
        }
        for (WorldSummary ws : summaries) {
            w.println();
            w.print(ws.markdown());
        }
        if (!ablations.isEmpty()) {
            w.println();
            w.print(Ablation.summary(ablations));
        }
        w.println();
        w.print(legend);
        if (!summaries.isEmpty()) {
            w.println();
            w.println("time per stage over all runs (s): " + stageMillis.entrySet().stream()
                    .map(e -> e.getKey() + " " + String.format(Locale.ROOT, "%.1f", e.getValue() / 1000.0))
                    .collect(Collectors.joining(", ")));
        }
        w.printf("wrote %s%n", out);
        w.flush();
        return 0;
    }

    /**
     * Refuses a file of a cache's name in {@code --oracle-cache} that the run would replace but that
     * is no qualmdp oracle cache (a user's file, a link, a damaged cache), unless {@code --force}.
     */
    private void checkCache(Path cache) {
        if (Files.isDirectory(cache, java.nio.file.LinkOption.NOFOLLOW_LINKS)) {
            throw new InvalidInputException(cache + ": is a folder, expected an oracle cache file (--oracle-cache)");
        }
        if (!force && Files.exists(cache, java.nio.file.LinkOption.NOFOLLOW_LINKS) && !OracleCache.isCache(cache)) {
            throw new InvalidInputException(cache + ": exists and is not a qualmdp oracle cache"
                    + (Files.isSymbolicLink(cache) ? " (a symbolic link)" : "") + "; pass --force to overwrite it");
        }
    }

    /**
     * The settings of a run on control system {@code c}: its exploration episode length, the
     * transitions of {@code --transitions} (default {@value #DEFAULT_SYSTEM_TRANSITIONS}), the grid
     * baseline's cells per variable ({@link Experiment#defaultGridCells}), the system's oracle grid.
     */
    private Experiment.SystemSettings systemSettings(ControlSystem c, long seed, int repeats, RefineOptions refine) {
        try {
            return new Experiment.SystemSettings(transitions != null ? transitions : DEFAULT_SYSTEM_TRANSITIONS,
                    c.episodeLength(), seed, Experiment.defaultGridCells(c), c.oracleCells(),
                    io.github.qualmdp.eval.GridOracle.Options.defaults(), evaluation.evaluation(), repeats,
                    model.options(c.discount()), refine);
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException("compare: " + e.getMessage());
        }
    }

    /** What the legend adds when control systems are measured: where their models differ from the robot world's. */
    static final String SYSTEMS_LEGEND = "- **control systems**: each explored from its own starts for its own episode "
            + "length, at its family's discount; the grid has round(20^(2/d)) cells a side over each of its d variables' "
            + "bounds (not --grid-cell); the motion prior and the refinement's obstacle and reward-extent criteria are "
            + "used only where the log passes the motion check (a move's displacement independent of where it starts), "
            + "which control logs fail; the oracle is value iteration on the true dynamics over the family's grid.\n";

    /** Transitions a control system's exploration takes without {@code --transitions}. */
    static final int DEFAULT_SYSTEM_TRANSITIONS = 20_000;

    private int solveRepeats(Job job) {
        return repeat != null ? repeat : job.set() == null ? DEFAULT_REPEAT : DEFAULT_GENERATED_REPEAT;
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
