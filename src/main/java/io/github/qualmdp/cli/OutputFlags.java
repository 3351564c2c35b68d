package io.github.qualmdp.cli;

import io.github.qualmdp.files.Json;

import java.io.PrintWriter;

import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;

/**
 * How a command reports: {@code --json} prints one JSON document on standard output holding what
 * the text holds (and nothing else on it), {@code --quiet} drops the progress and notes on
 * standard error (errors still print). Shared by run, learn, evaluate and compare.
 */
final class OutputFlags {
    @Option(names = "--json", description = "Print the result as one JSON document on standard output instead of text.")
    boolean json;

    /** The description of {@code --quiet}, the same on every command that has it. */
    static final String QUIET = "No progress bars or lines (and no notes) on standard error.";

    @Option(names = "--quiet", description = QUIET)
    boolean quiet;

    /** The progress reporter of a command. */
    Progress progress(CommandSpec spec) {
        return Progress.of(spec.commandLine().getErr(), quiet);
    }

    /** {@code document} as strict JSON (numbers that are not finite as {@code null}), indented. */
    static String json(Object document) {
        try {
            return Json.STANDARD_OUTPUT.writeValueAsString(document) + "\n";
        } catch (com.fasterxml.jackson.core.JsonProcessingException e) {
            throw new IllegalStateException(e);
        }
    }

    /** Prints {@code document} as JSON to the command's standard output. */
    static void printJson(CommandSpec spec, Object document) {
        PrintWriter w = spec.commandLine().getOut();
        w.print(json(document));
        w.flush();
    }
}
