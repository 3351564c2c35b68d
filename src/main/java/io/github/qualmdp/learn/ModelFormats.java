package io.github.qualmdp.learn;

import io.github.qualmdp.bn.Cpt;
import io.github.qualmdp.bn.DbnLearner;
import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.data.VariableRange;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.qtree.QTree;
import io.github.qualmdp.qtree.QTreeJson;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;

import java.util.List;

/**
 * What format {@value #FORMAT_RANGES} of a model file adds to {@value ModelJson#FORMAT}: the
 * declared ranges of its variables, and CPT rows that keep their non-zero entries only.
 * A numeric variable's object in {@code $.schema.variables} holds
 * {@code "range": {"lo": LO, "hi": HI, "periodic": BOOL}} when its user declared bounds or a period
 * ({@code learn --bounds}, {@code --periodic}); a CPT row is {@code {"at": [value, …], "p": [p, …]}},
 * the values in increasing order. A model is written as {@value #FORMAT_RANGES} when it has a range
 * (a reader of format 1 would not wrap a periodic variable) or when its CPTs hold more than
 * {@value #SPARSE_ABOVE} entries written out (the 3,530 q-states of a smooth reward's tree: 190 MB of
 * zeros, which no reader holds in 1 GB); any other model stays {@value ModelJson#FORMAT}, byte for
 * byte as before. Readers read both.
 */
final class ModelFormats {
    /** The format of a model with declared ranges or sparse CPT rows. */
    static final String FORMAT_RANGES = "qualmdp-model/2";

    /**
     * The CPT entries (rows x values, summed over the DBNs) above which rows are written sparse:
     * 16 million, about 130 MB of text. A robot's grid of 0.25 m over 10 m (1,600 cells, 4 actions)
     * has 10 million and stays format 1, byte for byte; the paper's model of a 100,000-row pendulum
     * log (3,530 q-states, 3 actions) has 37 million: 191 MB dense, 4.5 MB sparse.
     */
    static final long SPARSE_ABOVE = 16_000_000;

    private ModelFormats() {
    }

    /** The format tag of a model of schema {@code s} and DBNs {@code dbns}. */
    static String format(TransitionSchema s, List<DbnLearner.Learned> dbns) {
        if (s.variables().stream().anyMatch(v -> v.range() != null)) {
            return FORMAT_RANGES;
        }
        long entries = 0;
        for (DbnLearner.Learned l : dbns) {
            for (int i = 0; i < l.dbn().sliceSize(); i++) {
                Cpt c = l.dbn().cptOf(i);
                entries += (long) c.rows() * c.cardinality();
            }
        }
        return entries > SPARSE_ABOVE ? FORMAT_RANGES : ModelJson.FORMAT;
    }

    /** The CPT's rows as sparse JSON text, {@code [ {"at": [v, …], "p": [p, …]}, … ]}. */
    static String sparseRowsText(Cpt c) {
        StringBuilder b = new StringBuilder(16 + 24 * c.rows());
        b.append('[');
        for (int r = 0; r < c.rows(); r++) {
            b.append(r == 0 ? " {" : ", {").append("\"at\": [");
            for (int e = c.start(r); e < c.end(r); e++) {
                b.append(e == c.start(r) ? "" : ", ").append(c.value(e));
            }
            b.append("], \"p\": [");
            for (int e = c.start(r); e < c.end(r); e++) {
                b.append(e == c.start(r) ? "" : ", ").append(c.probability(e));
            }
            b.append("]}");
        }
        return b.append(" ]").toString();
    }

    /**
     * One CPT row read into {@code dist} (every entry set): a dense array of {@code dist.length}
     * probabilities, or in format {@value #FORMAT_RANGES} a sparse object; each probability in
     * [0, 1], a sparse row's values distinct, increasing, in range. The sum is the caller's check.
     *
     * @param path the row's JSON path, for messages
     */
    static void row(JsonNode row, double[] dist, String format, String path, String file) {
        int card = dist.length;
        if (row.isObject() && FORMAT_RANGES.equals(format)) {
            JsonNode at = row.get("at");
            JsonNode ps = row.get("p");
            if (at == null || !at.isArray() || ps == null || !ps.isArray() || at.size() != ps.size() || row.size() != 2) {
                throw bad(file, path, "expected {\"at\": [values], \"p\": [probabilities]} of one length, got "
                        + QTreeJson.brief(row));
            }
            java.util.Arrays.fill(dist, 0);
            int last = -1;
            for (int i = 0; i < at.size(); i++) {
                JsonNode v = at.get(i);
                if (!v.isInt() || v.intValue() <= last || v.intValue() >= card) {
                    throw bad(file, path + ".at[" + i + "]", "expected a value index above " + last + " and below "
                            + card + ", got " + QTreeJson.brief(v));
                }
                last = v.intValue();
                dist[last] = probability(ps.get(i), file, path + ".p[" + i + "]");
            }
            return;
        }
        if (!row.isArray() || row.size() != card) {
            throw bad(file, path, "expected " + card + " probabilities (one per value)" + (FORMAT_RANGES.equals(format)
                    ? " or {\"at\", \"p\"}" : "") + ", got " + QTreeJson.brief(row));
        }
        for (int v = 0; v < card; v++) {
            dist[v] = probability(row.get(v), file, path + "[" + v + "]");
        }
    }

