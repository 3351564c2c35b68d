package io.github.qualmdp.cli;

import io.github.qualmdp.job.AbstractJob;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.concurrent.Callable;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code qualmdp abstract}: parses the flags, runs the {@link AbstractJob} (steps 1 to 6 on a log:
 * the reward tree, the Q-tree and the qualified data sets for K2 and the Weka GUI) and says what it
 * made.
 */
@Command(name = "abstract", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = {"Steps 1-6: the reward tree, the Q-tree and the qualified data sets.",
            "%nLearns the reward tree with J48 and the Q-tree from a transition log, discretizes the other "
                + "continuous variables and writes reward.arff, qualified.arff, qualified-<action>.arff, qtree.txt "
                + "and qtree.json for K2 and the Weka GUI.%n"})
public final class AbstractCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Option(names = "--data", required = true, paramLabel = "LOG", description = "Transition log, ARFF or CSV.")
    Path data;

    @Mixin
    AbstractionFlags flags = new AbstractionFlags();

    @Mixin
    LogFlags logFlags = new LogFlags();

    @Option(names = "--out", required = true, paramLabel = "DIR", description = "Output folder.")
    Path out;

    @Mixin
    ForceFlag force = new ForceFlag();

    @Override
    public Integer call() {
        AbstractJob.Settings settings = AbstractJob.Settings.of(data, logFlags.settings(), out, force.force,
                flags.settings());
        AbstractJob.Result r = new AbstractJob(settings, Progress.of(spec.commandLine().getErr(), false)).run();
        PrintWriter w = spec.commandLine().getOut();
        w.printf("%d transitions, reward variables %s, %d reward classes, J48 %s%n", r.rows(), r.rewardVariables(),
                r.rewardClasses(), r.j48());
        w.printf("Q-tree: %d q-states, depth %d%n", r.qStates(), r.depth());
        for (AbstractJob.Bins d : r.discretized()) {
            w.printf("discretized %s into %d bins %s%n", d.variable(), d.bins(), d.values());
        }
        w.printf("factors %s; wrote %s%n", r.factors(), r.folder());
        w.flush();
        return 0;
    }
}
