package io.github.qualmdp.chart;

import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.RunLayout;

import java.awt.Color;
import java.awt.Font;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.text.DecimalFormat;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.ToDoubleFunction;

import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.CategoryAxis;
import org.jfree.chart.axis.LogAxis;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.axis.ValueAxis;
import org.jfree.chart.block.BlockBorder;
import org.jfree.chart.labels.StandardCategoryItemLabelGenerator;
import org.jfree.chart.plot.CategoryPlot;
import org.jfree.chart.renderer.category.BarRenderer;
import org.jfree.chart.renderer.category.StandardBarPainter;
import org.jfree.chart.renderer.category.StatisticalBarRenderer;
import org.jfree.chart.title.LegendTitle;
import org.jfree.chart.ui.RectangleEdge;
import org.jfree.data.category.DefaultCategoryDataset;
import org.jfree.data.statistics.DefaultStatisticalCategoryDataset;

/**
 * The paper's Table 1 as bar charts, from {@code table.csv}: states per scenario and model and
 * solve time per scenario and model (log scales), and the normalized score per scenario and
 * model (mean with a standard-error bar over exploration seeds).
 */
public final class ComparisonCharts {
    private static final Color[] SERIES = {new Color(0x1F, 0x5F, 0xA8), new Color(0xE0, 0x8A, 0x1E),
        new Color(0x3A, 0x9A, 0x4A), new Color(0x8E, 0x44, 0xAD)};

    private ComparisonCharts() {
    }

    /** One row of {@code table.csv}. */
    public record Row(String scenario, String model, double states, double solveSeconds, double scoreMean,
                      double scoreSe) {
    }

    /** The rows of a comparison table, in file order. */
    public record Table(List<Row> rows) {
        public Table {
            rows = List.copyOf(rows);
        }
    }

