package io.github.qualmdp.qtree;

import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.Json;
import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.files.Quote;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;

/**
 * The Q-tree as JSON ({@code qtree.json}, and the {@code qtree} member of {@code model.json}):
 * <pre>
 * {
 *   "format": "qualmdp-qtree/1",
 *   "variables": ["x", "y"],
 *   "domain": {"x": [0.0, 10.0], "y": [0.0, 10.0]},
 *   "semantics": "value <= threshold goes to le, value > threshold to gt; box (lo, hi], closed at the domain's lower bound",
 *   "root": {"var": "x", "threshold": 4.75,
 *            "le": {"id": 0, "name": "q0", "box": {"x": [0.0, 4.75], "y": [0.0, 10.0]},
 *                   "reward": 0.0, "count": 9500},
 *            "gt": { … }}
 * }
 * </pre>
 * A node with {@code var} is a split, one with {@code id} a leaf. Doubles are written by Jackson
 * in shortest round-trip form, so thresholds read back bit for bit; a reward of NaN (empty
 * q-state) is written as {@code null}. {@link #fromJson} checks the invariants of {@link QTree}.
 */
public final class QTreeJson {
    /** The format tag. */
    public static final String FORMAT = "qualmdp-qtree/1";
    private static final ObjectMapper MAPPER = Json.MAPPER;

    private QTreeJson() {
    }

    /** The JSON tree of {@code tree}. */
    public static ObjectNode toJson(QTree tree) {
        ObjectNode o = MAPPER.createObjectNode();
        o.put("format", FORMAT);
        ArrayNode vars = o.putArray("variables");
        tree.variables().forEach(vars::add);
        o.set("domain", box(tree, tree.domain()));
        o.put("semantics", "value <= threshold goes to le, value > threshold to gt; "
                + "box (lo, hi], closed at the domain's lower bound");
        o.set("root", node(tree, tree.root()));
        return o;
    }

    private static ObjectNode box(QTree tree, Box b) {
        ObjectNode o = MAPPER.createObjectNode();
        for (int v = 0; v < tree.variables().size(); v++) {
            o.putArray(tree.variables().get(v)).add(b.lo(v)).add(b.hi(v));
        }
        return o;
    }

    private static ObjectNode node(QTree tree, QNode n) {
        ObjectNode o = MAPPER.createObjectNode();
        if (n instanceof QNode.Leaf l) {
            QState s = l.state();
            o.put("id", s.id());
            o.put("name", s.name());
            o.set("box", box(tree, s.box()));
            if (Double.isNaN(s.reward())) {
                o.putNull("reward");
            } else {
                o.put("reward", s.reward());
            }
            o.put("count", s.count());
        } else {
            QNode.Split sp = (QNode.Split) n;
            o.put("var", tree.variables().get(sp.var()));
            o.put("threshold", sp.threshold());
            o.set("le", node(tree, sp.le()));
            o.set("gt", node(tree, sp.gt()));
        }
        return o;
    }

    /** The JSON text. */
    public static String toString(QTree tree) {
        try {
            return MAPPER.writeValueAsString(toJson(tree)) + "\n";
        } catch (JsonProcessingException e) {
            throw new IllegalStateException(e);
        }
    }

    /** Writes {@code qtree.json} atomically. */
    public static void write(QTree tree, Path file, boolean force) {
        OutputFiles.writeString(file, force, toString(tree));
    }

    /** Reads a Q-tree file ({@code qtree.json}). */
    public static QTree read(Path file) {
        JsonNode root;
        try {
            root = MAPPER.readTree(Files.readString(file));
        } catch (JsonProcessingException e) {
            throw InvalidInputException.at(file, "not valid JSON: "
                    + (e instanceof com.fasterxml.jackson.core.exc.StreamConstraintsException
                    ? io.github.qualmdp.files.Quote.jsonLimit(e.getOriginalMessage()) : oneLine(e.getOriginalMessage())));
        } catch (IOException e) {
            throw InvalidInputException.at(file, "cannot read: " + oneLine(String.valueOf(e.getMessage())));
        }
        return fromJson(root, file.toString());
    }

