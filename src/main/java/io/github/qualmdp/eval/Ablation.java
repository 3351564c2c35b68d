package io.github.qualmdp.eval;

import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.refine.Criterion;
import io.github.qualmdp.refine.RefineOptions;
import io.github.qualmdp.refine.Refinement;
import io.github.qualmdp.refine.Refiner;

import java.util.ArrayList;
import java.util.EnumSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * The ablation of the refinement on one run: the unrefined qualitative model, each criterion
 * alone, and the default combination, each refined from the same base model and data with the
 * same stopping rule and scored with the run's evaluation (same starts and random streams).
 */
public final class Ablation {
    private Ablation() {
    }

    /** One variant measured: q-states, factored states, normalized score, splits, refinement time (s). */
    public record Row(String variant, int qStates, int states, double score, int splits, double refineSeconds) {
    }

    /** The variants: each criterion alone, then the default set. */
    public static List<Set<Criterion>> variants() {
        List<Set<Criterion>> v = new ArrayList<>();
        for (Criterion c : Criterion.values()) {
            v.add(Set.copyOf(EnumSet.of(c)));
        }
        v.add(RefineOptions.DEFAULT_CRITERIA);
        return v;
    }

    /** Measures every variant on {@code o} (refinement settings from {@code base}, criteria replaced). */
    public static List<Row> run(Experiment.Outcome o, Experiment.Settings st, RefineOptions base) {
        ScenarioResult r = o.result();
        Evaluator ev = new Evaluator(o.world(), o.scenario().discount(), st.evaluation());
        List<Row> rows = new ArrayList<>();
        ModelScore q = r.model(o.qualitative().kind().label());
        rows.add(new Row("unrefined", q.qStates(), q.states(), q.score(), 0, 0));
        for (Set<Criterion> c : variants()) {
            Refinement rf = Refiner.refine(o.qualitative(), o.data(), base.withCriteria(c), o.grid().options());
            LearnedModel m = rf.model();
            double score = Returns.normalizedScore(ev.evaluate(m::act).mean(), r.random().mean(), r.oracle().mean());
            rows.add(new Row(RefineOptions.label(c), m.qStates(), m.states(), score, rf.splits().size(),
                    rf.nanos() / 1e9));
        }
        return rows;
    }

    /** One run's ablation as a Markdown table. */
    public static String markdown(List<Row> rows) {
        StringBuilder b = new StringBuilder("| variant | q-states | factored states | splits | refinement (s) "
                + "| normalized score |\n|---|---:|---:|---:|---:|---:|\n");
        for (Row x : rows) {
            b.append("| ").append(x.variant()).append(" | ").append(x.qStates()).append(" | ").append(x.states())
                    .append(" | ").append(x.splits()).append(" | ").append(ComparisonTable.num(x.refineSeconds(), 2))
                    .append(" | ").append(ComparisonTable.num(x.score(), 3)).append(" |\n");
        }
        return b.toString();
    }

    /**
     * The mean over seeds of every scenario's ablation ({@code byScenario}: scenario name to one
     * row list per seed) as a Markdown table: score and states per variant, and their means over
     * the scenarios.
     */
    public static String summary(Map<String, List<List<Row>>> byScenario) {
        List<String> variants = new ArrayList<>();
        byScenario.values().forEach(l -> l.forEach(rs -> rs.forEach(x -> {
            if (!variants.contains(x.variant())) {
                variants.add(x.variant());
            }
        })));
        StringBuilder b = new StringBuilder("| scenario |");
        for (String v : variants) {
            b.append(' ').append(v).append(" score | ").append(v).append(" states |");
        }
        b.append("\n|---|");
        b.append("---:|---:|".repeat(variants.size()));
        b.append('\n');
        Map<String, double[]> overall = new LinkedHashMap<>();
        for (Map.Entry<String, List<List<Row>>> e : byScenario.entrySet()) {
            b.append("| ").append(e.getKey()).append(" |");
            for (String v : variants) {
                double s = 0;
                double n = 0;
                int k = 0;
                for (List<Row> rs : e.getValue()) {
                    for (Row x : rs) {
                        if (x.variant().equals(v)) {
                            s += x.score();
                            n += x.states();
                            k++;
                        }
                    }
                }
                double[] acc = overall.computeIfAbsent(v, z -> new double[3]);
                acc[0] += s / k;
                acc[1] += n / k;
                acc[2]++;
                b.append(' ').append(ComparisonTable.num(s / k, 3)).append(" | ")
                        .append(ComparisonTable.num(n / k, 0)).append(" |");
            }
            b.append('\n');
        }
        b.append("| **mean** |");
        for (String v : variants) {
            double[] acc = overall.get(v);
            b.append(' ').append(ComparisonTable.num(acc[0] / acc[2], 3)).append(" | ")
                    .append(ComparisonTable.num(acc[1] / acc[2], 0)).append(" |");
        }
        return b.append('\n').toString();
    }
}