    /**
     * Reads {@code table.csv}: a header naming at least {@code scenario, model, states,
     * solveSeconds, scoreMean, scoreSe} (any order), then one row per scenario and model.
     *
     * @throws InvalidInputException naming the file and line of a bad row
     */
    public static Table read(Path csv) {
        List<String> lines;
        try {
            lines = Files.readAllLines(csv, StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw InvalidInputException.at(csv, "cannot read: " + e.getMessage());
        }
        if (lines.isEmpty()) {
            throw InvalidInputException.at(csv, "empty file, expected a header line");
        }
        List<String> head = Arrays.asList(lines.get(0).trim().split(","));
        String[] need = {"scenario", "model", "states", "solveSeconds", "scoreMean", "scoreSe"};
        int[] col = new int[need.length];
        for (int i = 0; i < need.length; i++) {
            col[i] = head.indexOf(need[i]);
            if (col[i] < 0) {
                throw InvalidInputException.at(csv, 1, "header lacks column '" + need[i] + "'");
            }
        }
        List<Row> rows = new ArrayList<>();
        for (int l = 1; l < lines.size(); l++) {
            String line = lines.get(l).trim();
            if (line.isEmpty()) {
                continue;
            }
            String[] f = line.split(",", -1);
            if (f.length < head.size()) {
                throw InvalidInputException.at(csv, l + 1, "has " + f.length + " fields, the header " + head.size());
            }
            try {
                rows.add(new Row(f[col[0]], f[col[1]], Double.parseDouble(f[col[2]]), Double.parseDouble(f[col[3]]),
                        Double.parseDouble(f[col[4]]), Double.parseDouble(f[col[5]])));
            } catch (NumberFormatException e) {
                throw InvalidInputException.at(csv, l + 1, "not a number: " + e.getMessage());
            }
        }
        return new Table(rows);
    }

    /** The charts by file name: {@code comparison-states.png}, {@code comparison-solve-time.png}, {@code comparison-score.png}. */
    public static Map<String, JFreeChart> charts(Table t) {
        Map<String, JFreeChart> m = new LinkedHashMap<>();
        m.put(RunLayout.COMPARISON_STATES_PNG, logBars(t, "States per scenario and model", "states (log scale)",
                Row::states, "#,##0"));
        m.put(RunLayout.COMPARISON_SOLVE_TIME_PNG, logBars(t, "Solve time per scenario and model",
                "solve time, ms (log scale)", r -> r.solveSeconds() * 1000, "#,##0.##"));
        m.put(RunLayout.COMPARISON_SCORE_PNG, score(t));
        return m;
    }

    private static JFreeChart logBars(Table t, String title, String axisLabel, ToDoubleFunction<Row> f,
                                       String fmt /* item labels */) {
        DefaultCategoryDataset d = new DefaultCategoryDataset();
        double min = Double.POSITIVE_INFINITY;
        double max = 0;
        for (Row r : t.rows()) {
            double v = f.applyAsDouble(r);
            if (v > 0 && Double.isFinite(v)) {
                d.addValue(v, r.model(), r.scenario());
                min = Math.min(min, v);
                max = Math.max(max, v);
            }
        }
        if (!(min <= max)) {
            min = 1;
            max = 10;
        }
        double lo = Math.pow(10, Math.floor(Math.log10(min)));
        double hi = Math.pow(10, Math.ceil(Math.log10(max * 1.5)));
        LogAxis axis = new LogAxis(axisLabel);
        axis.setRange(lo, hi);
        axis.setTickUnit(new org.jfree.chart.axis.NumberTickUnit(1));
        axis.setMinorTickCount(9);
        axis.setMinorTickMarksVisible(true);
        axis.setTickLabelFont(new Font(Font.SANS_SERIF, Font.PLAIN, 12));
        axis.setNumberFormatOverride(new DecimalFormat("#,##0.######"));
        axis.setLabelFont(new Font(Font.SANS_SERIF, Font.PLAIN, 13));
        BarRenderer br = new BarRenderer();
        br.setBase(lo);
        br.setIncludeBaseInRange(false);
        br.setDefaultItemLabelGenerator(new StandardCategoryItemLabelGenerator("{2}", new DecimalFormat(fmt)));
        br.setDefaultItemLabelsVisible(true);
        br.setDefaultItemLabelFont(new Font(Font.SANS_SERIF, Font.PLAIN, 10));
        return categoryChart(title, d, axis, br);
    }

    private static JFreeChart score(Table t) {
        DefaultStatisticalCategoryDataset d = new DefaultStatisticalCategoryDataset();
        double lo = 0;
        for (Row r : t.rows()) {
            d.add(r.scoreMean(), Double.isFinite(r.scoreSe()) ? r.scoreSe() : 0, r.model(), r.scenario());
            lo = Math.min(lo, r.scoreMean() - (Double.isFinite(r.scoreSe()) ? r.scoreSe() : 0));
        }
        NumberAxis axis = new NumberAxis("normalized score (oracle = 1, random = 0)");
        axis.setRange(lo < 0 ? lo - 0.05 : 0, 1.1);
        axis.setLabelFont(new Font(Font.SANS_SERIF, Font.PLAIN, 13));
        StatisticalBarRenderer br = new StatisticalBarRenderer();
        br.setErrorIndicatorPaint(Color.BLACK);
        br.setDefaultItemLabelGenerator(new StandardCategoryItemLabelGenerator("{2}", new DecimalFormat("0.00")));
        br.setDefaultItemLabelsVisible(true);
        br.setDefaultItemLabelFont(new Font(Font.SANS_SERIF, Font.PLAIN, 10));
        JFreeChart c = categoryChart("Normalized score per scenario and model", d, axis, br);
        c.addSubtitle(AreaCharts.subtitle("(J - J_random) / (J_oracle - J_random); bars: mean over seeds, "
                + "whiskers: one standard error"));
        return c;
    }

    private static JFreeChart categoryChart(String title, org.jfree.data.category.CategoryDataset d, ValueAxis axis,
                                            BarRenderer br) {
        br.setBarPainter(new StandardBarPainter());
        br.setShadowVisible(false);
        br.setItemMargin(0.05);
        for (int i = 0; i < SERIES.length; i++) {
            br.setSeriesPaint(i, SERIES[i]);
        }
        CategoryAxis cat = new CategoryAxis("scenario");
        cat.setLabelFont(new Font(Font.SANS_SERIF, Font.PLAIN, 13));
        cat.setTickLabelFont(new Font(Font.SANS_SERIF, Font.PLAIN, 13));
        // scenario names like walls-with-gaps do not fit under seven groups of bars: slant them
        cat.setCategoryLabelPositions(org.jfree.chart.axis.CategoryLabelPositions.UP_45);
        cat.setMaximumCategoryLabelWidthRatio(3f);
        CategoryPlot p = new CategoryPlot(d, cat, axis, br);
        p.setBackgroundPaint(Color.WHITE);
        p.setRangeGridlinePaint(new Color(0xC8, 0xC8, 0xC8));
        p.setOutlineVisible(false);
        JFreeChart c = new JFreeChart(title, AreaCharts.TITLE, p, true);
        c.setBackgroundPaint(Color.WHITE);
        LegendTitle l = c.getLegend();
        l.setPosition(RectangleEdge.BOTTOM);
        l.setFrame(BlockBorder.NONE);
        return c;
    }
}