    /**
     * The Q-tree of a JSON tree as {@link #toJson} writes it.
     *
     * @param source names the input in error messages
     * @throws InvalidInputException on any missing, mistyped or inconsistent member
     */
    public static QTree fromJson(JsonNode o, String source) {
        return fromJson(o, source, "$");
    }

    /**
     * The Q-tree of a JSON tree found at {@code path} (a JSON path such as {@code $.qtree}) of
     * {@code source}. Besides the invariants of {@link QTree} it checks that every member has its
     * type (ids and counts integers, thresholds and bounds finite numbers) and that every split's
     * threshold lies inside its node's interval, so that no q-state's box is empty.
     *
     * @throws InvalidInputException {@code "source: path: what is wrong"}, one line
     */
    public static QTree fromJson(JsonNode o, String source, String path) {
        Reader r = new Reader(source);
        if (o == null || !o.isObject()) {
            throw r.bad(path, "expected the Q-tree object, got " + brief(o));
        }
        JsonNode f = o.get("format");
        if (f == null || !f.isTextual() || !FORMAT.equals(f.asText())) {
            throw r.bad(path + ".format", "expected \"" + FORMAT + "\", got " + brief(f));
        }
        JsonNode vs = r.require(o, "variables", path);
        if (!vs.isArray() || vs.isEmpty()) {
            throw r.bad(path + ".variables", "expected a non-empty array of variable names, got " + brief(vs));
        }
        List<String> vars = new ArrayList<>();
        for (int i = 0; i < vs.size(); i++) {
            JsonNode v = vs.get(i);
            if (!v.isTextual() || v.asText().isBlank()) {
                throw r.bad(path + ".variables[" + i + "]", "expected a variable name, got " + brief(v));
            }
            if (vars.contains(v.asText())) {
                throw r.bad(path + ".variables[" + i + "]", "variable '" + v.asText() + "' comes twice");
            }
            vars.add(v.asText());
        }
        Box domain = r.box(r.require(o, "domain", path), vars, path + ".domain");
        for (int v = 0; v < vars.size(); v++) {
            if (domain.lo(v) > domain.hi(v)) {
                throw r.bad(path + ".domain." + vars.get(v), "lower bound " + domain.lo(v) + " is above the upper "
                        + domain.hi(v));
            }
        }
        double[] lo = domain.lo();
        double[] hi = domain.hi();
        QNode root = r.node(r.require(o, "root", path), vars, domain, lo, hi, path + ".root");
        try {
            return new QTree(vars, domain, root);
        } catch (IllegalArgumentException e) {
            throw r.bad(path + ".root", oneLine(e.getMessage()));
        }
    }

    /** The reading state: the source's name for messages. */
    private record Reader(String source) {
        InvalidInputException bad(String path, String message) {
            return new InvalidInputException(source + ": " + path + ": " + message);
        }

        JsonNode require(JsonNode o, String name, String path) {
            JsonNode n = o.get(name);
            if (n == null || n.isNull()) {
                throw bad(path + "." + name, "missing");
            }
            return n;
        }

        double finite(JsonNode o, String name, String path) {
            JsonNode n = require(o, name, path);
            if (!n.isNumber() || !Double.isFinite(n.doubleValue())) {
                throw bad(path + "." + name, "expected a finite number, got " + brief(n));
            }
            return n.doubleValue();
        }

        int integer(JsonNode o, String name, String path) {
            JsonNode n = require(o, name, path);
            if (!n.isIntegralNumber() || !n.canConvertToInt() || n.intValue() < 0) {
                throw bad(path + "." + name, "expected a non-negative integer, got " + brief(n));
            }
            return n.intValue();
        }

