package io.github.qualmdp.eval;

import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.RunFolder;
import io.github.qualmdp.learn.CompiledPolicy;
import io.github.qualmdp.learn.ModelJson;
import io.github.qualmdp.learn.Provenances;
import io.github.qualmdp.qtree.QTree;
import io.github.qualmdp.scenario.Area;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.World;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.List;

import com.fasterxml.jackson.databind.JsonNode;

/**
 * The scenario a model file is evaluated in, and the check that it fits. Unless one is given, it
 * is the one the model records in its provenance ({@code provenance.scenario}: name and digest),
 * found as the {@code scenario.json} beside the model (its run folder) or as the bundled scenario
 * of that digest; a model that records none (learned from a log) needs one given, unless its folder
 * holds a {@code scenario.json}. A scenario fits when its state variables and actions are the
 * model's and its area matches the model's domain: the domain lies within the area widened by a
 * step, and covers at least half of it.
 *
 * @param scenario  the scenario
 * @param source    where it came from ({@code given}, the path of the {@code scenario.json}, {@code bundled})
 * @param learnedIn the name of the scenario the model records, or null
 */
public record ModelScenario(Scenario scenario, String source, String learnedIn) {
    /**
     * The scenario to evaluate {@code model} in: {@code given} (a file or bundled name; null: the
     * recorded one), checked against the model.
     *
     * @throws InvalidInputException naming the model when no scenario can be found or it does not fit
     */
    public static ModelScenario resolve(Path model, CompiledPolicy policy, String given) {
        JsonNode rec = ModelJson.readTree(model).path("provenance").path("scenario");
        String name = rec.path("name").isTextual() ? rec.path("name").asText() : null;
        String sha = rec.path("sha256").isTextual() ? rec.path("sha256").asText() : null;
        ModelScenario ms;
        if (given != null) {
            ms = new ModelScenario(Scenarios.load(given), "given", name);
        } else {
            ms = recorded(model, name, sha);
        }
        check(model, policy, ms.scenario());
        return ms;
    }

    private static ModelScenario recorded(Path model, String name, String sha) {
        Path beside = model.toAbsolutePath().getParent().resolve(RunFolder.SCENARIO);
        Scenario local = Files.isRegularFile(beside) ? Scenarios.read(beside) : null;
        if (name == null) {
            if (local != null) {
                return new ModelScenario(local, beside.toString(), null);
            }
            throw new InvalidInputException(model + ": records no scenario (learned from a log) and no "
                    + RunFolder.SCENARIO + " is beside it; name the scenario to evaluate it in: qualmdp evaluate "
                    + "--model " + model + " SCENARIO");
        }
        if (local != null && Provenances.scenario(local).sha256().equals(sha)) {
            return new ModelScenario(local, beside.toString(), name);
        }
        if (Scenarios.bundledNames().contains(name)) {
            Scenario b = Scenarios.load(name);
            if (Provenances.scenario(b).sha256().equals(sha)) {
                return new ModelScenario(b, "bundled", name);
            }
        }
        throw new InvalidInputException(model + ": was learned in scenario " + name + " (sha256 " + sha
                + "), but neither a " + RunFolder.SCENARIO + " beside it nor a bundled scenario has that digest; name "
                + "the scenario: qualmdp evaluate --model " + model + " SCENARIO");
    }

    /**
     * {@code policy} as a controller of {@code world}: the world's observation put in the model's
     * order by variable name (a nominal value by its name), the model's action returned as the
     * world's action of that name. A model learned from a CSV log orders nominal values and actions
     * as the log first shows them, and may name the action column otherwise; the names, not the
     * order, say what a value means. The policy itself when the two orders are the same.
     *
     * @throws IllegalArgumentException when the variables (names, numeric or nominal, values) or the
     *         actions are not the same sets ({@link #check} refuses such a scenario first)
     */
    public static Controller controller(CompiledPolicy policy, World world) {
        TransitionSchema ws = world.schema();
        TransitionSchema ms = policy.abstraction().schema();
        int[][] map = byName(ws, ms);
        if (map == null) {
            throw new IllegalArgumentException("the model's variables and actions are not the world's");
        }
        boolean identity = true;
        for (int[] m : map) {
            for (int i = 0; i < m.length; i++) {
                identity &= m[i] == i;
            }
        }
        if (identity) {
            return policy::act;
        }
        int n = ms.variables().size();
        int[] from = map[0];
        int[] act = map[1];
        int[][] value = new int[n][];
        for (int k = 0; k < n; k++) {
            value[k] = map[2 + k];
        }
        return state -> {
            double[] m = new double[n];
            for (int k = 0; k < n; k++) {
                double v = state[from[k]];
                m[k] = value[k].length == 0 ? v : value[k][(int) v];
            }
            int a = policy.act(m);
            return a >= 0 && a < act.length ? act[a] : a;
        };
    }

