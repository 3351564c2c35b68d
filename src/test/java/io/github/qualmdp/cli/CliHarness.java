package io.github.qualmdp.cli;

import java.io.PrintWriter;
import java.io.StringWriter;

import picocli.CommandLine;

/** Runs the CLI in-process and captures its status and output, for tests. */
final class CliHarness {
    /** Result of one CLI run: status, standard output and error. */
    record Result(int status, String out, String err) {
    }

    private CliHarness() {
    }

    static Result run(String... args) {
        return run(Cli.commandLine(), args);
    }

    /** Runs {@code args} on the command line {@code cl} (qualmdp's, or the benchmarks'). */
    static Result run(CommandLine cl, String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(err, true));
        int status = cl.execute(args);
        return new Result(status, out.toString(), err.toString());
    }
}
