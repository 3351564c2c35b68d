package io.github.qualmdp.cli;

import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;

/** {@code --quiet}, declared once: no progress and no notes on standard error (errors and warnings still print). */
public final class QuietFlag {
    /** The description of {@code --quiet}, the same on every command that has it. */
    static final String DESCRIPTION = "No progress bars or lines (and no notes) on standard error.";

    @Option(names = "--quiet", description = DESCRIPTION)
    boolean quiet;

    /** The progress reporter of a command: bars or lines on its standard error, nothing when quiet. */
    Progress progress(CommandSpec spec) {
        return Progress.of(spec.commandLine().getErr(), quiet);
    }
}