    private static double probability(JsonNode e, String file, String path) {
        double x = number(e, file, path);
        if (!(x >= 0 && x <= 1)) {
            throw bad(file, path, "probability " + x + " is outside [0, 1]");
        }
        return x;
    }

    /** Whether {@code tag} is a model format this build reads. */
    static boolean readable(String tag) {
        return ModelJson.FORMAT.equals(tag) || FORMAT_RANGES.equals(tag);
    }

    /** Writes {@code v}'s range, if it has one, into its variable object {@code vn}. */
    static void write(StateVariable v, ObjectNode vn) {
        VariableRange r = v.range();
        if (r == null) {
            return;
        }
        ObjectNode rn = vn.putObject("range");
        rn.put("lo", r.lo());
        rn.put("hi", r.hi());
        rn.put("periodic", r.periodic());
    }

    /**
     * The numeric variable {@code name} with the range of its object {@code v}, if any; checked as
     * hostile input: a range only in format {@value #FORMAT_RANGES}, an object of finite
     * {@code lo < hi} and a boolean {@code periodic}, nothing else in it.
     *
     * @param path the variable's JSON path, for messages
     * @param file the model file, for messages
     */
    static StateVariable read(String name, JsonNode v, String format, String path, String file) {
        JsonNode r = v.get("range");
        if (r == null) {
            return StateVariable.numeric(name);
        }
        String p = path + ".range";
        if (!FORMAT_RANGES.equals(format)) {
            throw bad(file, p, "a declared range needs \"format\": \"" + FORMAT_RANGES + "\", the file is " + format);
        }
        if (!r.isObject()) {
            throw bad(file, p, "expected an object {\"lo\", \"hi\", \"periodic\"}, got " + QTreeJson.brief(r));
        }
        var names = r.fieldNames();
        while (names.hasNext()) {
            String f = names.next();
            if (!f.equals("lo") && !f.equals("hi") && !f.equals("periodic")) {
                throw bad(file, p + "." + f, "unknown member (a range has lo, hi and periodic)");
            }
        }
        double lo = number(r.get("lo"), file, p + ".lo");
        double hi = number(r.get("hi"), file, p + ".hi");
        JsonNode per = r.get("periodic");
        if (per == null || !per.isBoolean()) {
            throw bad(file, p + ".periodic", "expected true or false, got " + QTreeJson.brief(per));
        }
        if (!(hi > lo)) {
            throw bad(file, p, "expected lo < hi, got " + lo + " and " + hi);
        }
        return StateVariable.numeric(name).withRange(new VariableRange(lo, hi, per.booleanValue()));
    }

    /** Refuses a declared range that is not the Q-tree's domain on its variable (as {@code learn} writes it). */
    static void check(TransitionSchema schema, QTree qt, String file) {
        for (int v = 0; v < qt.variables().size(); v++) {
            int i = schema.indexOf(qt.variables().get(v));
            VariableRange r = i < 0 ? null : schema.variable(i).range();
            if (r != null && (qt.domain().lo(v) != r.lo() || qt.domain().hi(v) != r.hi())) {
                throw bad(file, "$.schema.variables[" + i + "].range", "[" + r.lo() + ", " + r.hi() + "] is not the "
                        + "Q-tree's domain on '" + qt.variables().get(v) + "', [" + qt.domain().lo(v) + ", "
                        + qt.domain().hi(v) + "]");
            }
        }
    }

    private static double number(JsonNode n, String file, String path) {
        if (n == null || !n.isNumber() || !Double.isFinite(n.doubleValue())) {
            throw bad(file, path, "expected a finite number, got " + QTreeJson.brief(n));
        }
        return n.doubleValue();
    }

    private static InvalidInputException bad(String file, String path, String message) {
        return new InvalidInputException(file + ": " + path + ": " + message);
    }
}
