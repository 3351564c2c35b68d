package io.github.qualmdp.learn;

import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.files.Decimals;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.Quote;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.QTree;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * Policy queries (docs/architecture.md §3): continuous states in, the learned policy's actions out, as
 * {@code qualmdp act} answers them and as any Java caller may. A states CSV has a header that
 * names every state variable once, by base name or with the {@code _t} suffix, in any order;
 * other columns are kept as they are (RFC 4180 quotes allowed within a line); the answer repeats
 * each non-blank line with {@code ,action} added. One state may also be given as text
 * {@code VAR=VALUE,…} ({@link #parseState}).
 *
 * <p>A value is checked before it acts: a numeric one is a strict decimal ({@link Decimals}: no
 * hexadecimal, no {@code d}/{@code f} suffix, no NaN), a nominal one one of its
 * variable's values. A state outside the model's domain (the Q-tree's bounds on its variables)
 * or with an infinite value is an {@link InvalidInputException} naming the line and column,
 * unless the queries clip: then a Q-tree variable is clipped to its bounds and an infinite value
 * of a discretized variable falls in its outermost bin, and the state counts as clipped.
 * Immutable; {@link #answer} may run on several threads at once.
 */
public final class PolicyQueries {
    /** The longest line a states CSV may have, in bytes. */
    public static final int MAX_LINE = 1 << 20;
    /** The name of the column that answers add. */
    public static final String ACTION_COLUMN = "action";

    private final CompiledPolicy policy;
    private final TransitionSchema schema;
    private final boolean clip;
    /** Per schema variable: bounds (infinite for a discretized variable; unused for nominal ones). */
    private final double[] lo;
    private final double[] hi;
    private final List<Map<String, Integer>> nominal;

    /**
     * Queries of {@code policy}.
     *
     * @param clip whether states outside the domain are clipped to it (else refused)
     */
    public PolicyQueries(CompiledPolicy policy, boolean clip) {
        this.policy = policy;
        this.schema = policy.abstraction().schema();
        this.clip = clip;
        int k = schema.size();
        lo = new double[k];
        hi = new double[k];
        java.util.Arrays.fill(lo, Double.NEGATIVE_INFINITY);
        java.util.Arrays.fill(hi, Double.POSITIVE_INFINITY);
        QTree qt = policy.abstraction().qtree();
        int[] idx = qt.schemaIndex(schema);
        Box d = qt.domain();
        for (int v = 0; v < idx.length; v++) {
            lo[idx[v]] = d.lo(v);
            hi[idx[v]] = d.hi(v);
        }
        nominal = new ArrayList<>();
        for (StateVariable v : schema.variables()) {
            Map<String, Integer> m = new HashMap<>();
            for (int i = 0; i < v.values().size(); i++) {
                m.put(v.values().get(i), i);
            }
            nominal.add(m);
        }
    }

    /** The policy answered. */
    public CompiledPolicy policy() {
        return policy;
    }

    /** Whether states outside the domain are clipped rather than refused. */
    public boolean clips() {
        return clip;
    }

    /**
     * A parsed state: its values in the schema's order (nominal values as their index) and
     * whether it was clipped into the domain.
     */
    public record State(double[] values, boolean clipped) {
        public State {
            values = values.clone();
        }

        @Override
        public double[] values() {
            return values.clone();
        }
    }

    /** What {@link #answer} did: rows answered and how many of them were clipped. */
    public record Answered(long rows, long clipped) {
    }

    /** The action the policy takes in {@code state} (schema order). */
    public String action(double[] state) {
        return policy.actionNames().get(policy.act(state));
    }

    /**
     * Parses one state {@code VAR=VALUE,…} (every state variable exactly once, by base name or
     * with {@code _t}).
     *
     * @param source names the text in error messages (the CLI passes {@code --state})
     * @throws InvalidInputException {@code "source: what is wrong"}
     */
    public State parseState(String text, String source) {
        Map<Integer, String> given = new HashMap<>();
        for (String part : text.split(",", -1)) {
            int eq = part.indexOf('=');
            if (eq <= 0) {
                throw new InvalidInputException(source + ": '" + Quote.text(part, 40) + "' is not VAR=VALUE (expected "
                        + names() + ")");
            }
            String key = part.substring(0, eq).trim();
            int v = variableOf(key);
            if (v < 0) {
                throw new InvalidInputException(source + ": '" + Quote.text(key, 40) + "' is not a state variable of "
                        + "the model (expected " + names() + ")");
            }
            if (given.put(v, part.substring(eq + 1).trim()) != null) {
                throw new InvalidInputException(source + ": " + schema.variable(v).name() + " is given twice");
            }
        }
        double[] s = new double[schema.size()];
        boolean clipped = false;
        for (int v = 0; v < s.length; v++) {
            String val = given.get(v);
            if (val == null) {
                throw new InvalidInputException(source + ": no value for '" + schema.variable(v).name() + "' (expected "
                        + names() + ")");
            }
            clipped |= value(v, val, s, source, -1, 0);
        }
        return new State(s, clipped);
    }

    /** The schema variable named {@code key} (base name or {@code name_t}), or -1. */
    private int variableOf(String key) {
        int v = schema.indexOf(key);
        if (v < 0 && key.endsWith(StateVariable.AT_T)) {
            v = schema.indexOf(key.substring(0, key.length() - StateVariable.AT_T.length()));
        }
        return v;
    }

    /**
     * Stores variable {@code v}'s value {@code text} into {@code s[v]}; true when it was clipped.
     * Messages name {@code source:line: column c}, or {@code source} alone when {@code line < 0}.
     */
    boolean value(int v, String text, double[] s, String source, long line, int column) {
        StateVariable var = schema.variable(v);
        if (!var.isNumeric()) {
            Integer i = nominal.get(v).get(text);
            if (i == null) {
                throw bad(source, line, column, var.name() + " = '" + Quote.text(text, 40) + "' is not one of "
                        + var.values());
            }
            s[v] = i;
            return false;
        }
        double x = Decimals.parse(text);
        if (var.periodic() && Double.isFinite(x)) {
            x = var.range().fold(x); // an angle of 7 is the state of 7 - 2π: wrapped, never refused
        }
        if (x >= lo[v] && x <= hi[v] && Double.isFinite(x)) {
            s[v] = x;
            return false;
        }
        if (Double.isNaN(x)) {
            throw bad(source, line, column, var.name() + " = '" + Quote.text(text, 40) + "' is not a decimal number");
        }
        if (!clip) {
            String why = Double.isInfinite(x) ? "is not finite"
                    : "is outside the model's domain [" + lo[v] + ", " + hi[v] + "]";
            throw bad(source, line, column, var.name() + " = '" + Quote.text(text, 40) + "' " + why
                    + " (act --clip clips states to the domain)");
        }
        s[v] = Math.max(lo[v], Math.min(hi[v], x));
        return true;
    }

    private static InvalidInputException bad(String source, long line, int column, String message) {
        return new InvalidInputException(line < 0 ? source + ": " + message
                : source + ":" + line + ": column " + column + ": " + message);
    }

    String names() {
        return String.join(",", schema.variables().stream().map(StateVariable::name).toList());
    }

    /**
     * Answers every row of a states CSV into {@code out}: the header with {@code ,action}, then
     * each non-blank line as it was with the action added. Stops at the first fault; what was
     * written before it stays written (the CLI writes files atomically, so nothing is kept there).
     *
     * @throws InvalidInputException naming the file, line and column of the first fault
     * @throws UncheckedIOException  when the file cannot be read or {@code out} written
     */
    public Answered answer(Path csv, Writer out) {
        if (!Files.exists(csv)) {
            throw InvalidInputException.at(csv, "no such file");
        }
        if (!Files.isRegularFile(csv)) {
            throw InvalidInputException.at(csv, "is not a file (expected a CSV of states)");
        }
        try (InputStream in = Files.newInputStream(csv)) {
            return answer(in, csv.toString(), out);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + csv + ": " + e.getMessage(), e);
        }
    }

    /**
     * Answers a states CSV read from {@code in} (UTF-8, an optional byte-order mark); {@code source}
     * names it in error messages.
     */
    public Answered answer(InputStream in, String source, Writer out) {
        Lines lines = new Lines(in, source);
        try {
            return answer(lines, source, out);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write the answers to " + source + ": " + e.getMessage(), e);
        }
    }

    /**
     * A hint for a header of one column that holds another delimiter ({@code ;}, a tab, {@code |}):
     * the states are read comma-separated, which a log that {@code learn} read with another
     * delimiter is not.
     */
    private static String otherDelimiter(List<String> cols) {
        if (cols.size() != 1) {
            return "";
        }
        for (String d : List.of(";", "\t", "|")) {
            if (cols.get(0).contains(d)) {
                return "; states are read comma-separated, and this header holds " + (d.equals("\t") ? "tabs" : "'" + d + "'");
            }
        }
        return "";
    }

    /** The first line of {@code lines}, its byte-order mark dropped; refuses an empty input. */
    String header(Lines lines, String source) {
        String header = lines.next();
        if (header == null) {
            throw new InvalidInputException(source + ":1: empty file, expected a header naming " + names());
        }
        if (!header.isEmpty() && header.charAt(0) == '\uFEFF') {
            header = header.substring(1);
        }
        return header;
    }

    /**
     * The column of each state variable in a states CSV's header ({@code cols} receives the
     * header's fields): every variable once, by base name or with {@code _t}; other columns ignored.
     */
    int[] columns(String header, String source, List<String> cols) {
        if (!Fields.split(header, cols)) {
            throw new InvalidInputException(source + ":1: unterminated quote in the header");
        }
        int k = schema.size();
        int[] colOf = new int[k];
        java.util.Arrays.fill(colOf, -1);
        for (int c = 0; c < cols.size(); c++) {
            String h = cols.get(c).trim();
            if (h.equals(ACTION_COLUMN)) {
                throw new InvalidInputException(source + ":1: column " + (c + 1) + " is already named '"
                        + ACTION_COLUMN + "', the column that the answers add; rename or drop it");
            }
            int v = variableOf(h);
            if (v < 0) {
                continue;
            }
            if (colOf[v] >= 0) {
                throw new InvalidInputException(source + ":1: columns " + (colOf[v] + 1) + " and " + (c + 1)
                        + " both name state variable '" + schema.variable(v).name() + "'");
            }
            colOf[v] = c;
        }
        for (int v = 0; v < k; v++) {
            if (colOf[v] < 0) {
                throw new InvalidInputException(source + ":1: no column for state variable '"
                        + schema.variable(v).name() + "' (the header must name " + names() + ")" + otherDelimiter(cols));
            }
        }
        return colOf;
    }

    private Answered answer(Lines lines, String source, Writer out) throws IOException {
        String header = header(lines, source);
        List<String> cols = new ArrayList<>();
        int[] colOf = columns(header, source, cols);
        int k = schema.size();
        out.write(header);
        out.write(",action\n");
        int width = cols.size();
        double[] s = new double[k];
        List<String> f = new ArrayList<>(width);
        long rows = 0;
        long clipped = 0;
        String line;
        while ((line = lines.next()) != null) {
            if (line.isBlank()) {
                continue;
            }
            long no = lines.number();
            if (!Fields.split(line, f)) {
                throw new InvalidInputException(source + ":" + no + ": unterminated quote");
            }
            if (f.size() != width) {
                throw new InvalidInputException(source + ":" + no + ": " + f.size() + " fields, the header has "
                        + width);
            }
            boolean c = false;
            for (int v = 0; v < k; v++) {
                c |= value(v, f.get(colOf[v]).trim(), s, source, no, colOf[v] + 1);
            }
            rows++;
            if (c) {
                clipped++;
            }
            out.write(line);
            out.write(',');
            out.write(policy.actionNames().get(policy.act(s)));
            out.write('\n');
        }
        out.flush();
        return new Answered(rows, clipped);
    }

    /** Splits CSV lines into fields (RFC 4180 quotes within one line). */
    static final class Fields {
        private Fields() {
        }

        /** Fills {@code out} with the fields of {@code line}, quotes removed; false on an unterminated quote. */
        static boolean split(String line, List<String> out) {
            out.clear();
            int n = line.length();
            if (line.indexOf('"') < 0) {
                int from = 0;
                for (int i = 0; i < n; i++) {
                    if (line.charAt(i) == ',') {
                        out.add(line.substring(from, i));
                        from = i + 1;
                    }
                }
                out.add(line.substring(from));
                return true;
            }
            StringBuilder b = new StringBuilder();
            int i = 0;
            while (true) {
                b.setLength(0);
                while (i < n && line.charAt(i) == ' ') {
                    i++;
                }
                if (i < n && line.charAt(i) == '"') {
                    i++;
                    while (true) {
                        if (i >= n) {
                            return false;
                        }
                        char c = line.charAt(i++);
                        if (c == '"') {
                            if (i < n && line.charAt(i) == '"') {
                                b.append('"');
                                i++;
                            } else {
                                break;
                            }
                        } else {
                            b.append(c);
                        }
                    }
                    while (i < n && line.charAt(i) != ',') {
                        b.append(line.charAt(i++));
                    }
                } else {
                    while (i < n && line.charAt(i) != ',') {
                        b.append(line.charAt(i++));
                    }
                }
                out.add(b.toString());
                if (i >= n) {
                    return true;
                }
                i++; // the comma
            }
        }
    }
}
