package io.github.qualmdp.bench;

import io.github.qualmdp.cli.VersionProvider;

import picocli.CommandLine.Command;

/**
 * The developer benchmarks, run by {@link BenchMain} apart from the user's {@code qualmdp} commands:
 * benchmarks that print numbers (speed and memory goals live here, never in timed unit tests). Each
 * subcommand measures one stage, side by side with its reference when there is one, and prints
 * ratios.
 */
@Command(name = "bench", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = "Benchmarks of the pipeline's stages; each prints its figures.",
        subcommands = {
            BenchActCommand.class,
            BenchExploreCommand.class,
            BenchK2Command.class,
            BenchLearnCommand.class,
            BenchQtreeCommand.class,
            BenchViCommand.class,
        })
public final class BenchCommand implements Runnable {
    @picocli.CommandLine.Spec
    picocli.CommandLine.Model.CommandSpec spec;

    @Override
    public void run() {
        spec.commandLine().usage(spec.commandLine().getOut());
    }
}
