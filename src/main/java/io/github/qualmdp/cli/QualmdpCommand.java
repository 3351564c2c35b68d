package io.github.qualmdp.cli;

import picocli.CommandLine.Command;

/** The top-level {@code qualmdp} command: a holder of the pipeline's subcommands. */
@Command(name = "qualmdp", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        resourceBundle = "io.github.qualmdp.cli.Help",
        description = {
            "Learns qualitative Markov decision processes from exploration data of a continuous world",
            "and solves them (Reyes, Sucar, Morales, Ibarguengoytia: Learning Qualitative MDPs).",
            "",
            "Run 'qualmdp COMMAND --help' for a command's options."},
        subcommands = {
            ExploreCommand.class,
            AbstractCommand.class,
            LearnCommand.class,
            RunCommand.class,
            ActCommand.class,
            ExportPolicyCommand.class,
            ExplainCommand.class,
            EvaluateCommand.class,
            CompareCommand.class,
            GenerateCommand.class,
            ViewCommand.class,
            FiguresCommand.class,
        })
public final class QualmdpCommand implements Runnable {
    @picocli.CommandLine.Spec
    picocli.CommandLine.Model.CommandSpec spec;

    @Override
    public void run() {
        spec.commandLine().usage(spec.commandLine().getOut());
    }
}