        Box box(JsonNode o, List<String> vars, String path) {
            if (!o.isObject() || o.size() != vars.size()) {
                throw bad(path, "expected an object with one [lo, hi] per variable " + vars + ", got " + brief(o));
            }
            double[] lo = new double[vars.size()];
            double[] hi = new double[vars.size()];
            for (int v = 0; v < vars.size(); v++) {
                String p = path + "." + vars.get(v);
                JsonNode a = o.get(vars.get(v));
                if (a == null || !a.isArray() || a.size() != 2 || !a.get(0).isNumber() || !a.get(1).isNumber()
                        || !Double.isFinite(a.get(0).doubleValue()) || !Double.isFinite(a.get(1).doubleValue())) {
                    throw bad(p, "expected [lo, hi] (two finite numbers), got " + brief(a));
                }
                lo[v] = a.get(0).doubleValue();
                hi[v] = a.get(1).doubleValue();
            }
            return new Box(lo, hi);
        }

        /** A node whose region is {@code (lo, hi]} per variable (closed at the domain's lower bound). */
        QNode node(JsonNode o, List<String> vars, Box domain, double[] lo, double[] hi, String path) {
            if (!o.isObject()) {
                throw bad(path, "expected a split or leaf object, got " + brief(o));
            }
            if (o.has("var")) {
                JsonNode vn = require(o, "var", path);
                int v = vn.isTextual() ? vars.indexOf(vn.asText()) : -1;
                if (v < 0) {
                    throw bad(path + ".var", "expected one of " + vars + ", got " + brief(vn));
                }
                double thr = finite(o, "threshold", path);
                // both halves must be non-empty: lo < thr < hi, or thr == lo at the domain's closed lower bound
                boolean inside = thr < hi[v] && (thr > lo[v] || thr == lo[v] && lo[v] == domain.lo(v));
                if (!inside) {
                    throw bad(path + ".threshold", thr + " is not inside the node's interval of " + vars.get(v) + " "
                            + (lo[v] == domain.lo(v) ? "[" : "(") + lo[v] + ", " + hi[v] + "]");
                }
                double oldHi = hi[v];
                hi[v] = thr;
                QNode le = node(require(o, "le", path), vars, domain, lo, hi, path + ".le");
                hi[v] = oldHi;
                double oldLo = lo[v];
                lo[v] = thr;
                QNode gt = node(require(o, "gt", path), vars, domain, lo, hi, path + ".gt");
                lo[v] = oldLo;
                return new QNode.Split(v, thr, le, gt);
            }
            for (Iterator<String> it = o.fieldNames(); it.hasNext(); ) {
                String fld = it.next();
                if (!LEAF_MEMBERS.contains(fld)) {
                    throw bad(path + "." + fld, "unknown member of a leaf (expected " + LEAF_MEMBERS
                            + ", or var, threshold, le and gt for a split)");
                }
            }
            int id = integer(o, "id", path);
            JsonNode name = require(o, "name", path);
            if (!name.isTextual()) {
                throw bad(path + ".name", "expected a string, got " + brief(name));
            }
            Box box = box(require(o, "box", path), vars, path + ".box");
            JsonNode rn = o.get("reward");
            double reward;
            if (rn == null) {
                throw bad(path + ".reward", "missing");
            } else if (rn.isNull()) {
                reward = Double.NaN;
            } else if (rn.isNumber() && Double.isFinite(rn.doubleValue())) {
                reward = rn.doubleValue();
            } else {
                throw bad(path + ".reward", "expected a finite number or null, got " + brief(rn));
            }
            int count = integer(o, "count", path);
            return new QNode.Leaf(new QState(id, name.asText(), box, reward, count));
        }
    }

    private static final List<String> LEAF_MEMBERS = List.of("id", "name", "box", "reward", "count");

    /** A JSON value for a message: its text on one line, cut to 40 characters. */
    public static String brief(JsonNode n) {
        if (n == null || n.isMissingNode()) {
            return "nothing";
        }
        if (n.isNumber() && !Double.isFinite(n.doubleValue())) {
            return "a number beyond the range of a double";
        }
        return Quote.text(n.toString(), 40);
    }

    private static String oneLine(String s) {
        return Quote.oneLine(s);
    }
}
