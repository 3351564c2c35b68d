package io.github.qualmdp.cli;

import io.github.qualmdp.learn.ModelJson;
import io.github.qualmdp.learn.ModelView;
import io.github.qualmdp.learn.PolicyExplanation;

import java.nio.file.Path;
import java.util.concurrent.Callable;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code qualmdp explain}: a model's policy as rules a person reads ({@link PolicyExplanation}). */
@Command(name = "explain", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = {"Prints a learned policy as rules: one line per q-state, its box, its action over the factored "
                + "states the solver kept, their values and the samples in the box; q-states under one split of the "
                + "Q-tree that take one action are one rule. report.md holds the same text."})
public final class ExplainCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Option(names = "--model", required = true, paramLabel = "MODEL", description = "A model.json written by run or learn.")
    Path model;

    @Override
    public Integer call() {
        ModelView view = ModelJson.readView(model);
        spec.commandLine().getOut().print(PolicyExplanation.text(view));
        spec.commandLine().getOut().flush();
        return 0;
    }
}
