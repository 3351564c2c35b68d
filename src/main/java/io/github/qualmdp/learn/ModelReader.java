package io.github.qualmdp.learn;

import io.github.qualmdp.bn.Cpt;
import io.github.qualmdp.bn.Dbn;
import io.github.qualmdp.data.DiscreteVariable;
import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.Quote;
import io.github.qualmdp.mdp.Policy;
import io.github.qualmdp.qtree.Abstraction;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.Discretizer;
import io.github.qualmdp.qtree.QState;
import io.github.qualmdp.qtree.QTree;
import io.github.qualmdp.qtree.QTreeJson;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

import com.fasterxml.jackson.databind.JsonNode;

/**
 * Reads and checks a {@code model.json} document against itself: every member that {@code act},
 * {@code evaluate}, the figures or the viewer use must be present with its type and agree with the
 * rest (the schema, the Q-tree, the factors it implies, the q-state list, the DBNs' nodes, parents
 * and CPT sizes, the policy's states). CPT probabilities lie in [0, 1] and each row sums to 1 within
 * {@value #ROW_SUM_TOLERANCE}; numbers are finite; at least one policy entry names an action.
 * {@code provenance}, {@code solver} and {@code refinements} are informational and not read. The
 * first fault found is an {@link InvalidInputException} {@code "file: $.json.path: what"}.
 */
final class ModelReader {
    /** How far a CPT row's sum may be from 1. */
    static final double ROW_SUM_TOLERANCE = 1e-9;

    private final Path file;
    /** The file's format tag, {@link ModelJson#FORMAT} or {@link ModelFormats#FORMAT_RANGES}. */
    private String format;

    ModelReader(Path file) {
        this.file = file;
    }

    private InvalidInputException bad(String path, String message) {
        return new InvalidInputException(file + ": " + path + ": " + message);
    }

    private static String brief(JsonNode n) {
        return QTreeJson.brief(n);
    }

    private static String brief(String s) {
        return "'" + Quote.text(s, 40) + "'";
    }

    private JsonNode field(JsonNode o, String name, String path) {
        JsonNode n = o.get(name);
        if (n == null || n.isNull()) {
            throw bad(path + "." + name, "missing");
        }
        return n;
    }

    private JsonNode object(JsonNode o, String name, String path) {
        JsonNode n = field(o, name, path);
        if (!n.isObject()) {
            throw bad(path + "." + name, "expected an object, got " + brief(n));
        }
        return n;
    }

    private JsonNode array(JsonNode o, String name, String path) {
        JsonNode n = field(o, name, path);
        if (!n.isArray()) {
            throw bad(path + "." + name, "expected an array, got " + brief(n));
        }
        return n;
    }

    private JsonNode objectAt(JsonNode array, int i, String path) {
        JsonNode n = array.get(i);
        if (!n.isObject()) {
            throw bad(path + "[" + i + "]", "expected an object, got " + brief(n));
        }
        return n;
    }

    private String text(JsonNode n, String path) {
        if (!n.isTextual()) {
            throw bad(path, "expected a string, got " + brief(n));
        }
        return n.asText();
    }

    private String text(JsonNode o, String name, String path) {
        return text(field(o, name, path), path + "." + name);
    }

    private double finite(JsonNode n, String path) {
        if (n == null || !n.isNumber() || !Double.isFinite(n.doubleValue())) {
            throw bad(path, "expected a finite number, got " + brief(n));
        }
        return n.doubleValue();
    }

    private List<String> distinctNames(JsonNode a, String path, boolean nonEmpty) {
        if (nonEmpty && a.isEmpty()) {
            throw bad(path, "expected at least one entry, got []");
        }
        List<String> out = new ArrayList<>(a.size());
        Set<String> seen = new HashSet<>();
        for (int i = 0; i < a.size(); i++) {
            String s = text(a.get(i), path + "[" + i + "]");
            if (s.isBlank()) {
                throw bad(path + "[" + i + "]", "expected a non-blank name, got " + brief(a.get(i)));
            }
            if (!seen.add(s)) {
                throw bad(path + "[" + i + "]", brief(s) + " comes twice");
            }
            out.add(s);
        }
        return out;
    }

