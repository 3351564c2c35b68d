package io.github.qualmdp.chart;

import io.github.qualmdp.eval.LossMap;
import io.github.qualmdp.eval.ModelScenario;
import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.files.RunLayout;
import io.github.qualmdp.learn.ModelView;
import io.github.qualmdp.scenario.Area;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.function.Supplier;


import org.jfree.chart.JFreeChart;

/**
 * Entry points that write the figures as PNG files (headless, atomically). A run folder gets
 * {@code area.png} (fig. 4), {@code reward-tree.png} (fig. 5), {@code partition.png} (fig. 6
 * left), {@code policy.png} (fig. 6 right, the qualitative policy), {@code policy-grid.png},
 * {@code policy-oracle.png}, {@code values.png} (qualitative), {@code values-grid.png},
 * {@code values-oracle.png} (one colour scale for all three), {@code partition-grid.png}; and,
 * when the folder holds {@code refined-model.json}, {@code partition-refined.png},
 * {@code policy-refined.png} and {@code values-refined.png}; with an oracle, {@code loss.png},
 * {@code loss-grid.png} and {@code loss-refined.png} (where each model's policy loses return
 * against the oracle, one colour scale). A comparison folder gets
 * {@code comparison-states.png}, {@code comparison-solve-time.png} and
 * {@code comparison-score.png} from {@code table.csv}.
 */
public final class Figures {
    /** Height (and nominal width) of a figure in pixels. */
    public static final int SIZE = 800;

    private Figures() {
    }

    /**
     * The figures of a run, in a fixed order (the viewer's tabs, the files): the area with a
     * scenario, the reward tree, the models' partitions, policies and values (and the oracle's with
     * one), the data's coverage with diagnostics; without a plane (fewer than two numeric state
     * variables) only the reward tree.
     */
    public static List<Figure> runFigures(RunData run) {
        List<Figure> f = new ArrayList<>();
        for (Supplier<Figure> m : makers(run)) {
            f.add(m.get());
        }
        return f;
    }

    /**
     * The files of {@link #runFigures}, without drawing them (the loss figures run the policies in
     * the simulator): what {@code qualmdp figures} tells the folder's record it will write.
     */
    public static List<String> runFigureFiles(RunData run) {
        if (run.plane() == null) {
            return List.of(RunLayout.REWARD_TREE_PNG);
        }
        return RunLayout.runFigures(run.scenario() != null, run.grid() != null, run.oracle() != null,
                run.refined() != null, run.diagnostics() != null && run.diagnostics().coverage() != null);
    }

