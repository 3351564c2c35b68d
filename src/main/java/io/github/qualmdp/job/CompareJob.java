package io.github.qualmdp.job;

import io.github.qualmdp.chart.Figures;
import io.github.qualmdp.eval.Ablation;
import io.github.qualmdp.eval.ComparisonTable;
import io.github.qualmdp.eval.Experiment;
import io.github.qualmdp.eval.ModelLegend;
import io.github.qualmdp.eval.RunRecords;
import io.github.qualmdp.eval.ScenarioResult;
import io.github.qualmdp.eval.WorldSummary;
import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.files.RunFolder;
import io.github.qualmdp.files.RunLayout;
import io.github.qualmdp.files.RunRecord;
import io.github.qualmdp.learn.Stages;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.sim.control.ControlSystem;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import java.util.function.Consumer;
import java.util.stream.Collectors;

/**
 * The paper's Table 1, measured: for every system of its {@link CompareSettings} and every
 * exploration seed, learns the qualitative MDP, the grid baseline (and the refined q-states) from
 * the same samples, times their solution and scores them against the oracle; writes
 * {@code table.md}, {@code table.csv}, the summaries of generated sets, the ablations and the
 * comparison figures into a {@link RunFolder}, its record {@code compare.json} last. The use case
 * of {@code qualmdp compare}.
 */
public final class CompareJob {
    /** Most systems in a table whose comparison figures are drawn (one group of bars each). */
    public static final int MAX_FIGURE_SCENARIOS = 12;

    /**
     * One measured run, as it is made: its scores, the generated set it belongs to (null: a named
     * scenario), the seconds it took and its ablation rows (null: none asked).
     */
    public record Measured(ScenarioResult result, String set, double seconds, List<Ablation.Row> ablation) {
    }

