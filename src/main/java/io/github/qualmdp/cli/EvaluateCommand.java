package io.github.qualmdp.cli;

import io.github.qualmdp.eval.Evaluator;
import io.github.qualmdp.eval.ModelScenario;
import io.github.qualmdp.eval.Oracle;
import io.github.qualmdp.eval.OracleCache;
import io.github.qualmdp.eval.Returns;
import io.github.qualmdp.files.RunFolder;
import io.github.qualmdp.learn.CompiledPolicy;
import io.github.qualmdp.learn.ModelJson;
import io.github.qualmdp.learn.Stages;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.sim.World;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code qualmdp evaluate}: scores a model file's policy in a scenario's simulator against the
 * oracle and a random walk, with common random numbers. The scenario is the one the model records
 * unless one is given ({@link ModelScenario}); it is named in the output, and a scenario whose
 * variables or area do not fit the model is refused. The oracle comes from the {@code oracle.bin}
 * beside the model when that cache holds this scenario's oracle for these settings (checked by its
 * digests), else it is solved here; the cache is never written, so another run's folder is left as
 * it was.
 */
@Command(name = "evaluate", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = {"Scores a learned policy in the simulator: J, normalized score, oracle and random returns.",
            "%nThe scenario is the one the model was learned in (its scenario.json, or the bundled scenario it "
                + "records) unless SCENARIO is given; a scenario whose variables or area do not fit the model is "
                + "refused.%n"})
public final class EvaluateCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Option(names = "--model", required = true, paramLabel = "MODEL", description = "A model.json written by run or learn.")
    Path model;

    @Parameters(index = "0", arity = "0..1", paramLabel = "SCENARIO",
            description = ScenarioFlags.SCENARIO + " (default: the one the model was learned in).")
    String scenario;

    @Mixin
    EvaluationFlags evaluation = new EvaluationFlags();

    @Mixin
    ScenarioFlags scenarioFlags = new ScenarioFlags();

    @Mixin
    OutputFlags output = new OutputFlags();

    /**
     * What {@code evaluate --json} prints: the model, the scenario (where it came from, the one the
     * model was learned in), the discount, the episodes and horizon, and every return with its
     * standard error.
     */
    record Json(String model, String scenario, String scenarioSource, String learnedIn, double discount,
                int episodes, int horizon, double j, double jStandardError, double score, double oracleJ,
                double oracleStandardError, int oracleCells, double randomJ, double randomStandardError) {
    }

    @Override
    public Integer call() {
        PrintWriter w = spec.commandLine().getOut();
        Progress progress = output.progress(spec);
        CompiledPolicy policy = ModelJson.readPolicy(model);
        ModelScenario ms = ModelScenario.resolve(model, policy, scenario);
        Scenario s = scenarioFlags.apply(ms.scenario());
        World world = new World(s);
        Oracle.Options oo = evaluation.oracle(s);
        io.github.qualmdp.learn.Limits.DEFAULTS.requireHorizon("the discount", s.discount(),
                "give a smaller --discount; run and learn take --limit horizon=N");
        io.github.qualmdp.scenario.Scorable.require(s, oo.cell(), io.github.qualmdp.learn.Limits.DEFAULTS.shapes(),
                io.github.qualmdp.learn.Limits.DEFAULTS.obstacles(), "run and compare take --limit NAME=N");
        Evaluator ev = new Evaluator(world, s.discount(), evaluation.evaluation());
        progress.live();
        Oracle oracle = OracleCache.lookup(s, world, s.discount(), oo,
                model.toAbsolutePath().getParent().resolve(RunFolder.ORACLE));
        if (oracle == null) {
            Oracle.requireFeasible(s, oo);
            try (Stages.Stage st = progress.begin("oracle", 0)) {
                oracle = Oracle.solve(s, world, s.discount(), oo);
            }
        }
        Returns jo;
        Returns jr;
        Returns j;
        try (Stages.Stage st = progress.begin("evaluate", 3)) {
            jo = ev.evaluate(oracle);
            st.progress(1);
            jr = ev.evaluateRandom();
            st.progress(2);
            j = ev.evaluate(ModelScenario.controller(policy, world));
        }
        double score = Returns.normalizedScore(j.mean(), jr.mean(), jo.mean());
        if (output.json) {
            OutputFlags.printJson(spec, new Json(model.toString(), s.name(), ms.source(), ms.learnedIn(), s.discount(),
                    ev.episodes(), ev.horizon(), j.mean(), j.standardError(), score, jo.mean(), jo.standardError(),
                    oracle.states(), jr.mean(), jr.standardError()));
            return 0;
        }
        w.printf(Locale.ROOT, "scenario %s (%s%s), discount %s%n", s.name(), ms.source(),
                ms.learnedIn() == null ? "; the model records none"
                        : ms.learnedIn().equals(s.name()) ? "; the model was learned in it"
                        : "; the model was learned in " + ms.learnedIn(), s.discount());
        w.printf(Locale.ROOT, "J = %.4f ± %.4f   normalized score = %s%n", j.mean(), j.standardError(),
                Double.isNaN(score) ? "n/a (the oracle is no better than random)" : String.format(Locale.ROOT, "%.4f", score));
        w.printf(Locale.ROOT, "oracle J = %.4f ± %.4f (%d cells)   random J = %.4f ± %.4f   (%d episodes, horizon %d)%n",
                jo.mean(), jo.standardError(), oracle.states(), jr.mean(), jr.standardError(), ev.episodes(),
                ev.horizon());
        w.flush();
        return 0;
    }
}
