package io.github.qualmdp.job;

import io.github.qualmdp.eval.Evaluator;
import io.github.qualmdp.eval.ModelScenario;
import io.github.qualmdp.eval.Oracle;
import io.github.qualmdp.eval.OracleCache;
import io.github.qualmdp.eval.Returns;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.RunLayout;
import io.github.qualmdp.learn.CompiledPolicy;
import io.github.qualmdp.learn.Limits;
import io.github.qualmdp.learn.ModelJson;
import io.github.qualmdp.learn.Stages;
import io.github.qualmdp.mdp.Discount;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scorable;
import io.github.qualmdp.sim.World;

import java.nio.file.Path;
import java.util.Objects;

/**
 * Scores a model file's policy in a scenario's simulator against the oracle and a random walk, with
 * common random numbers: the use case of {@code qualmdp evaluate}. The scenario is the one the model
 * records unless one is given ({@link ModelScenario}); a scenario whose variables or area do not fit
 * the model is refused. The oracle comes from the {@code oracle.bin} beside the model when that cache
 * holds this scenario's oracle for these settings, else it is solved here; the cache is never
 * written, so another run's folder is left as it was.
 */
public final class EvaluateJob {
    /**
     * What to score and how.
     *
     * @param model      a model file written by run or learn
     * @param scenario   a scenario file or bundled name (null: the one the model was learned in)
     * @param discount   the discount, in (0, 1) (null: the scenario's)
     * @param evaluation the oracle's and the evaluation's settings
     */
    public record Settings(Path model, String scenario, Double discount, EvaluationSettings evaluation) {
        public Settings {
            Objects.requireNonNull(model, "model");
            Objects.requireNonNull(evaluation, "evaluation");
            if (discount != null) {
                try {
                    Discount.check("--discount", discount);
                } catch (IllegalArgumentException e) {
                    throw new InvalidInputException(e.getMessage());
                }
            }
        }
    }

    /**
     * The scores: the scenario (its name, where it came from, the one the model was learned in or
     * null), the discount, the episodes and horizon, the policy's returns and normalized score, the
     * oracle's returns and cells and the random walk's returns.
     */
    public record Result(Path model, String scenario, String source, String learnedIn, double discount, int episodes,
                         int horizon, Mean j, double score, Mean oracle, int oracleCells, Mean random) {
    }

    /** A policy's mean discounted return over the episodes and its standard error. */
    public record Mean(double mean, double standardError) {
        static Mean of(Returns r) {
            return new Mean(r.mean(), r.standardError());
        }
    }

    private final Settings st;
    private final Reporter reporter;

    public EvaluateJob(Settings settings, Reporter reporter) {
        this.st = Objects.requireNonNull(settings, "settings");
        this.reporter = Objects.requireNonNull(reporter, "reporter");
    }

    /** Reads the model, resolves the scenario, finds or solves the oracle and scores the three policies. */
    public Result run() {
        Path model = st.model();
        CompiledPolicy policy = ModelJson.readPolicy(model);
        ModelScenario ms = ModelScenario.resolve(model, policy, st.scenario());
        Scenario s = st.discount() == null ? ms.scenario() : ms.scenario().withDiscount(st.discount());
        World world = new World(s);
        Oracle.Options oo = st.evaluation().oracle(s);
        Limits.DEFAULTS.requireHorizon("the discount", s.discount(),
                "give a smaller --discount; run and learn take --limit horizon=N");
        Scorable.require(s, oo.cell(), Limits.DEFAULTS.shapes(), Limits.DEFAULTS.obstacles(),
                "run and compare take --limit NAME=N");
        Evaluator ev = new Evaluator(world, s.discount(), st.evaluation().evaluation());
        reporter.live();
        Oracle oracle = OracleCache.lookup(s, world, s.discount(), oo,
                model.toAbsolutePath().getParent().resolve(RunLayout.ORACLE));
        if (oracle == null) {
            Oracle.requireFeasible(s, oo);
            try (Stages.Stage x = reporter.begin("oracle", 0)) {
                oracle = Oracle.solve(s, world, s.discount(), oo);
            }
        }
        Returns jo;
        Returns jr;
        Returns j;
        try (Stages.Stage x = reporter.begin("evaluate", 3)) {
            jo = ev.evaluate(oracle);
            x.progress(1);
            jr = ev.evaluateRandom();
            x.progress(2);
            j = ev.evaluate(ModelScenario.controller(policy, world));
        }
        double score = Returns.normalizedScore(j.mean(), jr.mean(), jo.mean());
        return new Result(model, s.name(), ms.source(), ms.learnedIn(), s.discount(), ev.episodes(), ev.horizon(),
                Mean.of(j), score, Mean.of(jo), oracle.states(), Mean.of(jr));
    }
}
