package io.github.qualmdp.eval;

import io.github.qualmdp.data.LogFormat;
import io.github.qualmdp.files.RunRecord;
import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.learn.Provenances;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.ScenarioWriter;
import io.github.qualmdp.sim.DynamicSystem;
import io.github.qualmdp.files.Hashes;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The {@link RunRecord} of each command, built in one place: {@code run} and {@code learn} share
 * their model rows, settings and versions; {@code run} adds the scores.
 */
public final class RunRecords {
    private RunRecords() {
    }

    /** The record input of a scenario: its name and the digest of its canonical text. */
    public static RunRecord.Input scenario(Scenario s) {
        return new RunRecord.Input("scenario", s.name(), ScenarioWriter.digest(s), null);
    }

    /** The record input of a simulated system other than a scenario's: its name and the digest of its constants. */
    public static RunRecord.Input system(DynamicSystem s) {
        return new RunRecord.Input("system", s.name(), Hashes.sha256(s.toString()), null);
    }

    /** The record input of a data file (a log or the written exploration). */
    public static RunRecord.Input data(String name, String sha256, int rows) {
        return new RunRecord.Input("data", name, sha256, rows);
    }

    /** The record of {@code run}: scenario and exploration, settings, scores of every model, timings. */
    public static RunRecord run(Experiment.Outcome o, Experiment.Settings st, String explorationSha256) {
        return run(o, st, explorationSha256, o.timingsMillis());
    }

    /** As {@link #run(Experiment.Outcome, Experiment.Settings, String)} with the run's timings of every stage. */
    public static RunRecord run(Experiment.Outcome o, Experiment.Settings st, String explorationSha256,
                                Map<String, Long> timingsMillis) {
        RunRecord.Settings settings = new RunRecord.Settings(st.transitions(), st.episodeLength(), null,
                o.scenario().discount(), st.gridCell(), st.oracle().toString(), st.evaluation().toString(),
                st.solveRepeats(), st.refine() == null ? null : st.refine().toString(),
                Provenances.options(o.qualitative().options()), null);
        return run(o, settings, st.seed(), explorationSha256, timingsMillis);
    }

    /**
     * The record of {@code run} on a control system: as for a scenario, with the grid's cells per
     * variable and the oracle's grid in words, as their settings record them.
     */
    public static RunRecord run(Experiment.SystemOutcome o, Experiment.SystemSettings st, String explorationSha256,
                                Map<String, Long> timingsMillis) {
        RunRecord.Settings settings = new RunRecord.Settings(st.transitions(), st.episodeLength(), null,
                o.discount(), null, "cells=" + java.util.Arrays.toString(st.oracleCells()) + " " + st.oracle(),
                st.evaluation().toString(), st.solveRepeats(), st.refine() == null ? null : st.refine().toString(),
                Provenances.options(o.qualitative().options()), null);
        return run(o, settings, st.seed(), explorationSha256, timingsMillis);
    }

    private static RunRecord run(Measurement o, RunRecord.Settings settings, long seed, String explorationSha256,
                                 Map<String, Long> timingsMillis) {
        List<LearnedModel> models = new ArrayList<>(List.of(o.qualitative(), o.grid()));
        if (o.refined() != null) {
            models.add(o.refined());
        }
        ScenarioResult r = o.result();
        Map<String, RunRecord.ModelResult> rows = new LinkedHashMap<>();
        for (int i = 0; i < models.size(); i++) {
            ModelScore m = r.models().get(i);
            rows.put(m.model(), new RunRecord.ModelResult(m.qStates(), m.states(), m.nonZeros(),
                    models.get(i).solution().iterations(), m.learnSeconds(), m.solveSeconds(), m.returns().mean(),
                    m.score()));
        }
        return RunRecord.of("run", List.of(o.input(), data("exploration.arff", explorationSha256,
                o.data().size())), seed, settings, Provenances.versions(), timingsMillis,
                new RunRecord.Results(r.oracle().mean(), r.random().mean(), rows));
    }

    /**
     * The record of {@code learn}: the log and how it was read ({@code format}), settings (the
     * rewards belonging to the states at {@code rewardOf}, the refinement's options {@code refine},
     * null for none), the models' sizes and times (no scores: no simulator), timings.
     */
    public static RunRecord learn(String log, String logSha256, int rows, LogFormat format, Long seed, double discount,
                                  Double gridCell, LearnOptions options, io.github.qualmdp.learn.RewardTime rewardOf,
                                  io.github.qualmdp.refine.RefineOptions refine, List<LearnedModel> models) {
        Map<String, RunRecord.ModelResult> out = new LinkedHashMap<>();
        Map<String, Long> timings = new LinkedHashMap<>();
        for (LearnedModel m : models) {
            String label = m.kind().label();
            out.put(label, new RunRecord.ModelResult(m.qStates(), m.states(), m.nonZeros(),
                    m.solution().iterations(), m.learnNanos() / 1e9, m.solveNanos() / 1e9, null, null));
            String cap = Character.toUpperCase(label.charAt(0)) + label.substring(1);
            timings.put("learn" + cap, m.learnNanos() / 1_000_000);
            timings.put("solve" + cap, m.solveNanos() / 1_000_000);
        }
        RunRecord.Settings settings = new RunRecord.Settings(null, null, null, discount, gridCell, null, null, null,
                refine == null ? null : refine.toString(), Provenances.options(options, rewardOf), format.toString());
        return RunRecord.of("learn", List.of(data(log, logSha256, rows)), seed, settings, Provenances.versions(),
                timings, new RunRecord.Results(null, null, out));
    }

    /** The record of {@code abstract}: the log it read, and how ({@code format}). */
    public static RunRecord abstraction(String log, String logSha256, int rows, LogFormat format) {
        RunRecord.Settings settings = new RunRecord.Settings(null, null, null, null, null, null, null, null, null,
                null, format.toString());
        return RunRecord.of("abstract", List.of(data(log, logSha256, rows)), null, settings, Provenances.versions(),
                null, null);
    }

    /** The record of {@code compare}: the scenarios and seeds, and the settings common to all. */
    public static RunRecord compare(List<Scenario> scenarios, List<Long> seeds, Integer transitions, double gridCell,
                                    int solveRepeats, String refine) {
        return compare(scenarios, List.of(), seeds, transitions, gridCell, solveRepeats, refine);
    }

    /** {@link #compare(List, List, Integer, double, int, String)} with the simulated systems measured beside the scenarios. */
    public static RunRecord compare(List<Scenario> scenarios, List<? extends DynamicSystem> systems, List<Long> seeds,
                                    Integer transitions, double gridCell, int solveRepeats, String refine) {
        RunRecord.Settings settings = new RunRecord.Settings(transitions, null, List.copyOf(seeds), null, gridCell,
                null, null, solveRepeats, refine, null, null);
        List<RunRecord.Input> inputs = new java.util.ArrayList<>(scenarios.stream().map(RunRecords::scenario).toList());
        systems.forEach(s -> inputs.add(system(s)));
        return RunRecord.of("compare", inputs, null, settings, Provenances.versions(), null, null);
    }
}
