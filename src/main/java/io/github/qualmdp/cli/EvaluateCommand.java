package io.github.qualmdp.cli;

import io.github.qualmdp.job.EvaluateJob;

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
 * {@code qualmdp evaluate}: runs the {@link EvaluateJob} (a model file's policy scored in a
 * scenario's simulator against the oracle and a random walk) and prints the scores, naming the
 * scenario, or {@code --json}.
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
        EvaluateJob.Result r = new EvaluateJob(new EvaluateJob.Settings(model, scenario, scenarioFlags.discount,
                evaluation.settings()), output.progress(spec)).run();
        EvaluateJob.Mean j = r.j();
        EvaluateJob.Mean jo = r.oracle();
        EvaluateJob.Mean jr = r.random();
        if (output.json) {
            OutputFlags.printJson(spec, new Json(model.toString(), r.scenario(), r.source(), r.learnedIn(),
                    r.discount(), r.episodes(), r.horizon(), j.mean(), j.standardError(), r.score(), jo.mean(),
                    jo.standardError(), r.oracleCells(), jr.mean(), jr.standardError()));
            return 0;
        }
        PrintWriter w = spec.commandLine().getOut();
        w.printf(Locale.ROOT, "scenario %s (%s%s), discount %s%n", r.scenario(), r.source(),
                r.learnedIn() == null ? "; the model records none"
                        : r.learnedIn().equals(r.scenario()) ? "; the model was learned in it"
                        : "; the model was learned in " + r.learnedIn(), r.discount());
        w.printf(Locale.ROOT, "J = %.4f ± %.4f   normalized score = %s%n", j.mean(), j.standardError(),
                Double.isNaN(r.score()) ? "n/a (the oracle is no better than random)"
                        : String.format(Locale.ROOT, "%.4f", r.score()));
        w.printf(Locale.ROOT, "oracle J = %.4f ± %.4f (%d cells)   random J = %.4f ± %.4f   (%d episodes, horizon %d)%n",
                jo.mean(), jo.standardError(), r.oracleCells(), jr.mean(), jr.standardError(), r.episodes(),
                r.horizon());
        w.flush();
        return 0;
    }
}
