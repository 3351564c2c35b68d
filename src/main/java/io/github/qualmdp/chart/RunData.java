package io.github.qualmdp.chart;

import io.github.qualmdp.eval.Oracle;
import io.github.qualmdp.eval.OracleCache;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.RunFolder;
import io.github.qualmdp.files.RunLayout;
import io.github.qualmdp.learn.Diagnostics;
import io.github.qualmdp.learn.ModelJson;
import io.github.qualmdp.learn.ModelView;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.World;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Objects;

/**
 * What a run folder ({@link RunFolder}) holds, read back for figures: the scenario
 * ({@code scenario.json}) and its world, absent in a folder of {@code learn} (no simulator); the
 * qualitative model ({@code model.json}), the grid baseline ({@code grid-model.json}), optionally a
 * refined model ({@code refined-model.json}), the oracle ({@code oracle.bin}), the data's
 * diagnostics ({@code diagnostics.json}), and the {@link Plane} the area figures are drawn on.
 * Nothing is learned or solved again: every figure is drawn from these files (the loss figures run
 * the saved policies and the oracle in the scenario's simulator).
 *
 * @param dir         the run folder
 * @param scenario    the scenario of the run, or null (a log's folder)
 * @param world       the world of {@code scenario}, or null
 * @param qualitative the qualitative model
 * @param grid        the grid baseline, or null when the folder has none
 * @param refined     the refined model, or null
 * @param oracle      the oracle, or null when the folder has none
 * @param diagnostics the data's diagnostics, or null when the folder has none
 * @param plane       the plane of the area figures, or null when the model has fewer than two
 *                    numeric state variables (no area figures)
 */
public record RunData(Path dir, Scenario scenario, World world, ModelView qualitative, ModelView grid,
                      ModelView refined, Oracle oracle, Diagnostics diagnostics, Plane plane) {
    public RunData {
        Objects.requireNonNull(dir, "dir");
        Objects.requireNonNull(qualitative, "qualitative");
        if ((scenario == null) != (world == null)) {
            throw new IllegalArgumentException("a scenario comes with its world");
        }
    }

    /** The data of a scenario's run (figures drawn on its area, no diagnostics). */
    public RunData(Path dir, Scenario scenario, World world, ModelView qualitative, ModelView grid,
                   ModelView refined, Oracle oracle) {
        this(dir, Objects.requireNonNull(scenario, "scenario"), world, qualitative, grid, refined, oracle, null,
                Plane.ofScenario(scenario.area(), world.schema()));
    }

    /** These data with diagnostics {@code d}. */
    public RunData withDiagnostics(Diagnostics d) {
        return new RunData(dir, scenario, world, qualitative, grid, refined, oracle, d,
                scenario != null ? plane : Plane.ofModel(qualitative, d));
    }

    /** The name figures are titled with: the scenario's, else the folder's. */
    public String name() {
        if (scenario != null) {
            return scenario.name();
        }
        Path f = dir.toAbsolutePath().normalize().getFileName();
        return f == null ? dir.toString() : f.toString();
    }

    /**
     * Reads a run folder: a scenario's run ({@code scenario.json} and {@code model.json}) or a log's
     * ({@code model.json} without a scenario).
     *
     * @throws InvalidInputException when {@code dir} is not a folder, holds no {@code model.json} (no
     *         run), or a file is unreadable or inconsistent; the message names the file
     */
    public static RunData load(Path dir) {
        if (!Files.isDirectory(dir)) {
            throw new InvalidInputException(dir + ": not a folder");
        }
        Path sc = dir.resolve(RunLayout.SCENARIO);
        Path model = dir.resolve(RunLayout.MODEL);
        if (!Files.isRegularFile(model)) {
            throw new InvalidInputException(dir + ": holds no run (expected " + RunLayout.MODEL + "; run 'qualmdp run "
                    + "SCENARIO --out " + dir + "' or 'qualmdp learn --data LOG --out " + dir + "' first)");
        }
        ModelView q = ModelJson.readView(model);
        ModelView g = optional(dir.resolve(RunLayout.GRID_MODEL));
        ModelView r = optional(dir.resolve(RunLayout.REFINED_MODEL));
        Path dg = dir.resolve(RunLayout.DIAGNOSTICS);
        Diagnostics d = Files.isRegularFile(dg) ? Diagnostics.read(dg) : null;
        for (ModelView m : new ModelView[] {g, r}) {
            if (m != null && !m.policy().abstraction().schema().variables()
                    .equals(q.policy().abstraction().schema().variables())) {
                throw new InvalidInputException(dir + ": the " + m.kind() + " model's state variables "
                        + io.github.qualmdp.data.StateVariable.describe(m.policy().abstraction().schema().variables())
                        + " are not the qualitative model's "
                        + io.github.qualmdp.data.StateVariable.describe(q.policy().abstraction().schema().variables()));
            }
        }
        if (!Files.isRegularFile(sc)) {
            return new RunData(dir, null, null, q, g, r, null, d, Plane.ofModel(q, d));
        }
        Scenario s = Scenarios.read(sc);
        World w = new World(s);
        Path ob = dir.resolve(RunLayout.ORACLE);
        Oracle o = Files.isRegularFile(ob) ? OracleCache.read(s, w, ob) : null;
        for (ModelView m : new ModelView[] {q, g, r}) {
            if (m != null && !m.policy().abstraction().schema().variables().equals(w.schema().variables())) {
                throw new InvalidInputException(dir + ": the " + m.kind() + " model's state variables "
                        + io.github.qualmdp.data.StateVariable.describe(m.policy().abstraction().schema().variables())
                        + " are not the scenario's " + io.github.qualmdp.data.StateVariable.describe(w.schema().variables()));
            }
        }
        return new RunData(dir, s, w, q, g, r, o).withDiagnostics(d);
    }

    private static ModelView optional(Path file) {
        return Files.isRegularFile(file) ? ModelJson.readView(file) : null;
    }

    /** The state at {@code (x, y)} of the plane in the schema's order (the simulator's sensors with a scenario). */
    public double[] observe(double x, double y) {
        if (world != null) {
            double[] out = new double[world.schema().size()];
            world.observe(x, y, out);
            return out;
        }
        return plane.state(x, y);
    }

    /** Whether {@code (x, y)} is free space (always, without a simulator). */
    public boolean isFree(double x, double y) {
        return world == null || world.isFree(x, y);
    }
}
