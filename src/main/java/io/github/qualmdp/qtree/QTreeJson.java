package io.github.qualmdp.qtree;

import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.OutputFiles;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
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
    private static final ObjectMapper MAPPER = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);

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

    /** Reads a Q-tree file. */
    public static QTree read(Path file) {
        JsonNode root;
        try {
            root = MAPPER.readTree(Files.readString(file));
        } catch (IOException e) {
            if (e instanceof JsonProcessingException j) {
                throw InvalidInputException.at(file, "not valid JSON: " + j.getOriginalMessage());
            }
            throw new UncheckedIOException("cannot read " + file + ": " + e.getMessage(), e);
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
        try {
            if (o == null || !o.isObject()) {
                throw new IllegalArgumentException("expected a JSON object");
            }
            JsonNode f = o.get("format");
            if (f == null || !FORMAT.equals(f.asText())) {
                throw new IllegalArgumentException("format must be \"" + FORMAT + "\", got " + f);
            }
            List<String> vars = new ArrayList<>();
            JsonNode vs = require(o, "variables", "");
            if (!vs.isArray()) {
                throw new IllegalArgumentException("variables must be an array");
            }
            vs.forEach(v -> vars.add(v.asText()));
            Box domain = readBox(require(o, "domain", ""), vars, "domain");
            Box.domain(domain.lo(), domain.hi());
            QNode root = readNode(require(o, "root", ""), vars, "root");
            return new QTree(vars, domain, root);
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException(source + ": not a Q-tree: " + e.getMessage(), e);
        }
    }

    private static JsonNode require(JsonNode o, String name, String path) {
        JsonNode n = o.get(name);
        if (n == null || n.isNull() && !name.equals("reward")) {
            throw new IllegalArgumentException("missing member " + (path.isEmpty() ? "" : path + ".") + name);
        }
        return n;
    }

    private static double number(JsonNode o, String name, String path) {
        JsonNode n = require(o, name, path);
        if (!n.isNumber()) {
            throw new IllegalArgumentException(path + "." + name + " must be a number, got " + n);
        }
        return n.doubleValue();
    }

    private static Box readBox(JsonNode o, List<String> vars, String path) {
        if (!o.isObject() || o.size() != vars.size()) {
            throw new IllegalArgumentException(path + " must be an object with one [lo, hi] per variable " + vars);
        }
        double[] lo = new double[vars.size()];
        double[] hi = new double[vars.size()];
        for (int v = 0; v < vars.size(); v++) {
            JsonNode a = o.get(vars.get(v));
            if (a == null || !a.isArray() || a.size() != 2 || !a.get(0).isNumber() || !a.get(1).isNumber()) {
                throw new IllegalArgumentException(path + "." + vars.get(v) + " must be [lo, hi]");
            }
            lo[v] = a.get(0).doubleValue();
            hi[v] = a.get(1).doubleValue();
        }
        return new Box(lo, hi);
    }

    private static QNode readNode(JsonNode o, List<String> vars, String path) {
        if (!o.isObject()) {
            throw new IllegalArgumentException(path + " must be an object");
        }
        if (o.has("var")) {
            String name = require(o, "var", path).asText();
            int v = vars.indexOf(name);
            if (v < 0) {
                throw new IllegalArgumentException(path + ".var '" + name + "' is not among " + vars);
            }
            double thr = number(o, "threshold", path);
            return new QNode.Split(v, thr, readNode(require(o, "le", path), vars, path + ".le"),
                    readNode(require(o, "gt", path), vars, path + ".gt"));
        }
        int id = (int) number(o, "id", path);
        String name = require(o, "name", path).asText();
        Box box = readBox(require(o, "box", path), vars, path + ".box");
        JsonNode r = o.get("reward");
        double reward;
        if (r == null) {
            throw new IllegalArgumentException("missing member " + path + ".reward");
        } else if (r.isNull()) {
            reward = Double.NaN;
        } else if (r.isNumber()) {
            reward = r.doubleValue();
        } else {
            throw new IllegalArgumentException(path + ".reward must be a number or null");
        }
        int count = (int) number(o, "count", path);
        for (Iterator<String> it = o.fieldNames(); it.hasNext(); ) {
            String fld = it.next();
            if (!List.of("id", "name", "box", "reward", "count").contains(fld)) {
                throw new IllegalArgumentException(path + " has unknown member " + fld);
            }
        }
        return new QNode.Leaf(new QState(id, name, box, reward, count));
    }
}
