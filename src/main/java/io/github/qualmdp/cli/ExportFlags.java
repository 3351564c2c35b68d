package io.github.qualmdp.cli;

import picocli.CommandLine.Option;

/** Whether to write the Weka GUI exports ({@code reward.arff}, {@code qualified*.arff}). */
public final class ExportFlags {
    @Option(names = "--no-exports",
            description = "Skip the Weka GUI exports (reward.arff, qualified.arff, qualified-<action>.arff).")
    boolean noExports;

    /** True unless {@code --no-exports}. */
    public boolean exports() {
        return !noExports;
    }
}
