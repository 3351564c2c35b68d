package io.github.qualmdp.cli;

import io.github.qualmdp.files.InvalidInputException;

import java.io.PrintWriter;
import java.io.UncheckedIOException;

import picocli.CommandLine;

/**
 * Builds the picocli command line with its exit-code rules: 0 on success, 2 on bad input (a usage
 * error or an {@link InvalidInputException}: one line naming the file and what is wrong, no stack
 * trace), 1 on an internal error (message, and the stack trace when {@code QUALMDP_DEBUG} is set).
 */
public final class Cli {
    /** Exit status for bad input. */
    public static final int BAD_INPUT = 2;
    /** Exit status for an internal error. */
    public static final int INTERNAL_ERROR = 1;

    private Cli() {
    }

    /** A fresh command line for {@link QualmdpCommand}. */
    public static CommandLine commandLine() {
        CommandLine cl = new CommandLine(new QualmdpCommand());
        cl.setExitCodeExceptionMapper(t -> t instanceof InvalidInputException ? BAD_INPUT : INTERNAL_ERROR);
        cl.setParameterExceptionHandler((ex, args) -> {
            PrintWriter err = ex.getCommandLine().getErr();
            err.println("qualmdp: " + ex.getMessage());
            CommandLine.UnmatchedArgumentException.printSuggestions(ex, err);
            err.println("Try '" + ex.getCommandLine().getCommandSpec().qualifiedName() + " --help'.");
            return BAD_INPUT;
        });
        cl.setExecutionExceptionHandler((ex, c, parsed) -> {
            PrintWriter err = c.getErr();
            Throwable t = unwrap(ex);
            if (t instanceof InvalidInputException) {
                err.println("qualmdp: " + t.getMessage());
                return BAD_INPUT;
            }
            if (t instanceof UncheckedIOException && t.getMessage() != null) {
                err.println("qualmdp: " + t.getMessage());
            } else {
                err.println("qualmdp: internal error: " + t);
            }
            if (System.getenv("QUALMDP_DEBUG") != null) {
                t.printStackTrace(err);
            } else {
                err.println("(set QUALMDP_DEBUG=1 for the stack trace)");
            }
            return INTERNAL_ERROR;
        });
        return cl;
    }

    private static Throwable unwrap(Throwable t) {
        while (t.getCause() != null && (t instanceof java.util.concurrent.ExecutionException
                || t instanceof CommandLine.ExecutionException)) {
            t = t.getCause();
        }
        return t;
    }
}
