package io.github.qualmdp.chart;

import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.learn.ModelView;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Supplier;

import javax.imageio.ImageIO;

import org.jfree.chart.JFreeChart;

/**
 * Entry points that write the figures as PNG files (headless, atomically). A run folder gets
 * {@code area.png} (fig. 4), {@code reward-tree.png} (fig. 5), {@code partition.png} (fig. 6
 * left), {@code policy.png} (fig. 6 right, the qualitative policy), {@code policy-grid.png},
 * {@code policy-oracle.png}, {@code values.png} (qualitative), {@code values-grid.png},
 * {@code values-oracle.png} (one colour scale for all three), {@code partition-grid.png}; and,
 * when the folder holds {@code refined-model.json}, {@code partition-refined.png},
 * {@code policy-refined.png} and {@code values-refined.png}. A comparison folder gets
 * {@code comparison-states.png}, {@code comparison-solve-time.png} and
 * {@code comparison-score.png} from {@code table.csv}.
 */
public final class Figures {
    /** Height (and nominal width) of a figure in pixels. */
    public static final int SIZE = 800;

    private Figures() {
    }

    /** The figures of a run, by file name, in a fixed order (for the viewer's tabs and the files). */
    public static Map<String, Supplier<Rendered>> runFigures(RunData run) {
        Map<String, Supplier<Rendered>> f = new LinkedHashMap<>();
        String name = run.scenario().name();
        double aspect = AreaCharts.aspect(run.scenario());
        double[] range = AreaCharts.valueRange(run);
        f.put("area.png", () -> Rendered.of(AreaCharts.area(run), SIZE, SIZE, aspect));
        f.put("reward-tree.png", () -> new Rendered(RewardTreeFigure.render(run.qualitative(), run.scenario(),
                "Reward tree (Q-tree): " + name, SIZE, SIZE), null, null));
        f.put("partition.png", () -> Rendered.of(AreaCharts.partition(run, run.qualitative(),
                "Q-state partition: " + name), SIZE, SIZE, aspect));
        f.put("policy.png", () -> Rendered.of(AreaCharts.policy(run, run.qualitative(),
                "Qualitative MDP policy: " + name), SIZE, SIZE, aspect));
        if (run.grid() != null) {
            f.put("policy-grid.png", () -> Rendered.of(AreaCharts.policy(run, run.grid(),
                    "Grid MDP policy: " + name), SIZE, SIZE, aspect));
        }
        if (run.oracle() != null) {
            f.put("policy-oracle.png", () -> Rendered.of(AreaCharts.oraclePolicy(run, AreaCharts.ORACLE_SPACING),
                    SIZE, SIZE, aspect));
        }
        f.put("values.png", () -> Rendered.of(AreaCharts.values(run, run.qualitative(), range[0], range[1],
                "Qualitative MDP value function: " + name), SIZE, SIZE, aspect));
        if (run.grid() != null) {
            f.put("values-grid.png", () -> Rendered.of(AreaCharts.values(run, run.grid(), range[0], range[1],
                    "Grid MDP value function: " + name), SIZE, SIZE, aspect));
        }
        if (run.oracle() != null) {
            f.put("values-oracle.png", () -> Rendered.of(AreaCharts.oracleValues(run, range[0], range[1]),
                    SIZE, SIZE, aspect));
        }
        if (run.grid() != null) {
            f.put("partition-grid.png", () -> Rendered.of(AreaCharts.partition(run, run.grid(),
                    "Grid partition: " + name), SIZE, SIZE, aspect));
        }
        ModelView r = run.refined();
        if (r != null) {
            f.put("partition-refined.png", () -> Rendered.of(AreaCharts.partition(run, r,
                    "Refined q-state partition: " + name), SIZE, SIZE, aspect));
            f.put("policy-refined.png", () -> Rendered.of(AreaCharts.policy(run, r,
                    "Refined qualitative MDP policy: " + name), SIZE, SIZE, aspect));
            f.put("values-refined.png", () -> Rendered.of(AreaCharts.values(run, r, range[0], range[1],
                    "Refined qualitative MDP value function: " + name), SIZE, SIZE, aspect));
        }
        return f;
    }

    /**
     * Writes the figures of the run folder {@code runDir} into it (replacing earlier ones).
     *
     * @return the files written, in order
     * @throws io.github.qualmdp.files.InvalidInputException when the folder holds no readable run
     */
    public static List<Path> writeRunFigures(Path runDir) {
        RunData run = RunData.load(runDir);
        List<Path> out = new ArrayList<>();
        for (Map.Entry<String, Supplier<Rendered>> e : runFigures(run).entrySet()) {
            Path p = runDir.resolve(e.getKey());
            writePng(e.getValue().get().image(), p);
            out.add(p);
        }
        return out;
    }

    /**
     * Writes the comparison charts of {@code tableCsv} (the CSV of
     * {@link io.github.qualmdp.eval.ComparisonTable}) into {@code dir}.
     *
     * @return the files written, in order
     * @throws io.github.qualmdp.files.InvalidInputException when the table cannot be read
     */
    public static List<Path> writeComparisonFigures(Path tableCsv, Path dir) {
        ComparisonCharts.Table t = ComparisonCharts.read(tableCsv);
        List<Path> out = new ArrayList<>();
        for (Map.Entry<String, JFreeChart> e : ComparisonCharts.charts(t).entrySet()) {
            Path p = dir.resolve(e.getKey());
            writePng(Rendered.of(e.getValue(), SIZE, 600, Double.NaN).image(), p);
            out.add(p);
        }
        return out;
    }

    /** Writes {@code image} as PNG to {@code file} atomically, replacing it. */
    public static void writePng(BufferedImage image, Path file) {
        OutputFiles.write(file, true, out -> {
            if (!ImageIO.write(image, "png", out)) {
                throw new IOException("no PNG writer");
            }
        });
    }
}