    /** One maker per figure of {@link #runFigures}, in its order; each builds its figure alone (thread-safe). */
    static List<Supplier<Figure>> makers(RunData run) {
        List<Supplier<Figure>> f = new ArrayList<>();
        String name = run.name();
        ModelView q = run.qualitative();
        ModelView g = run.grid();
        ModelView r = run.refined();
        double[] rewards = AreaGeometry.rewardRange(run);
        if (run.plane() == null) {
            f.add(() -> new Figure(RunLayout.REWARD_TREE_PNG, "Reward tree", null, RewardTreeFigure.render(q, rewards,
                    "Reward tree (Q-tree): " + name, SIZE, SIZE), Double.NaN, null));
            return f;
        }
        double aspect = AreaGeometry.aspect(run);
        double[] range = AreaGeometry.valueRange(run);
        if (run.scenario() != null) {
            f.add(() -> new Figure(RunLayout.AREA_PNG, "Area", AreaCharts.area(run), null, aspect, q));
        }
        f.add(() -> new Figure(RunLayout.REWARD_TREE_PNG, "Reward tree", null, RewardTreeFigure.render(q, rewards,
                "Reward tree (Q-tree): " + name, SIZE, SIZE), Double.NaN, null));
        f.add(() -> new Figure(RunLayout.PARTITION_PNG, "Partition", AreaCharts.partition(run, q,
                "Q-state partition: " + name), null, aspect, q));
        f.add(() -> new Figure(RunLayout.POLICY_PNG, "Policy", AreaCharts.policy(run, q,
                "Qualitative MDP policy: " + name), null, aspect, q));
        if (g != null) {
            f.add(() -> new Figure(RunLayout.POLICY_GRID_PNG, "Grid policy", AreaCharts.policy(run, g,
                    "Grid MDP policy: " + name), null, aspect, g));
        }
        if (run.oracle() != null) {
            f.add(() -> new Figure(RunLayout.POLICY_ORACLE_PNG, "Oracle policy",
                    AreaCharts.oraclePolicy(run, AreaCharts.ORACLE_SPACING), null, aspect, q));
        }
        f.add(() -> new Figure(RunLayout.VALUES_PNG, "Values", AreaCharts.values(run, q, range[0], range[1],
                "Qualitative MDP value function: " + name), null, aspect, q));
        if (g != null) {
            f.add(() -> new Figure(RunLayout.VALUES_GRID_PNG, "Grid values", AreaCharts.values(run, g, range[0],
                    range[1], "Grid MDP value function: " + name), null, aspect, g));
        }
        if (run.oracle() != null) {
            f.add(() -> new Figure(RunLayout.VALUES_ORACLE_PNG, "Oracle values", AreaCharts.oracleValues(run,
                    range[0], range[1]), null, aspect, q));
        }
        if (g != null) {
            f.add(() -> new Figure(RunLayout.PARTITION_GRID_PNG, "Grid partition", AreaCharts.partition(run, g,
                    "Grid partition: " + name), null, aspect, g));
        }
        if (run.diagnostics() != null && run.diagnostics().coverage() != null) {
            f.add(() -> new Figure(RunLayout.COVERAGE_PNG, "Coverage", AreaCharts.coverage(run), null, aspect, q));
        }
        if (r != null) {
            f.add(() -> new Figure(RunLayout.PARTITION_REFINED_PNG, "Refined partition", AreaCharts.partition(run, r,
                    "Refined q-state partition: " + name), null, aspect, r));
            f.add(() -> new Figure(RunLayout.POLICY_REFINED_PNG, "Refined policy", AreaCharts.policy(run, r,
                    "Refined qualitative MDP policy: " + name), null, aspect, r));
            f.add(() -> new Figure(RunLayout.VALUES_REFINED_PNG, "Refined values", AreaCharts.values(run, r, range[0],
                    range[1], "Refined qualitative MDP value function: " + name), null, aspect, r));
        }
        if (run.oracle() != null && run.world() != null) {
            LossMaps losses = new LossMaps(run);
            f.add(() -> new Figure(RunLayout.LOSS_PNG, "Loss", AreaCharts.loss(run, q, losses.of(0), losses.max(),
                    "Qualitative MDP policy's loss against the oracle: " + name), null, aspect, q));
            if (g != null) {
                f.add(() -> new Figure(RunLayout.LOSS_GRID_PNG, "Grid loss", AreaCharts.loss(run, g, losses.of(1),
                        losses.max(), "Grid MDP policy's loss against the oracle: " + name), null, aspect, g));
            }
            if (r != null) {
                f.add(() -> new Figure(RunLayout.LOSS_REFINED_PNG, "Refined loss", AreaCharts.loss(run, r,
                        losses.of(2), losses.max(), "Refined qualitative MDP policy's loss against the oracle: " + name),
                        null, aspect, r));
            }
        }
        return f;
    }

    /**
     * The loss maps of a run's models (qualitative, grid, refined; null for a model the run lacks),
     * computed together on first use so that their figures share one colour scale.
     */
    private static final class LossMaps {
        /** Cells along the area's longer side: a bundled area's 50 cm grid cells. */
        static final int CELLS = 20;
        /** Episodes from each cell: a cell's mean has a quarter of an episode's spread as its standard error. */
        static final int PER_CELL = 16;
        /** The seed of the starts and move streams (the evaluation's default). */
        static final long SEED = 12345L;

        private final RunData run;
        private LossMap[] maps;
        private double max;

        LossMaps(RunData run) {
            this.run = run;
        }

        synchronized LossMap of(int model) {
            compute();
            return maps[model];
        }

