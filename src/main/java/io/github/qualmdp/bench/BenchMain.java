package io.github.qualmdp.bench;

import io.github.qualmdp.cli.Cli;

import picocli.CommandLine;

/**
 * Entry point of the developer benchmarks, apart from the user's {@code qualmdp} commands:
 * {@code java -cp target/qualmdp.jar io.github.qualmdp.bench.BenchMain COMMAND [OPTIONS]}, with the
 * commands of {@link BenchCommand} ({@code act}, {@code explore}, {@code k2}, {@code learn},
 * {@code qtree}, {@code vi}) and the CLI's exit status (0 success, 2 bad input, 1 internal error).
 * {@code docs/benchmarks.md} describes each.
 */
public final class BenchMain {
    private BenchMain() {
    }

    public static void main(String[] args) {
        System.exit(run(args));
    }

    /** Runs a benchmark without exiting: 0 success, 1 internal error, 2 bad input (for tests). */
    public static int run(String... args) {
        return commandLine().execute(args);
    }

    /** A fresh command line of the benchmarks. */
    public static CommandLine commandLine() {
        return Cli.commandLine(new BenchCommand());
    }
}
