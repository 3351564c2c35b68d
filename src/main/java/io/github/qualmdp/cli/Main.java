package io.github.qualmdp.cli;

import picocli.CommandLine;

/** Entry point of {@code qualmdp.jar}: runs the command line and exits with its status. */
public final class Main {
    private Main() {
    }

    public static void main(String[] args) {
        System.exit(run(args));
    }

    /** Runs the CLI without exiting: 0 success, 1 internal error, 2 bad input (for tests). */
    public static int run(String... args) {
        return Cli.commandLine().execute(args);
    }
}
