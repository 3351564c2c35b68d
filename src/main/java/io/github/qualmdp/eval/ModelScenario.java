package io.github.qualmdp.eval;

import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.RunLayout;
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
import java.util.Arrays;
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
 * step, and reaches to within a step of each of the area's sides.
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
        Path beside = model.toAbsolutePath().getParent().resolve(RunLayout.SCENARIO);
        Scenario local = Files.isRegularFile(beside) ? Scenarios.read(beside) : null;
        if (name == null) {
            if (local != null) {
                return new ModelScenario(local, beside.toString(), null);
            }
            throw new InvalidInputException(model + ": records no scenario (learned from a log) and no "
                    + RunLayout.SCENARIO + " is beside it; name the scenario to evaluate it in: qualmdp evaluate "
                    + "--model " + model + " SCENARIO");
        }
        if (local != null && Provenances.recordedAs(local, sha)) {
            return new ModelScenario(local, beside.toString(), name);
        }
        if (Scenarios.bundledNames().contains(name)) {
            Scenario b = Scenarios.load(name);
            if (Provenances.recordedAs(b, sha)) {
                return new ModelScenario(b, "bundled", name);
            }
        }
        throw new InvalidInputException(model + ": was learned in scenario " + name + " (sha256 " + sha
                + "), but neither a " + RunLayout.SCENARIO + " beside it nor a bundled scenario has that digest; name "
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
        ByName map = ByName.of(world.schema(), policy.abstraction().schema());
        if (map == null) {
            throw new IllegalArgumentException("the model's variables and actions are not the world's");
        }
        if (map.identity()) {
            return policy::act;
        }
        return state -> {
            double[] m = new double[map.variable().length];
            for (int k = 0; k < m.length; k++) {
                double v = state[map.variable()[k]];
                m[k] = map.value()[k] == null ? v : map.value()[k][(int) v];
            }
            int a = policy.act(m);
            return a >= 0 && a < map.action().length ? map.action()[a] : a;
        };
    }

    /**
     * A model's schema matched to a world's by names: the world's index of each model variable and
     * action, and for each nominal model variable the model's index of each world value (null for a
     * numeric one).
     */
    private record ByName(int[] variable, int[] action, int[][] value) {
        /** The match of {@code model} onto {@code world}, or null when the names differ as sets. */
        static ByName of(TransitionSchema world, TransitionSchema model) {
            List<StateVariable> mv = model.variables();
            if (mv.size() != world.variables().size() || model.actions().size() != world.actions().size()) {
                return null;
            }
            int[] variable = new int[mv.size()];
            int[][] value = new int[mv.size()][];
            for (int k = 0; k < mv.size(); k++) {
                StateVariable m = mv.get(k);
                int j = world.indexOf(m.name());
                if (j < 0) {
                    return null;
                }
                StateVariable w = world.variable(j);
                if (w.isNumeric() != m.isNumeric() || w.values().size() != m.values().size()
                        || !new HashSet<>(w.values()).equals(new HashSet<>(m.values()))) {
                    return null;
                }
                variable[k] = j;
                if (!m.isNumeric()) {
                    value[k] = w.values().stream().mapToInt(m.values()::indexOf).toArray();
                }
            }
            int[] action = model.actions().stream().mapToInt(world::actionIndex).toArray();
            return Arrays.stream(action).anyMatch(a -> a < 0) ? null : new ByName(variable, action, value);
        }

        /** Whether every index maps to itself (the schemas agree in order too). */
        boolean identity() {
            for (int k = 0; k < variable.length; k++) {
                if (variable[k] != k || value[k] != null && !isIdentity(value[k])) {
                    return false;
                }
            }
            return isIdentity(action);
        }

        private static boolean isIdentity(int[] p) {
            for (int i = 0; i < p.length; i++) {
                if (p[i] != i) {
                    return false;
                }
            }
            return true;
        }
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
        if (ByName.of(w.schema(), policy.abstraction().schema()) == null) {
            throw new InvalidInputException(model + ": the model's state variables "
                    + StateVariable.describe(policy.abstraction().schema().variables()) + " and actions "
                    + String.join(", ", policy.actionNames()) + " are not those of scenario " + s.name() + " ("
                    + StateVariable.describe(w.schema().variables()) + "; actions "
                    + String.join(", ", w.schema().actions()) + ")");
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
        // the other way round too: a policy learned on part of the area would act blind on the rest
        boolean covers = lo[0] <= a.xMin() + slack && hi[0] >= a.xMax() - slack && lo[1] <= a.yMin() + slack
                && hi[1] >= a.yMax() - slack;
        if (!inside || !covers || overlap < 0.5 * a.width() * a.height()) {
            throw new InvalidInputException(String.format(java.util.Locale.ROOT, "%s: the model's domain x [%s, %s] "
                    + "y [%s, %s] does not match the area of scenario %s (x [%s, %s], y [%s, %s])", model, lo[0], hi[0],
                    lo[1], hi[1], s.name(), a.xMin(), a.xMax(), a.yMin(), a.yMax()));
        }
    }
}
