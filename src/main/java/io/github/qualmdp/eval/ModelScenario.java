package io.github.qualmdp.eval;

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
     * Refuses a scenario whose state variables or actions are not the model's, or whose area does not
     * match the model's domain.
     *
     * @throws InvalidInputException naming the model and the scenario
     */
    public static void check(Path model, CompiledPolicy policy, Scenario s) {
        World w = new World(s);
        if (!w.schema().equals(policy.abstraction().schema())) {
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
