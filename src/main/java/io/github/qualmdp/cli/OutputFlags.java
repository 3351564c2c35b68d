package io.github.qualmdp.cli;

import java.io.PrintWriter;

import picocli.CommandLine.Mixin;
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

    /** The description of {@code --quiet} ({@link QuietFlag#DESCRIPTION}). */
    static final String QUIET = QuietFlag.DESCRIPTION;

    @Mixin
    QuietFlag quiet = new QuietFlag();

    /** The progress reporter of a command. */
    Progress progress(CommandSpec spec) {
        return quiet.progress(spec);
    }

    /** Writes a number that is not finite (a score without a spread, NaN) as {@code null}: strict JSON. */
    private static final class FiniteOrNull extends com.fasterxml.jackson.databind.JsonSerializer<Double> {
        @Override
        public void serialize(Double v, com.fasterxml.jackson.core.JsonGenerator g,
                              com.fasterxml.jackson.databind.SerializerProvider p) throws java.io.IOException {
            if (v == null || !Double.isFinite(v)) {
                g.writeNull();
            } else {
                g.writeNumber(v);
            }
        }
    }

    private static final com.fasterxml.jackson.databind.ObjectMapper MAPPER =
            com.fasterxml.jackson.databind.json.JsonMapper.builder()
                    .enable(com.fasterxml.jackson.databind.SerializationFeature.INDENT_OUTPUT)
                    .addModule(new com.fasterxml.jackson.databind.module.SimpleModule()
                            .addSerializer(Double.class, new FiniteOrNull())
                            .addSerializer(double.class, new FiniteOrNull()))
                    .build();

    /** {@code document} as strict JSON (numbers that are not finite as {@code null}), indented. */
    static String json(Object document) {
        try {
            return MAPPER.writeValueAsString(document) + "\n";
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
