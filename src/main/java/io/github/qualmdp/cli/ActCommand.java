package io.github.qualmdp.cli;

import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.learn.CompiledPolicy;
import io.github.qualmdp.learn.ModelJson;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;

import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code qualmdp act}: a learned model's policy on given continuous states (DESIGN.md §3). Reads
 * a CSV whose header names the state variables by base name ({@code x,y,boundX,boundY}; the
 * {@code _t} suffix is accepted; any column order; extra columns ignored) and writes the same
 * rows, in order, with an {@code action} column added; or answers one {@code --state}. Each
 * state acts through the model's Q-tree, discretizers and policy, exactly as in evaluation.
 */
@Command(name = "act", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = {"Answers a learned policy's action for continuous states.",
            "%nStates come from a CSV file whose header names the state variables (x,y,boundX,boundY, any order, "
                + "extra columns kept) or from --state x=1.2,y=3.4,boundX=none,boundY=none. The output repeats "
                + "each row with an action column added.%n"})
public final class ActCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Option(names = "--model", required = true, paramLabel = "MODEL", description = "A model.json written by run or learn.")
    Path model;

    @ArgGroup(exclusive = true, multiplicity = "1")
    Input input;

    static final class Input {
        @Option(names = "--states", paramLabel = "CSV", description = "States to answer, one per line after a header.")
        Path states;

        @Option(names = "--state", paramLabel = "VAR=VALUE,…", description = "One state, e.g. x=1.2,y=3.4,boundX=none,boundY=none.")
        String state;
    }

    @Option(names = "--out", paramLabel = "CSV", description = "Where to write the answered CSV (default: standard output).")
    Path out;

    @Option(names = "--force", description = "Overwrite an existing --out file.")
    boolean force;

    @Override
    public Integer call() {
        CompiledPolicy policy = ModelJson.readPolicy(model);
        TransitionSchema schema = policy.abstraction().schema();
        PrintWriter w = spec.commandLine().getOut();
        if (input.state != null) {
            double[] s = parseState(schema, input.state);
            w.println(policy.actionNames().get(policy.act(s)));
            w.flush();
            return 0;
        }
        if (out != null) {
            OutputFiles.checkWritable(out, force);
        }
        StringBuilder result = new StringBuilder();
        answer(policy, input.states, result);
        if (out == null) {
            w.print(result);
            w.flush();
        } else {
            OutputFiles.writeString(out, force, result.toString());
        }
        return 0;
    }

    /** Answers every row of {@code csv} into {@code result}: the input lines with {@code ,action} added. */
    static void answer(CompiledPolicy policy, Path csv, StringBuilder result) {
        TransitionSchema schema = policy.abstraction().schema();
        if (!Files.isRegularFile(csv)) {
            throw InvalidInputException.at(csv, "no such file");
        }
        try (BufferedReader in = Files.newBufferedReader(csv, StandardCharsets.UTF_8)) {
            String header = in.readLine();
            if (header == null) {
                throw InvalidInputException.at(csv, 1, "empty file, expected a header naming " + names(schema));
            }
            if (!header.isEmpty() && header.charAt(0) == '\uFEFF') {
                header = header.substring(1);
            }
            String[] cols = header.split(",", -1);
            int k = schema.size();
            int[] colOf = new int[k];
            for (int v = 0; v < k; v++) {
                colOf[v] = -1;
                StateVariable sv = schema.variable(v);
                for (int c = 0; c < cols.length; c++) {
                    String h = cols[c].trim();
                    if (h.equals(sv.name()) || h.equals(sv.atT())) {
                        colOf[v] = c;
                        break;
                    }
                }
                if (colOf[v] < 0) {
                    throw InvalidInputException.at(csv, 1, "no column for state variable '" + sv.name()
                            + "' (header must name " + names(schema) + ")");
                }
            }
            List<Map<String, Integer>> nominal = nominalIndex(schema);
            result.append(header).append(",action\n");
            double[] s = new double[k];
            String line;
            long lineNo = 1;
            while ((line = in.readLine()) != null) {
                lineNo++;
                if (line.isBlank()) {
                    continue;
                }
                String[] f = line.split(",", -1);
                for (int v = 0; v < k; v++) {
                    if (colOf[v] >= f.length) {
                        throw InvalidInputException.at(csv, lineNo, "row has " + f.length + " fields, no value for "
                                + schema.variable(v).name());
                    }
                    s[v] = value(schema.variable(v), nominal.get(v), f[colOf[v]].trim(), csv, lineNo);
                }
                result.append(line).append(',').append(policy.actionNames().get(policy.act(s))).append('\n');
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + csv + ": " + e.getMessage(), e);
        }
    }

    private static List<Map<String, Integer>> nominalIndex(TransitionSchema schema) {
        List<Map<String, Integer>> out = new ArrayList<>();
        for (StateVariable v : schema.variables()) {
            Map<String, Integer> m = new HashMap<>();
            for (int i = 0; i < v.values().size(); i++) {
                m.put(v.values().get(i), i);
            }
            out.add(m);
        }
        return out;
    }

    private static double value(StateVariable v, Map<String, Integer> nominal, String text, Path file, long line) {
        if (v.isNumeric()) {
            try {
                double d = Double.parseDouble(text);
                if (Double.isNaN(d)) {
                    throw new NumberFormatException();
                }
                return d;
            } catch (NumberFormatException e) {
                String where = file == null ? "--state" : file + ":" + line;
                throw new InvalidInputException(where + ": " + v.name() + " = '" + text + "' is not a number");
            }
        }
        Integer i = nominal.get(text);
        if (i == null) {
            String where = file == null ? "--state" : file + ":" + line;
            throw new InvalidInputException(where + ": " + v.name() + " = '" + text + "' is not one of " + v.values());
        }
        return i;
    }

    private static double[] parseState(TransitionSchema schema, String text) {
        Map<String, String> kv = new HashMap<>();
        for (String part : text.split(",")) {
            int eq = part.indexOf('=');
            if (eq <= 0) {
                throw new InvalidInputException("--state: '" + part + "' is not VAR=VALUE");
            }
            String key = part.substring(0, eq).trim();
            if (key.endsWith(StateVariable.AT_T)) {
                key = key.substring(0, key.length() - StateVariable.AT_T.length());
            }
            kv.put(key, part.substring(eq + 1).trim());
        }
        List<Map<String, Integer>> nominal = nominalIndex(schema);
        double[] s = new double[schema.size()];
        for (int v = 0; v < s.length; v++) {
            String val = kv.get(schema.variable(v).name());
            if (val == null) {
                throw new InvalidInputException("--state: no value for '" + schema.variable(v).name() + "' (expected "
                        + names(schema) + ")");
            }
            s[v] = value(schema.variable(v), nominal.get(v), val, null, 0);
        }
        return s;
    }

    private static String names(TransitionSchema schema) {
        return String.join(",", schema.variables().stream().map(StateVariable::name).toList());
    }
}