    /**
     * The mapping of {@code world}'s schema onto {@code model}'s by names: {@code [0]} the world
     * index of each model variable, {@code [1]} the world index of each model action, {@code [2 + k]}
     * the model's value index of each world value of nominal variable {@code k} (empty for a numeric
     * one); null when the names do not match as sets.
     */
    private static int[][] byName(TransitionSchema world, TransitionSchema model) {
        List<StateVariable> mv = model.variables();
        List<StateVariable> wv = world.variables();
        if (mv.size() != wv.size() || model.actions().size() != world.actions().size()) {
            return null;
        }
        int[][] out = new int[2 + mv.size()][];
        out[0] = new int[mv.size()];
        for (int k = 0; k < mv.size(); k++) {
            StateVariable m = mv.get(k);
            int j = -1;
            for (int i = 0; i < wv.size(); i++) {
                if (wv.get(i).name().equals(m.name())) {
                    j = i;
                }
            }
            if (j < 0 || wv.get(j).isNumeric() != m.isNumeric()
                    || !new HashSet<>(wv.get(j).values()).equals(new HashSet<>(m.values()))
                    || wv.get(j).values().size() != m.values().size()) {
                return null;
            }
            out[0][k] = j;
            List<String> w = wv.get(j).values();
            out[2 + k] = new int[w.size()];
            for (int i = 0; i < w.size(); i++) {
                out[2 + k][i] = m.values().indexOf(w.get(i));
            }
        }
        out[1] = new int[model.actions().size()];
        for (int a = 0; a < out[1].length; a++) {
            out[1][a] = world.actions().indexOf(model.actions().get(a));
            if (out[1][a] < 0) {
                return null;
            }
        }
        return out;
    }

    /**
     * Refuses a scenario whose state variables or actions are not the model's (by name: their order
     * may differ, see {@link #controller}), or whose area does not
     * match the model's domain.
     *
     * @throws InvalidInputException naming the model and the scenario
     */
    public static void check(Path model, CompiledPolicy policy, Scenario s) {
        World w = new World(s);
        if (byName(w.schema(), policy.abstraction().schema()) == null) {
            throw new InvalidInputException(model + ": the model's state variables and actions "
                    + policy.abstraction().schema().variables() + " " + policy.actionNames()
                    + " are not those of scenario " + s.name() + " " + w.schema().variables() + " "
                    + w.schema().actions());
        }
        QTree t = policy.abstraction().qtree();
        int ix = t.variables().indexOf("x");
        int iy = t.variables().indexOf("y");
        Area a = s.area();
        double[] lo = {ix < 0 ? a.xMin() : t.domain().lo(ix), iy < 0 ? a.yMin() : t.domain().lo(iy)};
        double[] hi = {ix < 0 ? a.xMax() : t.domain().hi(ix), iy < 0 ? a.yMax() : t.domain().hi(iy)};
        double slack = s.step();
        boolean inside = lo[0] >= a.xMin() - slack && hi[0] <= a.xMax() + slack && lo[1] >= a.yMin() - slack
                && hi[1] <= a.yMax() + slack;
        double overlap = Math.max(0, Math.min(hi[0], a.xMax()) - Math.max(lo[0], a.xMin()))
                * Math.max(0, Math.min(hi[1], a.yMax()) - Math.max(lo[1], a.yMin()));
        if (!inside || overlap < 0.5 * a.width() * a.height()) {
            throw new InvalidInputException(String.format(java.util.Locale.ROOT, "%s: the model's domain x [%s, %s] "
                    + "y [%s, %s] does not match the area of scenario %s (x [%s, %s], y [%s, %s])", model, lo[0], hi[0],
                    lo[1], hi[1], s.name(), a.xMin(), a.xMax(), a.yMin(), a.yMax()));
        }
    }
}
