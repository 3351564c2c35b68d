package io.github.qualmdp.eval;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * The paper's Table 1, measured: per scenario and model, the states, non-zero transitions,
 * learning and solving times, the solve-time ratio of the 50 cm grid to the model, the normalized
 * score as mean ± standard error over exploration seeds ("–" and NaN for a single seed), and the oracle's and a random walk's
 * returns. Sizes and times are the mean over seeds (solve time: the mean of per-seed medians).
 * Rendered as Markdown and as CSV.
 */
public final class ComparisonTable {
    /** The reference model of the time ratio. */
    public static final String BASELINE = "grid";

    /** One row of the table. */
    public record Row(String scenario, String model, double qStates, double states, double nonZeros,
                      double learnSeconds, double solveSeconds, double ratio, double scoreMean, double scoreSe,
                      double oracleJ, double randomJ, int seeds) {
    }

    private final List<Row> rows;

    private ComparisonTable(List<Row> rows) {
        this.rows = List.copyOf(rows);
    }

    public List<Row> rows() {
        return rows;
    }

    /** Aggregates the results of every scenario and seed, scenarios and models in first-seen order. */
    public static ComparisonTable of(List<ScenarioResult> results) {
        Map<String, List<ScenarioResult>> byScenario = new LinkedHashMap<>();
        for (ScenarioResult r : results) {
            byScenario.computeIfAbsent(r.scenario(), k -> new ArrayList<>()).add(r);
        }
        List<Row> rows = new ArrayList<>();
        for (Map.Entry<String, List<ScenarioResult>> e : byScenario.entrySet()) {
            List<ScenarioResult> rs = e.getValue();
            List<String> models = new ArrayList<>();
            rs.forEach(r -> r.models().forEach(m -> {
                if (!models.contains(m.model())) {
                    models.add(m.model());
                }
            }));
            double oracle = rs.stream().mapToDouble(r -> r.oracle().mean()).average().orElse(Double.NaN);
            double random = rs.stream().mapToDouble(r -> r.random().mean()).average().orElse(Double.NaN);
            double baseSolve = mean(rs, BASELINE, ModelScore::solveSeconds);
            for (String m : models) {
                double[] scores = rs.stream().map(r -> r.model(m)).filter(x -> x != null)
                        .mapToDouble(ModelScore::score).toArray();
                Returns sc = Returns.of(scores);
                double solve = mean(rs, m, ModelScore::solveSeconds);
                rows.add(new Row(e.getKey(), m, mean(rs, m, x -> x.qStates()), mean(rs, m, x -> x.states()),
                        mean(rs, m, x -> x.nonZeros()), mean(rs, m, ModelScore::learnSeconds), solve,
                        baseSolve / solve, sc.mean(), scores.length > 1 ? sc.standardError() : Double.NaN, oracle, random,
                        scores.length));
            }
        }
        return new ComparisonTable(rows);
    }

    private static double mean(List<ScenarioResult> rs, String model, java.util.function.ToDoubleFunction<ModelScore> f) {
        return rs.stream().map(r -> r.model(model)).filter(x -> x != null).mapToDouble(f).average().orElse(Double.NaN);
    }

    /** The table as GitHub Markdown. */
    public String markdown() {
        StringBuilder b = new StringBuilder();
        b.append("| scenario | model | q-states | states | non-zero transitions | learning (s) | solving (s) "
                + "| grid/model solve time | normalized score | oracle J | random J |\n");
        b.append("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
        for (Row r : rows) {
            b.append("| ").append(r.scenario()).append(" | ").append(r.model())
                    .append(" | ").append(num(r.qStates(), 0))
                    .append(" | ").append(num(r.states(), 0))
                    .append(" | ").append(num(r.nonZeros(), 0))
                    .append(" | ").append(num(r.learnSeconds(), 3))
                    .append(" | ").append(sci(r.solveSeconds()))
                    .append(" | ").append(num(r.ratio(), 1)).append("×")
                    .append(" | ").append(num(r.scoreMean(), 3)).append(" ± ").append(spread(r.scoreSe(), 3))
                    .append(" | ").append(num(r.oracleJ(), 3))
                    .append(" | ").append(num(r.randomJ(), 3)).append(" |\n");
        }
        return b.toString();
    }

    /** The table as CSV with a header line, full precision. */
    public String csv() {
        StringBuilder b = new StringBuilder("scenario,model,qStates,states,nonZeros,learnSeconds,solveSeconds,"
                + "gridOverModelSolve,scoreMean,scoreSe,oracleJ,randomJ,seeds\n");
        for (Row r : rows) {
            b.append(String.join(",", r.scenario(), r.model(), Double.toString(r.qStates()),
                    Double.toString(r.states()), Double.toString(r.nonZeros()), Double.toString(r.learnSeconds()),
                    Double.toString(r.solveSeconds()), Double.toString(r.ratio()), Double.toString(r.scoreMean()),
                    Double.toString(r.scoreSe()), Double.toString(r.oracleJ()), Double.toString(r.randomJ()),
                    Integer.toString(r.seeds()))).append('\n');
        }
        return b.toString();
    }

    static String num(double v, int decimals) {
        return Double.isNaN(v) ? "n/a" : String.format(Locale.ROOT, "%." + decimals + "f", v);
    }

    /** A spread (standard error): "–" when there is none (a single seed, NaN). */
    static String spread(double v, int decimals) {
        return Double.isNaN(v) ? "–" : num(v, decimals);
    }

    static String sci(double v) {
        return Double.isNaN(v) ? "n/a" : String.format(Locale.ROOT, "%.3g", v);
    }

    @Override
    public String toString() {
        return markdown();
    }
}