        synchronized double max() {
            compute();
            return max;
        }

        private void compute() {
            if (maps != null) {
                return;
            }
            Area a = run.scenario().area();
            int nx = a.width() >= a.height() ? CELLS : Math.max(1, (int) Math.round(CELLS * a.width() / a.height()));
            int ny = a.width() >= a.height() ? Math.max(1, (int) Math.round(CELLS * a.height() / a.width())) : CELLS;
            ModelView[] ms = {run.qualitative(), run.grid(), run.refined()};
            maps = new LossMap[ms.length];
            for (int k = 0; k < ms.length; k++) {
                if (ms[k] != null) {
                    maps[k] = LossMap.of(run.world(), a, run.scenario().discount(), run.oracle(),
                            ModelScenario.controller(ms[k].policy(), run.world()), nx, ny, PER_CELL, SEED);
                }
            }
            // the scale of the models that compete with the oracle (grid, refined) when there are any,
            // so that the paper's model, which loses most, does not wash them out; its darkest cells saturate
            for (int k = ms.length - 1; k >= 0; k--) {
                if (maps[k] != null && (k > 0 || max == 0)) {
                    max = Math.max(max, maps[k].max());
                }
            }
        }
    }

    /** The comparison charts of a table, as figures. */
    public static List<Figure> comparisonFigures(Path tableCsv) {
        List<Figure> f = new ArrayList<>();
        for (Map.Entry<String, JFreeChart> e : ComparisonCharts.charts(ComparisonCharts.read(tableCsv)).entrySet()) {
            f.add(new Figure(e.getKey(), e.getValue().getTitle().getText(), e.getValue(), null, Double.NaN, null));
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
        return writeRunFigures(runDir, RunData.load(runDir));
    }

    /**
     * Writes the figures of {@code run} into {@code runDir} (replacing earlier ones), built, drawn
     * and encoded in parallel on every available core; the files are those of a one-by-one pass.
     *
     * @return the files written, in {@link #runFigures} order
     */
    public static List<Path> writeRunFigures(Path runDir, RunData run) {
        List<Supplier<Figure>> makers = makers(run);
        int threads = Math.max(1, Math.min(makers.size(), Runtime.getRuntime().availableProcessors()));
        ExecutorService pool = Executors.newFixedThreadPool(threads, r -> {
            Thread t = new Thread(r, "figures");
            t.setDaemon(true);
            return t;
        });
        try {
            List<Future<Path>> done = new ArrayList<>();
            for (Supplier<Figure> m : makers) {
                done.add(pool.submit(() -> {
                    Figure f = m.get();
                    Path p = runDir.resolve(f.file());
                    writePng(f.render(SIZE).image(), p);
                    return p;
                }));
            }
            List<Path> out = new ArrayList<>();
            for (Future<Path> f : done) {
                out.add(f.get());
            }
            return out;
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while writing figures", e);
        } catch (ExecutionException e) {
            if (e.getCause() instanceof RuntimeException re) {
                throw re;
            }
            if (e.getCause() instanceof Error err) {
                throw err;
            }
            throw new IllegalStateException(e.getCause());
        } finally {
            pool.shutdownNow();
        }
    }

    /**
     * Writes the comparison charts of {@code tableCsv} (the CSV of
     * {@link io.github.qualmdp.eval.ComparisonTable}) into {@code dir}.
     *
     * @return the files written, in order
     * @throws io.github.qualmdp.files.InvalidInputException when the table cannot be read
     */
    public static List<Path> writeComparisonFigures(Path tableCsv, Path dir) {
        List<Path> out = new ArrayList<>();
        for (Figure f : comparisonFigures(tableCsv)) {
            Path p = dir.resolve(f.file());
            writePng(Rendered.of(f.chart(), SIZE, 600, Double.NaN).image(), p);
            out.add(p);
        }
        return out;
    }

    /** Writes {@code image} as PNG to {@code file} atomically, replacing it. */
    public static void writePng(BufferedImage image, Path file) {
        OutputFiles.write(file, true, out -> PngWriter.write(image, out));
    }
}
