package io.github.qualmdp.bench;

import io.github.qualmdp.cli.Cli;

import java.io.PrintWriter;
import java.io.StringWriter;

import picocli.CommandLine;

/** Runs a benchmark (or a qualmdp command, to set one up) in-process and captures its status and output. */
final class BenchHarness {
    /** Result of one run: status, standard output and error. */
    record Result(int status, String out, String err) {
    }

    private BenchHarness() {
    }

    /** Runs {@code BenchMain args…}. */
    static Result run(String... args) {
        return run(BenchMain.commandLine(), args);
    }

    /** Runs {@code qualmdp args…} (the set-up of a benchmark). */
    static Result qualmdp(String... args) {
        return run(Cli.commandLine(), args);
    }

    private static Result run(CommandLine cl, String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(err, true));
        int status = cl.execute(args);
        return new Result(status, out.toString(), err.toString());
    }
}
