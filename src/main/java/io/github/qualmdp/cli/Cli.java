package io.github.qualmdp.cli;

import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.mdp.ModelTooLargeException;

import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.util.List;

import picocli.CommandLine;

/**
 * Builds the picocli command line with its exit-code rules: 0 on success, 2 on bad input (a usage
 * error or an {@link InvalidInputException}: one line naming the file and what is wrong, no stack
 * trace), 1 on an internal error (message, and the stack trace when {@code QUALMDP_DEBUG} is set) and
 * on a request too large for the heap (an out-of-memory error or a {@link ModelTooLargeException}:
 * one line naming the request and the remedy).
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
        return commandLine(new QualmdpCommand());
    }

    /**
     * A fresh command line for {@code command} (qualmdp's, or another entry point's such as the
     * benchmarks') with qualmdp's exit-code rules and error messages.
     */
    public static CommandLine commandLine(Object command) {
        CommandLine cl = new CommandLine(command);
        cl.setExitCodeExceptionMapper(t -> t instanceof InvalidInputException ? BAD_INPUT : INTERNAL_ERROR);
        cl.setParameterExceptionHandler((ex, args) -> {
            PrintWriter err = ex.getCommandLine().getErr();
            err.println("qualmdp: " + ex.getMessage());
            CommandLine.UnmatchedArgumentException.printSuggestions(ex, err);
            err.println("Try '" + ex.getCommandLine().getCommandSpec().qualifiedName() + " --help'.");
            return BAD_INPUT;
        });
        // picocli passes Errors through: an out-of-memory becomes one line here
        cl.setExecutionStrategy(pr -> {
            try {
                return new CommandLine.RunLast().execute(pr);
            } catch (OutOfMemoryError e) {
                List<CommandLine> cls = pr.asCommandLineList();
                return outOfMemory(cls.get(cls.size() - 1));
            }
        });
        cl.setExecutionExceptionHandler((ex, c, parsed) -> {
            PrintWriter err = c.getErr();
            Throwable t = unwrap(ex);
            if (t instanceof InvalidInputException) {
                err.println("qualmdp: " + t.getMessage());
                return BAD_INPUT;
            }
            if (outOfMemory(ex) != null) {
                return outOfMemory(c);
            }
            if (t instanceof ModelTooLargeException) {
                err.println("qualmdp: " + t.getMessage());
                return INTERNAL_ERROR;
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

    private static int outOfMemory(CommandLine c) {
        try {
            io.github.qualmdp.files.RunFolder.retryUnclosed();
        } catch (RuntimeException | OutOfMemoryError e) {
            // the folder stays marked in progress; the next run clears it
        }
        c.getErr().println("qualmdp: out of memory: " + what(c) + " needs more than the Java heap of "
                + (Runtime.getRuntime().maxMemory() >> 20) + " MiB; give Java more (java -Xmx8g -jar "
                + "qualmdp.jar ...)" + less(c.getCommandSpec()));
        c.getErr().flush();
        return INTERNAL_ERROR;
    }

    /**
     * What to ask for less of after an out-of-memory error, naming only options that {@code spec}'s
     * command has (a log's {@code learn} has no {@code --transitions} or {@code --oracle-cell}).
     */
    static String less(CommandLine.Model.CommandSpec spec) {
        java.util.List<String> ways = new java.util.ArrayList<>();
        String[][] known = {
            {"--grid-cell", "a coarser --grid-cell"}, {"--oracle-cell", "a coarser --oracle-cell"},
            {"--transitions", "fewer --transitions"}, {"--grid", "--no-grid"},
            {"--j48-sample", "a smaller --j48-sample"},
        };
        for (String[] k : known) {
            if (spec.findOption(k[0]) != null) {
                ways.add(k[1]);
            }
        }
        if (spec.findOption("--data") != null) {
            ways.add("a smaller log");
        }
        return ways.isEmpty() ? "" : " or ask for less (" + String.join(", ", ways) + ")";
    }

    /** The out-of-memory error among {@code t} and its causes, or null. */
    static OutOfMemoryError outOfMemory(Throwable t) {
        for (int depth = 0; t != null && depth < 20; t = t.getCause(), depth++) {
            if (t instanceof OutOfMemoryError e) {
                return e;
            }
        }
        return null;
    }

    /** What the failed command was asked to do: its name and the options given, for the out-of-memory line. */
    private static String what(CommandLine c) {
        StringBuilder b = new StringBuilder("'" + c.getCommandSpec().qualifiedName());
        CommandLine.ParseResult pr = c.getParseResult();
        if (pr != null) {
            for (CommandLine.Model.PositionalParamSpec p : pr.matchedPositionals()) {
                b.append(' ').append(String.valueOf((Object) p.getValue()));
            }
            for (CommandLine.Model.OptionSpec o : pr.matchedOptions()) {
                Object v = o.getValue();
                if (v instanceof Boolean on) {
                    if (on || o.negatable()) {
                        b.append(' ').append(on ? o.longestName() : "--no-" + o.longestName().replaceFirst("^--", ""));
                    }
                    continue;
                }
                b.append(' ').append(o.longestName()).append(' ').append(v);
                if (v instanceof java.nio.file.Path f && java.nio.file.Files.isRegularFile(f)) {
                    try {
                        b.append(" (").append(java.nio.file.Files.size(f) >> 20).append(" MiB)");
                    } catch (java.io.IOException e) {
                        // size unknown
                    }
                }
            }
        }
        return b.append('\'').toString();
    }

    private static Throwable unwrap(Throwable t) {
        while (t.getCause() != null && (t instanceof java.util.concurrent.ExecutionException
                || t instanceof CommandLine.ExecutionException)) {
            t = t.getCause();
        }
        return t;
    }
}