    /**
     * What the comparison made: the folder and its record, every run's scores in order, those of the
     * named scenarios, the table, the summary of each generated set, the ablations by scenario, the
     * time per stage summed over the runs (ms) and the legend the tables carry.
     */
    public record Result(Path folder, RunRecord record, List<ScenarioResult> results, List<ScenarioResult> named,
                         ComparisonTable table, List<WorldSummary> summaries,
                         Map<String, List<List<Ablation.Row>>> ablations, Map<String, Long> stageMillis,
                         String legend) {
        public Result {
            results = List.copyOf(results);
            named = List.copyOf(named);
            summaries = List.copyOf(summaries);
            ablations = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(ablations));
            stageMillis = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(stageMillis));
        }
    }

    private final CompareSettings settings;
    private final Reporter reporter;

    public CompareJob(CompareSettings settings, Reporter reporter) {
        this.settings = Objects.requireNonNull(settings, "settings");
        this.reporter = Objects.requireNonNull(reporter, "reporter");
    }

    /** Measures every run, handing each to {@code each} as it is made, and writes the folder. */
    public Result run(Consumer<Measured> each) {
        CompareSettings st = settings;
        List<ScenarioResult> results = new ArrayList<>();
        List<ScenarioResult> named = new ArrayList<>();
        Map<String, List<ScenarioResult>> bySet = new LinkedHashMap<>();
        st.sets().forEach(label -> bySet.put(label, new ArrayList<>()));
        Map<String, Long> stageMillis = new LinkedHashMap<>();
        Map<String, List<List<Ablation.Row>>> ablations = new LinkedHashMap<>();
        Set<Long> usedSeeds = new LinkedHashSet<>();
        try (RunFolder.Session folder = RunFolder.open(st.out(), "compare", RunLayout.COMPARE_RECORD, st.files(),
                st.force())) {
            reporter.live();
            for (CompareSettings.Entry e : st.entries()) {
                for (long seed : e.seeds()) {
                    usedSeeds.add(seed);
                    long t0 = System.nanoTime();
                    reporter.note(e.name() + " seed " + seed);
                    Measured m = measure(folder, e, seed, stageMillis, t0);
                    results.add(m.result());
                    if (e.set() != null) {
                        bySet.get(e.set()).add(m.result());
                    } else {
                        named.add(m.result());
                    }
                    if (m.ablation() != null) {
                        ablations.computeIfAbsent(e.name(), k -> new ArrayList<>()).add(m.ablation());
                    }
                    each.accept(m);
                }
            }
            ComparisonTable t = ComparisonTable.of(results);
            List<WorldSummary> summaries = new ArrayList<>();
            bySet.forEach((label, rs) -> summaries.add(WorldSummary.of(label, rs)));
            writeTables(folder, t, summaries, ablations);
            RunRecord record = folder.commit(record(usedSeeds));
            return new Result(st.out(), record, results, named, t, summaries, ablations, stageMillis, st.legend());
        }
    }

    /** One run of entry {@code e} with exploration seed {@code seed}; its stage timings added to {@code ms}. */
    private Measured measure(RunFolder.Session folder, CompareSettings.Entry e, long seed, Map<String, Long> ms,
                             long t0) {
        if (e.system() instanceof SimulatedSystem.Control c) {
            Experiment.SystemOutcome o = Experiment.run(c.system(), c.discount(), settings.systemSettings(e, seed),
                    reporter);
            o.timingsMillis().forEach((k, v) -> ms.merge(k, v, Long::sum));
            return new Measured(o.result(), e.set(), seconds(t0), null);
        }
        Scenario s = ((SimulatedSystem.Robot) e.system()).scenario();
        Experiment.Settings st = settings.experiment(e, seed);
        Path cache = settings.oracleCache() != null ? settings.oracleCache().resolve(RunLayout.compareOracle(s.name()))
                : folder.file(RunLayout.compareOracle(s.name()));
        Experiment.Outcome o = Experiment.run(s, st, cache, reporter);
        o.timingsMillis().forEach((k, v) -> ms.merge(k, v, Long::sum));
        double took = seconds(t0);
        List<Ablation.Row> ab = settings.ablation() && st.refine() != null ? Ablation.run(o, st, st.refine()) : null;
        return new Measured(o.result(), e.set(), took, ab);
    }

    /** Writes the table, the summaries, the ablations and (for a small table) the comparison figures. */
    private void writeTables(RunFolder.Session folder, ComparisonTable t, List<WorldSummary> summaries,
                             Map<String, List<List<Ablation.Row>>> ablations) {
        String legend = settings.legend();
        OutputFiles.writeString(folder.file(RunLayout.TABLE_MD), true, t.markdown() + "\n" + legend);
        OutputFiles.writeString(folder.file(RunLayout.TABLE_CSV), true, t.csv());
        if (!summaries.isEmpty()) {
            OutputFiles.writeString(folder.file(RunLayout.SUMMARY_MD), true,
                    summaries.stream().map(WorldSummary::markdown).collect(Collectors.joining("\n")) + "\n" + legend);
            OutputFiles.writeString(folder.file(RunLayout.SUMMARY_CSV), true, WorldSummary.csvHeader()
                    + summaries.stream().map(WorldSummary::csvRows).collect(Collectors.joining()));
        }
        if (!ablations.isEmpty()) {
            OutputFiles.writeString(folder.file(RunLayout.ABLATION_MD), true, Ablation.summary(ablations));
        }
        if (settings.entries().size() <= MAX_FIGURE_SCENARIOS) {
            try (Stages.Stage x = reporter.begin("figures", 0)) {
                folder.wrote(Figures.writeComparisonFigures(folder.file(RunLayout.TABLE_CSV), settings.out()));
            }
        }
    }

    /** The record {@code compare.json}: the systems, the seeds used and the settings common to all. */
    private RunRecord record(Set<Long> usedSeeds) {
        List<Scenario> scenarios = new ArrayList<>();
        List<ControlSystem> systems = new ArrayList<>();
        for (CompareSettings.Entry e : settings.entries()) {
            if (e.system() instanceof SimulatedSystem.Robot r) {
                scenarios.add(r.scenario());
            } else if (e.system() instanceof SimulatedSystem.Control c) {
                systems.add(c.system());
            }
        }
        return RunRecords.compare(scenarios, systems, List.copyOf(usedSeeds), settings.transitions(),
                settings.gridCell(), settings.repeat() != null ? settings.repeat() : CompareSettings.DEFAULT_REPEAT,
                settings.refine() == null ? null : settings.refine().toString());
    }

    private static double seconds(long t0) {
        return (System.nanoTime() - t0) / 1e9;
    }

    /** The legend of a comparison's tables: the models' settings, and the control systems' note when any is measured. */
    static String legend(CompareSettings st) {
        String legend = ModelLegend.markdown(st.model().options(0.9), st.gridCell(), st.refine());
        return st.entries().stream().anyMatch(e -> e.system() instanceof SimulatedSystem.Control)
                ? legend + CompareSettings.SYSTEMS_LEGEND : legend;
    }
}