    /** The whole model, checked. */
    ModelView read(JsonNode o) {
        JsonNode kindNode = field(o, "kind", "$");
        String kind = text(kindNode, "$.kind");
        if (ModelKind.ofLabel(kind) == null) {
            List<String> kinds = new ArrayList<>();
            for (ModelKind k : ModelKind.values()) {
                kinds.add(k.label());
            }
            throw bad("$.kind", "expected one of " + kinds + ", got " + brief(kindNode));
        }
        format = o.get("format").asText();
        TransitionSchema schema = schema(object(o, "schema", "$"), format);
        QTree qt = QTreeJson.fromJson(object(o, "qtree", "$"), file.toString(), "$.qtree");
        ModelFormats.check(schema, qt, file.toString());
        for (int v = 0; v < qt.variables().size(); v++) {
            int i = schema.indexOf(qt.variables().get(v));
            if (i < 0 || !schema.variable(i).isNumeric()) {
                throw bad("$.qtree.variables[" + v + "]", brief(qt.variables().get(v)) + " is not a numeric variable "
                        + "of $.schema");
            }
        }
        Abstraction ab = abstraction(schema, qt, array(o, "discretizers", "$"));
        checkQStates(qt, array(o, "qstates", "$"));
        List<DiscreteVariable> factors = ab.factors();
        checkFactors(factors, array(o, "factors", "$"));
        List<Dbn> dbns = dbns(schema.actions(), factors, array(o, "dbns", "$"));
        JsonNode pol = array(o, "policy", "$");
        int[] actions = new int[checkedPolicySize(factors, pol)];
        double[] values = new double[actions.length];
        policy(schema.actions(), factors, pol, actions, values);
        CompiledPolicy p;
        try {
            p = new CompiledPolicy(ab, schema.actions(), actions);
        } catch (IllegalArgumentException e) {
            throw bad("$.policy", Quote.oneLine(e.getMessage()));
        }
        return new ModelView(kind, p, values, dbns);
    }

    private TransitionSchema schema(JsonNode s, String format) {
        JsonNode vars = array(s, "variables", "$.schema");
        if (vars.isEmpty()) {
            throw bad("$.schema.variables", "expected at least one state variable, got []");
        }
        List<StateVariable> out = new ArrayList<>();
        Set<String> names = new HashSet<>();
        for (int i = 0; i < vars.size(); i++) {
            String p = "$.schema.variables[" + i + "]";
            JsonNode v = objectAt(vars, i, "$.schema.variables");
            String name = text(v, "name", p);
            if (name.isBlank()) {
                throw bad(p + ".name", "expected a non-blank name");
            }
            if (!names.add(name)) {
                throw bad(p + ".name", brief(name) + " comes twice");
            }
            String type = text(v, "type", p);
            if (type.equals("numeric")) {
                if (v.has("values")) {
                    throw bad(p + ".values", "a numeric variable has no values");
                }
                out.add(ModelFormats.read(name, v, format, p, file.toString()));
            } else if (type.equals("nominal")) {
                out.add(StateVariable.nominal(name, distinctNames(array(v, "values", p), p + ".values", true)));
            } else {
                throw bad(p + ".type", "expected \"numeric\" or \"nominal\", got " + brief(v.get("type")));
            }
        }
        List<String> actions = distinctNames(array(s, "actions", "$.schema"), "$.schema.actions", true);
        try {
            return new TransitionSchema(out, actions);
        } catch (IllegalArgumentException e) {
            throw bad("$.schema", Quote.oneLine(e.getMessage()));
        }
    }

