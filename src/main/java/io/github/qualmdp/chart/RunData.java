package io.github.qualmdp.chart;

import io.github.qualmdp.eval.Oracle;
import io.github.qualmdp.eval.OracleCache;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.RunFolder;
import io.github.qualmdp.learn.ModelJson;
import io.github.qualmdp.learn.ModelView;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.World;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Objects;

/**
 * What a run folder ({@link RunFolder}) holds, read back for figures: the scenario ({@code scenario.json}), its
 * world, the qualitative model ({@code model.json}), the grid baseline ({@code grid-model.json}),
 * optionally a refined model ({@code refined-model.json}) and the oracle ({@code oracle.bin}).
 * Nothing is recomputed: every figure is drawn from these files.
 *
 * @param dir         the run folder
 * @param scenario    the scenario of the run
 * @param world       the world of {@code scenario}
 * @param qualitative the qualitative model
 * @param grid        the grid baseline, or null when the folder has none
 * @param refined     the refined model, or null
 * @param oracle      the oracle, or null when the folder has none
 */
public record RunData(Path dir, Scenario scenario, World world, ModelView qualitative, ModelView grid,
                      ModelView refined, Oracle oracle) {
    public RunData {
        Objects.requireNonNull(dir, "dir");
        Objects.requireNonNull(scenario, "scenario");
        Objects.requireNonNull(world, "world");
        Objects.requireNonNull(qualitative, "qualitative");
    }

    /**
     * Reads a run folder.
     *
     * @throws InvalidInputException when {@code dir} is not a folder, holds no {@code scenario.json}
     *         or {@code model.json} (no run), or a file is unreadable or inconsistent; the message
     *         names the file
     */
    public static RunData load(Path dir) {
        if (!Files.isDirectory(dir)) {
            throw new InvalidInputException(dir + ": not a folder");
        }
        Path sc = dir.resolve(RunFolder.SCENARIO);
        Path model = dir.resolve(RunFolder.MODEL);
        if (!Files.isRegularFile(sc) || !Files.isRegularFile(model)) {
            throw new InvalidInputException(dir + ": holds no run (expected " + RunFolder.SCENARIO + " and "
                    + RunFolder.MODEL + "; run 'qualmdp run SCENARIO --out " + dir + "' first)");
        }
        Scenario s = Scenarios.read(sc);
        World w = new World(s);
        ModelView q = ModelJson.readView(model);
        ModelView g = optional(dir.resolve(RunFolder.GRID_MODEL));
        ModelView r = optional(dir.resolve(RunFolder.REFINED_MODEL));
        Path ob = dir.resolve(RunFolder.ORACLE);
        Oracle o = Files.isRegularFile(ob) ? OracleCache.read(s, w, ob) : null;
        for (ModelView m : new ModelView[] {q, g, r}) {
            if (m != null && !m.policy().abstraction().schema().variables().equals(w.schema().variables())) {
                throw new InvalidInputException(dir + ": the " + m.kind() + " model's state variables "
                        + m.policy().abstraction().schema().variables() + " are not the scenario's "
                        + w.schema().variables());
            }
        }
        return new RunData(dir, s, w, q, g, r, o);
    }

    private static ModelView optional(Path file) {
        return Files.isRegularFile(file) ? ModelJson.readView(file) : null;
    }

    /** The observed state at {@code (x, y)} in the schema's order (x, y and the bound sensors). */
    public double[] observe(double x, double y) {
        double[] out = new double[world.schema().size()];
        world.observe(x, y, out);
        return out;
    }
}
