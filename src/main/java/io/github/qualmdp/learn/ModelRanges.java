package io.github.qualmdp.learn;

import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.data.VariableRange;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.qtree.QTree;
import io.github.qualmdp.qtree.QTreeJson;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;

/**
 * The declared ranges of a model's variables in its file: a numeric variable's object in
 * {@code $.schema.variables} holds {@code "range": {"lo": LO, "hi": HI, "periodic": BOOL}} when its
 * user declared bounds or a period ({@code learn --bounds}, {@code --periodic}). A model with a range
 * is written as {@value #FORMAT_RANGES}, since a reader of {@value ModelJson#FORMAT} would not wrap a
 * periodic variable; a model without one stays {@value ModelJson#FORMAT}, byte for byte as before.
 */
final class ModelRanges {
    /** The format of a model with declared ranges. */
    static final String FORMAT_RANGES = "qualmdp-model/2";

    private ModelRanges() {
    }

    /** The format tag of a model of schema {@code s}. */
    static String format(TransitionSchema s) {
        return s.variables().stream().anyMatch(v -> v.range() != null) ? FORMAT_RANGES : ModelJson.FORMAT;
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