    private Abstraction abstraction(TransitionSchema schema, QTree qt, JsonNode disc) {
        List<Discretizer> ds = new ArrayList<>();
        for (int i = 0; i < disc.size(); i++) {
            String p = "$.discretizers[" + i + "]";
            JsonNode d = objectAt(disc, i, "$.discretizers");
            String var = text(d, "variable", p);
            JsonNode cuts = array(d, "cuts", p);
            double[] c = new double[cuts.size()];
            for (int k = 0; k < c.length; k++) {
                c[k] = finite(cuts.get(k), p + ".cuts[" + k + "]");
                if (k > 0 && !(c[k] > c[k - 1])) {
                    throw bad(p + ".cuts[" + k + "]", "cut points must increase strictly, got " + c[k - 1] + " then "
                            + c[k]);
                }
            }
            ds.add(new Discretizer(var, c));
        }
        try {
            return new Abstraction(schema, qt, ds);
        } catch (IllegalArgumentException e) {
            throw bad("$.discretizers", "does not fit the schema and Q-tree: " + Quote.oneLine(e.getMessage()));
        }
    }

    /** {@code qstates} repeats the Q-tree's leaves: same ids, names, boxes, rewards and counts. */
    private void checkQStates(QTree qt, JsonNode qs) {
        if (qs.size() != qt.size()) {
            throw bad("$.qstates", qs.size() + " q-states, the Q-tree has " + qt.size() + " leaves");
        }
        List<String> vars = qt.variables();
        for (int i = 0; i < qs.size(); i++) {
            String p = "$.qstates[" + i + "]";
            JsonNode s = objectAt(qs, i, "$.qstates");
            QState leaf = qt.state(i);
            JsonNode id = field(s, "id", p);
            if (!id.isIntegralNumber() || !id.canConvertToInt() || id.intValue() != i) {
                throw bad(p + ".id", "expected " + i + ", got " + brief(id));
            }
            String name = text(s, "name", p);
            if (!name.equals(leaf.name())) {
                throw bad(p + ".name", "expected " + brief(leaf.name()) + " (the Q-tree's leaf " + i + "), got "
                        + brief(name));
            }
            JsonNode box = object(s, "box", p);
            if (box.size() != vars.size()) {
                throw bad(p + ".box", "expected one [lo, hi] per Q-tree variable " + vars + ", got " + brief(box));
            }
            Box b = leaf.box();
            for (int v = 0; v < vars.size(); v++) {
                String bp = p + ".box." + vars.get(v);
                JsonNode iv = box.get(vars.get(v));
                if (iv == null || !iv.isArray() || iv.size() != 2) {
                    throw bad(bp, "expected [lo, hi], got " + brief(iv));
                }
                double lo = finite(iv.get(0), bp + "[0]");
                double hi = finite(iv.get(1), bp + "[1]");
                if (lo != b.lo(v) || hi != b.hi(v)) {
                    throw bad(bp, "[" + lo + ", " + hi + "] is not the Q-tree leaf's box [" + b.lo(v) + ", " + b.hi(v)
                            + "] (inside the domain [" + qt.domain().lo(v) + ", " + qt.domain().hi(v) + "])");
                }
            }
            double reward = finite(field(s, "reward", p), p + ".reward");
            double expected = Double.isNaN(leaf.reward()) ? 0 : leaf.reward();
            if (reward != expected) {
                throw bad(p + ".reward", reward + " is not the Q-tree leaf's reward " + expected);
            }
            JsonNode count = field(s, "count", p);
            if (!count.isIntegralNumber() || !count.canConvertToInt() || count.intValue() != leaf.count()) {
                throw bad(p + ".count", "expected the Q-tree leaf's count " + leaf.count() + ", got " + brief(count));
            }
        }
    }

    private void checkFactors(List<DiscreteVariable> factors, JsonNode fs) {
        if (fs.size() != factors.size()) {
            throw bad("$.factors", fs.size() + " factors, the schema, Q-tree and discretizers give " + factors.size()
                    + " (" + factors.stream().map(DiscreteVariable::name).toList() + ")");
        }
        for (int i = 0; i < fs.size(); i++) {
            String p = "$.factors[" + i + "]";
            JsonNode f = objectAt(fs, i, "$.factors");
            DiscreteVariable want = factors.get(i);
            String name = text(f, "name", p);
            if (!name.equals(want.name())) {
                throw bad(p + ".name", "expected " + brief(want.name()) + ", got " + brief(name));
            }
            JsonNode vals = array(f, "values", p);
            if (vals.size() != want.cardinality()) {
                throw bad(p + ".values", vals.size() + " values, expected " + want.cardinality() + " (from the "
                        + (i == 0 ? "Q-tree" : "schema and discretizers") + ")");
            }
            for (int k = 0; k < vals.size(); k++) {
                String v = text(vals.get(k), p + ".values[" + k + "]");
                if (!v.equals(want.values().get(k))) {
                    throw bad(p + ".values[" + k + "]", "expected " + brief(want.values().get(k)) + ", got " + brief(v));
                }
            }
        }
    }

