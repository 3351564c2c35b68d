package io.github.qualmdp.eval;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * A comparison over a set of worlds (a range of generated ones), one row per model: the normalized
 * score's mean with its standard error across worlds, median and minimum; the per-world difference
 * to the {@link ComparisonTable#BASELINE grid}'s score (mean ± standard error) and the share of
 * worlds where the model scores more than {@value #BELOW} below the grid; the mean factored states
 * and their ratio to the grid's mean; the median over worlds of the grid/model solve-time ratio.
 * A world explored with several seeds counts once, with its means over seeds; the grid's own row
 * leaves the comparisons to the grid empty (NaN).
 */
public record WorldSummary(String label, int worlds, List<Row> rows) {
    /** How far below the grid a world's score must be to count as "below the grid". */
    public static final double BELOW = 0.05;

    /** One model over the worlds; NaN where a value does not apply or no world has it. */
    public record Row(String model, int worlds, double scoreMean, double scoreSe, double scoreMedian, double scoreMin,
                      double gridDiffMean, double gridDiffSe, double belowGridShare, double states,
                      double statesOverGrid, double solveRatioMedian) {
    }

    public WorldSummary {
        rows = List.copyOf(rows);
    }

    /** Summarizes {@code results} (every seed of every world of the set) under {@code label}. */
    public static WorldSummary of(String label, List<ScenarioResult> results) {
        Map<String, List<ScenarioResult>> byWorld = new LinkedHashMap<>();
        for (ScenarioResult r : results) {
            byWorld.computeIfAbsent(r.scenario(), k -> new ArrayList<>()).add(r);
        }
        List<String> models = new ArrayList<>();
        results.forEach(r -> r.models().forEach(m -> {
            if (!models.contains(m.model())) {
                models.add(m.model());
            }
        }));
        String grid = ComparisonTable.BASELINE;
        List<Row> rows = new ArrayList<>();
        for (String m : models) {
            List<Double> score = new ArrayList<>();
            List<Double> diff = new ArrayList<>();
            List<Double> ratio = new ArrayList<>();
            List<Double> states = new ArrayList<>();
            List<Double> gridStates = new ArrayList<>();
            int below = 0;
            for (List<ScenarioResult> rs : byWorld.values()) {
                double s = mean(rs, m, x -> x.score());
                if (Double.isNaN(s)) {
                    continue;
                }
                score.add(s);
                states.add(mean(rs, m, x -> x.states()));
                double g = mean(rs, grid, x -> x.score());
                if (!m.equals(grid) && !Double.isNaN(g)) {
                    diff.add(s - g);
                    below += s < g - BELOW ? 1 : 0;
                    ratio.add(mean(rs, grid, ModelScore::solveSeconds) / mean(rs, m, ModelScore::solveSeconds));
                    gridStates.add(mean(rs, grid, x -> x.states()));
                }
            }
            double[] sc = meanSe(unbox(score));
            double[] df = meanSe(unbox(diff));
            double meanStates = mean(unbox(states));
            double gridMean = m.equals(grid) ? Double.NaN : mean(unbox(gridStates));
            rows.add(new Row(m, score.size(), sc[0], sc[1], median(unbox(score)),
                    Arrays.stream(unbox(score)).min().orElse(Double.NaN), df[0], df[1],
                    diff.isEmpty() ? Double.NaN : (double) below / diff.size(), meanStates,
                    meanStates / gridMean, median(unbox(ratio))));
        }
        return new WorldSummary(label, byWorld.size(), rows);
    }

    private static double mean(List<ScenarioResult> rs, String model, java.util.function.ToDoubleFunction<ModelScore> f) {
        return rs.stream().map(r -> r.model(model)).filter(x -> x != null).mapToDouble(f).average()
                .orElse(Double.NaN);
    }

    private static double[] unbox(List<Double> v) {
        return v.stream().mapToDouble(Double::doubleValue).toArray();
    }

    /** The mean and its standard error (0 for one value); NaN for none. */
    private static double[] meanSe(double[] v) {
        if (v.length == 0) {
            return new double[] {Double.NaN, Double.NaN};
        }
        Returns r = Returns.of(v);
        return new double[] {r.mean(), r.standardError()};
    }

    private static double mean(double[] v) {
        return Arrays.stream(v).average().orElse(Double.NaN);
    }

    /** The median (mean of the two middle values for an even count); NaN for none. */
    static double median(double[] v) {
        if (v.length == 0) {
            return Double.NaN;
        }
        double[] s = v.clone();
        Arrays.sort(s);
        int h = s.length / 2;
        return s.length % 2 == 1 ? s[h] : (s[h - 1] + s[h]) / 2;
    }

    /** The summary as a Markdown heading and table. */
    public String markdown() {
        StringBuilder b = new StringBuilder();
        b.append("### ").append(label).append(" (").append(worlds).append(worlds == 1 ? " world" : " worlds")
                .append(")\n\n");
        b.append("| model | normalized score (mean ± se) | median | min | model − grid (mean ± se) "
                + "| worlds < grid − " + ComparisonTable.num(BELOW, 2) + " | factored states | states / grid "
                + "| grid/model solve time (median) |\n");
        b.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
        for (Row r : rows) {
            b.append("| ").append(r.model())
                    .append(" | ").append(ComparisonTable.num(r.scoreMean(), 3)).append(" ± ")
                    .append(r.worlds() > 1 ? ComparisonTable.num(r.scoreSe(), 3) : "–")
                    .append(" | ").append(ComparisonTable.num(r.scoreMedian(), 3))
                    .append(" | ").append(ComparisonTable.num(r.scoreMin(), 3))
                    .append(" | ").append(Double.isNaN(r.gridDiffMean()) ? "–"
                            : signed(r.gridDiffMean()) + " ± " + ComparisonTable.num(r.gridDiffSe(), 3))
                    .append(" | ").append(Double.isNaN(r.belowGridShare()) ? "–"
                            : ComparisonTable.num(100 * r.belowGridShare(), 1) + "%")
                    .append(" | ").append(ComparisonTable.num(r.states(), 0))
                    .append(" | ").append(Double.isNaN(r.statesOverGrid()) ? "–" : ComparisonTable.num(r.statesOverGrid(), 3))
                    .append(" | ").append(Double.isNaN(r.solveRatioMedian()) ? "–"
                            : ComparisonTable.num(r.solveRatioMedian(), 1) + "×")
                    .append(" |\n");
        }
        return b.toString();
    }

    private static String signed(double v) {
        String t = ComparisonTable.num(v, 3);
        return v >= 0 ? "+" + t : t.replace('-', '−');
    }

    /** The header of {@link #csvRows()}. */
    public static String csvHeader() {
        return "set,worlds,model,scoreMean,scoreSe,scoreMedian,scoreMin,gridDiffMean,gridDiffSe,belowGridShare,"
                + "states,statesOverGrid,solveRatioMedian\n";
    }

    /** The rows as CSV lines (full precision), without the header. */
    public String csvRows() {
        StringBuilder b = new StringBuilder();
        for (Row r : rows) {
            String set = label.contains(",") || label.contains("\"") ? "\"" + label.replace("\"", "\"\"") + "\"" : label;
            b.append(String.join(",", set, Integer.toString(r.worlds()), r.model(), d(r.scoreMean()),
                    d(r.scoreSe()), d(r.scoreMedian()), d(r.scoreMin()), d(r.gridDiffMean()), d(r.gridDiffSe()),
                    d(r.belowGridShare()), d(r.states()), d(r.statesOverGrid()), d(r.solveRatioMedian())))
                    .append('\n');
        }
        return b.toString();
    }

    private static String d(double v) {
        return Double.toString(v);
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "%s: %d worlds, %d models", label, worlds, rows.size());
    }
}
