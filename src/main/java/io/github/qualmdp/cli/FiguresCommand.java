package io.github.qualmdp.cli;

import io.github.qualmdp.job.FiguresJob;

import java.nio.file.Path;
import java.util.concurrent.Callable;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code qualmdp figures DIR}: runs the {@link FiguresJob} (the figures of a run's, a log's or a
 * comparison's folder redrawn from its files) and names each file it wrote.
 */
@Command(name = "figures", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = {"Redraws the figures of a folder (run, learn or compare) from its files.",
            "%nA run's or a log's folder gets its partition, reward tree, policy, value and coverage figures (and "
                + "with a scenario the area's, the oracle's and where each model loses against the oracle), a "
                + "comparison's its charts; the folder's record lists the new files.%n"})
public final class FiguresCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "DIR", description = "The folder whose figures to redraw.")
    Path dir;

    @Mixin
    ForceFlag force = new ForceFlag();

    @Mixin
    QuietFlag quiet = new QuietFlag();

    @Override
    public Integer call() {
        FiguresJob.Result r = new FiguresJob(new FiguresJob.Settings(dir, force.force),
                quiet.progress(spec)).run();
        for (Path p : r.written()) {
            spec.commandLine().getOut().println("wrote " + p);
        }
        spec.commandLine().getOut().flush();
        return 0;
    }
}