    private List<Dbn> dbns(List<String> actions, List<DiscreteVariable> factors, JsonNode ds) {
        if (ds.size() != actions.size()) {
            throw bad("$.dbns", ds.size() + " DBNs for " + actions.size() + " actions " + actions);
        }
        int k = factors.size();
        List<DiscreteVariable> nodes = new ArrayList<>(2 * k);
        factors.forEach(f -> nodes.add(f.renamed(f.name() + StateVariable.AT_T)));
        factors.forEach(f -> nodes.add(f.renamed(f.name() + StateVariable.AT_T1)));
        Map<String, Integer> nodeIndex = new HashMap<>();
        for (int i = 0; i < nodes.size(); i++) {
            nodeIndex.put(nodes.get(i).name(), i);
        }
        List<Dbn> out = new ArrayList<>();
        for (int a = 0; a < ds.size(); a++) {
            String p = "$.dbns[" + a + "]";
            JsonNode d = objectAt(ds, a, "$.dbns");
            String action = text(d, "action", p);
            if (!action.equals(actions.get(a))) {
                throw bad(p + ".action", "expected " + brief(actions.get(a)) + " (the schema's action " + a + "), got "
                        + brief(action));
            }
            JsonNode ns = array(d, "nodes", p);
            if (ns.size() != nodes.size()) {
                throw bad(p + ".nodes", ns.size() + " nodes, expected " + nodes.size() + " (each factor at t and t+1)");
            }
            for (int i = 0; i < ns.size(); i++) {
                String n = text(ns.get(i), p + ".nodes[" + i + "]");
                if (!n.equals(nodes.get(i).name())) {
                    throw bad(p + ".nodes[" + i + "]", "expected " + brief(nodes.get(i).name()) + ", got " + brief(n));
                }
            }
            JsonNode cs = array(d, "cpts", p);
            if (cs.size() != k) {
                throw bad(p + ".cpts", cs.size() + " CPTs, expected one per t+1 node (" + k + ")");
            }
            List<Cpt> cpts = new ArrayList<>(k);
            for (int i = 0; i < k; i++) {
                cpts.add(cpt(p + ".cpts[" + i + "]", objectAt(cs, i, p + ".cpts"), k + i, nodes, nodeIndex));
            }
            try {
                out.add(new Dbn(action, nodes, k, cpts));
            } catch (IllegalArgumentException e) {
                throw bad(p, Quote.oneLine(e.getMessage()));
            }
        }
        return out;
    }

