package io.github.qualmdp.cli;

import io.github.qualmdp.eval.Evaluator;
import io.github.qualmdp.eval.Oracle;
import io.github.qualmdp.eval.OracleCache;
import io.github.qualmdp.eval.Returns;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.RunFolder;
import io.github.qualmdp.learn.CompiledPolicy;
import io.github.qualmdp.learn.ModelJson;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.World;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code qualmdp evaluate}: scores a model file's policy in a scenario's simulator against the
 * oracle and a random walk, with common random numbers. The oracle comes from the
 * {@code oracle.bin} beside the model when that cache holds this scenario's oracle for these
 * settings (checked by its digests), else it is solved here; the cache is never written, so
 * another run's folder is left as it was.
 */
@Command(name = "evaluate", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = "Scores a learned policy in the simulator: J, normalized score, oracle and random returns.")
public final class EvaluateCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Option(names = "--model", required = true, paramLabel = "MODEL", description = "A model.json written by run or learn.")
    Path model;

    @Option(names = "--scenario", paramLabel = "SCENARIO", description = "Scenario file or bundled name (default: " + Scenarios.DEFAULT + ").")
    String scenario = Scenarios.DEFAULT;

    @Mixin
    EvaluationFlags evaluation = new EvaluationFlags();

    @Override
    public Integer call() {
        PrintWriter w = spec.commandLine().getOut();
        CompiledPolicy policy = ModelJson.readPolicy(model);
        Scenario s = Scenarios.load(scenario);
        World world = new World(s);
        if (!world.schema().equals(policy.abstraction().schema())) {
            throw new InvalidInputException(model + ": the model's state variables and actions do not match scenario "
                    + s.name());
        }
        Oracle.Options oo = evaluation.oracle(s);
        Evaluator ev = new Evaluator(world, s.discount(), evaluation.evaluation());
        Oracle oracle = OracleCache.lookup(s, world, s.discount(), oo,
                model.toAbsolutePath().getParent().resolve(RunFolder.ORACLE));
        if (oracle == null) {
            Oracle.requireFeasible(s, oo);
            oracle = Oracle.solve(s, world, s.discount(), oo);
        }
        Returns jo = ev.evaluate(oracle);
        Returns jr = ev.evaluateRandom();
        Returns j = ev.evaluate(policy::act);
        w.printf(Locale.ROOT, "J = %.4f ± %.4f   normalized score = %.4f%n", j.mean(), j.standardError(),
                Returns.normalizedScore(j.mean(), jr.mean(), jo.mean()));
        w.printf(Locale.ROOT, "oracle J = %.4f ± %.4f (%d cells)   random J = %.4f ± %.4f   (%d episodes, horizon %d)%n",
                jo.mean(), jo.standardError(), oracle.states(), jr.mean(), jr.standardError(), ev.episodes(),
                ev.horizon());
        w.flush();
        return 0;
    }
}