    private Cpt cpt(String p, JsonNode c, int node, List<DiscreteVariable> nodes, Map<String, Integer> nodeIndex) {
        String name = text(c, "node", p);
        if (!name.equals(nodes.get(node).name())) {
            throw bad(p + ".node", "expected " + brief(nodes.get(node).name()) + ", got " + brief(name));
        }
        JsonNode ps = array(c, "parents", p);
        int[] parents = new int[ps.size()];
        int[] cards = new int[ps.size()];
        long rows = 1;
        for (int j = 0; j < parents.length; j++) {
            String pp = p + ".parents[" + j + "]";
            String parent = text(ps.get(j), pp);
            Integer idx = nodeIndex.get(parent);
            if (idx == null || idx >= node) {
                throw bad(pp, brief(parent) + " is not a node before " + name + " in the temporal order");
            }
            for (int q = 0; q < j; q++) {
                if (parents[q] == idx) {
                    throw bad(pp, brief(parent) + " comes twice");
                }
            }
            parents[j] = idx;
            cards[j] = nodes.get(idx).cardinality();
            rows *= cards[j];
        }
        finite(field(c, "score", p), p + ".score");
        int card = nodes.get(node).cardinality();
        JsonNode rs = array(c, "rows", p);
        if (rs.size() != rows) {
            throw bad(p + ".rows", rs.size() + " rows, expected " + rows + " (one per configuration of the parents)");
        }
        Cpt.Builder table = Cpt.builder(node, parents, cards, card);
        double[] dist = new double[card];
        for (int r = 0; r < rows; r++) {
            ModelFormats.row(rs.get(r), dist, format, p + ".rows[" + r + "]", file.toString());
            double sum = 0;
            for (double x : dist) {
                sum += x;
            }
            if (Math.abs(sum - 1) > ROW_SUM_TOLERANCE) {
                throw bad(p + ".rows[" + r + "]", "probabilities sum to " + sum + ", expected 1 (within "
                        + ROW_SUM_TOLERANCE + ")");
            }
            table.addRow(dist);
        }
        return table.build();
    }

    private int checkedPolicySize(List<DiscreteVariable> factors, JsonNode pol) {
        long states = 1;
        for (DiscreteVariable f : factors) {
            states *= f.cardinality();
            if (states > Integer.MAX_VALUE) {
                break;
            }
        }
        if (pol.size() != states) {
            throw bad("$.policy", pol.size() + " entries, expected " + states + " (one per factored state: the product of "
                    + "the factors' cardinalities)");
        }
        return (int) states;
    }

    /** Reads the policy's actions and values; each entry's state must be the next in mixed-radix order. */
    private void policy(List<String> actionNames, List<DiscreteVariable> factors, JsonNode pol, int[] actions,
                        double[] values) {
        Map<String, Integer> actionIndex = new HashMap<>();
        for (int a = 0; a < actionNames.size(); a++) {
            actionIndex.put(actionNames.get(a), a);
        }
        int k = factors.size();
        int[] digit = new int[k];
        boolean any = false;
        for (int s = 0; s < actions.length; s++) {
            JsonNode e = pol.get(s);
            if (!e.isObject()) {
                throw bad("$.policy[" + s + "]", "expected an object {\"state\": [...], \"action\": ..., \"value\": ...}, "
                        + "got " + brief(e));
            }
            JsonNode st = e.get("state");
            if (st == null || !st.isArray() || st.size() != k) {
                throw bad("$.policy[" + s + "].state", "expected " + k + " factor values, got " + brief(st));
            }
            for (int f = 0; f < k; f++) {
                JsonNode v = st.get(f);
                String want = factors.get(f).values().get(digit[f]);
                if (!v.isTextual() || !v.asText().equals(want)) {
                    throw bad("$.policy[" + s + "].state[" + f + "]", "expected " + brief(want) + " (entries run in "
                            + "mixed-radix order, last factor fastest), got " + brief(v));
                }
            }
            JsonNode a = e.get("action");
            if (a == null) {
                throw bad("$.policy[" + s + "].action", "missing (null where the solver left the state out)");
            }
            if (a.isNull()) {
                actions[s] = Policy.NONE;
            } else {
                Integer i = a.isTextual() ? actionIndex.get(a.asText()) : null;
                if (i == null) {
                    throw bad("$.policy[" + s + "].action", "expected one of " + actionNames + " or null, got " + brief(a));
                }
                actions[s] = i;
                any = true;
            }
            JsonNode value = e.get("value");
            if (value == null || !value.isNumber() || !Double.isFinite(value.doubleValue())) {
                finite(value, "$.policy[" + s + "].value");
            }
            values[s] = value.doubleValue();
            for (int f = k - 1; f >= 0; f--) {
                if (++digit[f] < factors.get(f).cardinality()) {
                    break;
                }
                digit[f] = 0;
            }
        }
        if (!any) {
            throw bad("$.policy", "no entry names an action (every action is null)");
        }
    }
}
