package io.github.qualmdp.learn;

import io.github.qualmdp.bn.Cpt;
import io.github.qualmdp.bn.DbnLearner;
import io.github.qualmdp.bn.Dbn;
import io.github.qualmdp.data.DiscreteVariable;
import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.files.Provenance;
import io.github.qualmdp.mdp.Policy;
import io.github.qualmdp.mdp.Solution;
import io.github.qualmdp.mdp.ValueIterationOptions;
import io.github.qualmdp.qtree.Abstraction;

import io.github.qualmdp.qtree.Discretizer;
import io.github.qualmdp.qtree.QState;
import io.github.qualmdp.qtree.QTree;
import io.github.qualmdp.qtree.QTreeJson;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;

/**
 * {@code model.json} ({@code "format": "qualmdp-model/1"}, DESIGN.md §3): the schema of the log,
 * the factors and their values, the q-states with their boxes and rewards, the Q-tree, the
 * discretizers, one DBN per action (nodes, parents, CPT rows), the policy and value of every
 * factored state (action {@code null} where the solver left the state out), the solver's
 * settings and result, and provenance. Holds no timings, so the same inputs and seed give the
 * same bytes; timings go to {@code run.json}. {@link #readPolicy} restores what {@code act} needs.
 */
public final class ModelJson {
    /** The format tag. */
    public static final String FORMAT = "qualmdp-model/1";
    private static final ObjectMapper MAPPER = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);

    private ModelJson() {
    }

    /** The JSON document of {@code m}; {@code provenance} entries are copied in as given. */
    public static ObjectNode toJson(LearnedModel m, Map<String, Object> provenance) {
        return toJson(m, provenance, List.of());
    }

    /**
     * The document of {@code m} with an optional {@code "refinements"} array (one object per split
     * of a refined model, written as given, after {@code qtree}); omitted when empty. Readers
     * ignore it: the Q-tree already holds every split.
     */
    public static ObjectNode toJson(LearnedModel m, Map<String, Object> provenance,
                                    List<Map<String, Object>> refinements) {
        return document(m, provenance, refinements);
    }

    /** The document of {@code m} with its typed provenance and refinements (see {@link #toJson(LearnedModel, Map, List)}). */
    public static ObjectNode toJson(LearnedModel m, Provenance provenance, List<Map<String, Object>> refinements) {
        return document(m, provenance, refinements);
    }

    /** Writes a model file with its typed provenance and {@code refinements} (none: an empty list), atomically. */
    public static void write(LearnedModel m, Provenance provenance, List<Map<String, Object>> refinements,
                             Path file, boolean force) {
        OutputFiles.writeString(file, force, toString(document(m, provenance, refinements)));
    }

    private static ObjectNode document(LearnedModel m, Object provenance, List<Map<String, Object>> refinements) {
        ObjectNode o = MAPPER.createObjectNode();
        o.put("format", FORMAT);
        o.put("kind", m.kind().label());
        Abstraction ab = m.abstraction();
        TransitionSchema schema = ab.schema();
        ObjectNode sch = o.putObject("schema");
        ArrayNode vars = sch.putArray("variables");
        for (StateVariable v : schema.variables()) {
            ObjectNode vn = vars.addObject();
            vn.put("name", v.name());
            if (v.isNumeric()) {
                vn.put("type", "numeric");
            } else {
                vn.put("type", "nominal");
                ArrayNode vals = vn.putArray("values");
                v.values().forEach(vals::add);
            }
        }
        ArrayNode acts = sch.putArray("actions");
        schema.actions().forEach(acts::add);
        ArrayNode factors = o.putArray("factors");
        for (DiscreteVariable f : ab.factors()) {
            ObjectNode fn = factors.addObject();
            fn.put("name", f.name());
            ArrayNode vals = fn.putArray("values");
            f.values().forEach(vals::add);
        }
        QTree qt = ab.qtree();
        ArrayNode qs = o.putArray("qstates");
        for (QState s : qt.states()) {
            ObjectNode sn = qs.addObject();
            sn.put("id", s.id());
            sn.put("name", s.name());
            ObjectNode box = sn.putObject("box");
            for (int v = 0; v < qt.variables().size(); v++) {
                ArrayNode iv = box.putArray(qt.variables().get(v));
                iv.add(s.box().lo(v));
                iv.add(s.box().hi(v));
            }
            sn.put("reward", finite(s.reward()));
            sn.put("count", s.count());
        }
        o.set("qtree", QTreeJson.toJson(qt));
        if (refinements != null && !refinements.isEmpty()) {
            o.set("refinements", MAPPER.valueToTree(refinements));
        }
        ArrayNode disc = o.putArray("discretizers");
        for (Discretizer d : ab.discretizers()) {
            ObjectNode dn = disc.addObject();
            dn.put("variable", d.variable());
            ArrayNode cuts = dn.putArray("cuts");
            for (double c : d.cuts()) {
                cuts.add(c);
            }
        }
        ArrayNode dbns = o.putArray("dbns");
        for (DbnLearner.Learned l : m.dbns()) {
            dbns.add(dbn(l));
        }
        Solution sol = m.solution();
        ArrayNode pol = o.putArray("policy");
        int[] radix = ab.factors().stream().mapToInt(DiscreteVariable::cardinality).toArray();
        int[] value = new int[radix.length];
        for (int s = 0; s < sol.states(); s++) {
            ObjectNode pn = pol.addObject();
            ArrayNode st = pn.putArray("state");
            for (int f = 0; f < radix.length; f++) {
                st.add(ab.factors().get(f).values().get(value[f]));
            }
            int a = sol.action(s);
            if (a == Policy.NONE) {
                pn.putNull("action");
            } else {
                pn.put("action", schema.actions().get(a));
            }
            pn.put("value", sol.value(s));
            for (int f = radix.length - 1; f >= 0; f--) {
                if (++value[f] < radix[f]) {
                    break;
                }
                value[f] = 0;
            }
        }
        ObjectNode solver = o.putObject("solver");
        ValueIterationOptions vo = m.options().solver();
        solver.put("algorithm", "value iteration");
        solver.put("gamma", vo.gamma());
        solver.put("epsilon", vo.epsilon());
        solver.put("maxIterations", vo.maxIterations());
        solver.put("sweep", vo.sweep().name().toLowerCase(java.util.Locale.ROOT));
        solver.put("iterations", sol.iterations());
        solver.put("residual", sol.residual());
        solver.put("states", m.states());
        solver.put("factoredStates", m.mdp().stateCount());
        solver.put("nonZeros", m.nonZeros());
        o.set("provenance", MAPPER.valueToTree(provenance));
        return o;
    }

    private static double finite(double d) {
        return Double.isFinite(d) ? d : 0;
    }

    private static ObjectNode dbn(DbnLearner.Learned l) {
        Dbn d = l.dbn();
        ObjectNode o = MAPPER.createObjectNode();
        o.put("action", d.action());
        ArrayNode nodes = o.putArray("nodes");
        d.nodes().forEach(v -> nodes.add(v.name()));
        ArrayNode cpts = o.putArray("cpts");
        for (int i = 0; i < d.sliceSize(); i++) {
            Cpt c = d.cptOf(i);
            ObjectNode cn = cpts.addObject();
            cn.put("node", d.nodes().get(c.node()).name());
            ArrayNode ps = cn.putArray("parents");
            for (int p : c.parents()) {
                ps.add(d.nodes().get(p).name());
            }
            cn.put("score", l.structure().nodeScore(c.node()));
            ArrayNode rows = cn.putArray("rows");
            for (int r = 0; r < c.rows(); r++) {
                ArrayNode row = rows.addArray();
                for (int k = 0; k < c.cardinality(); k++) {
                    row.add(c.p(r, k));
                }
            }
        }
        return o;
    }

    /** The document as text, as written to disk. */
    public static String toString(ObjectNode o) {
        try {
            return MAPPER.writeValueAsString(o) + "\n";
        } catch (JsonProcessingException e) {
            throw new IllegalStateException(e);
        }
    }

    /** Writes a model file with its {@code refinements} (see {@link #toJson(LearnedModel, Map, List)}). */
    public static void write(LearnedModel m, Map<String, Object> provenance, List<Map<String, Object>> refinements,
                             Path file, boolean force) {
        OutputFiles.writeString(file, force, toString(toJson(m, provenance, refinements)));
    }

    /** Writes {@code model.json} atomically. */
    public static void write(LearnedModel m, Map<String, Object> provenance, Path file, boolean force) {
        OutputFiles.writeString(file, force, toString(toJson(m, provenance)));
    }

    /** Reads a model file's JSON document. */
    public static JsonNode readTree(Path file) {
        if (!Files.isRegularFile(file)) {
            throw InvalidInputException.at(file, "no such model file");
        }
        JsonNode o;
        try {
            o = MAPPER.readTree(file.toFile());
        } catch (JsonProcessingException e) {
            throw InvalidInputException.at(file, "not valid JSON: " + e.getOriginalMessage()
                    + (e.getLocation() == null ? "" : " (line " + e.getLocation().getLineNr()
                    + ", column " + e.getLocation().getColumnNr() + ")"));
        } catch (IOException e) {
            throw InvalidInputException.at(file, "cannot read: " + e.getMessage());
        }
        if (o == null || !o.isObject() || !FORMAT.equals(o.path("format").asText())) {
            throw InvalidInputException.at(file, "not a qualmdp model (expected \"format\": \"" + FORMAT + "\")");
        }
        return o;
    }

    /** The schema, abstraction and policy of a model file: all that {@code act} needs. */
    public static CompiledPolicy readPolicy(Path file) {
        return compile(readTree(file), file);
    }

    /**
     * A model file for reading (figures, viewer): its kind, the compiled policy and the value of
     * every factored state in the policy's mixed-radix order.
     *
     * @throws InvalidInputException when the file is missing, not a model or inconsistent
     */
    public static ModelView readView(Path file) {
        JsonNode o = readTree(file);
        CompiledPolicy p = compile(o, file);
        JsonNode pol = o.get("policy");
        double[] values = new double[pol.size()];
        for (int s = 0; s < values.length; s++) {
            JsonNode v = pol.get(s).get("value");
            if (v == null || !v.isNumber()) {
                throw InvalidInputException.at(file, "inconsistent model: policy entry " + s + " has no numeric value");
            }
            values[s] = v.asDouble();
        }
        return new ModelView(o.path("kind").asText("model"), p, values);
    }

    private static CompiledPolicy compile(JsonNode o, Path file) {
        try {
            TransitionSchema schema = schema(o.get("schema"));
            QTree qt = QTreeJson.fromJson(o.get("qtree"), file + " (qtree)");
            List<Discretizer> ds = new ArrayList<>();
            for (JsonNode d : req(o, "discretizers")) {
                JsonNode cuts = req(d, "cuts");
                double[] c = new double[cuts.size()];
                for (int i = 0; i < c.length; i++) {
                    c[i] = cuts.get(i).asDouble();
                }
                ds.add(new Discretizer(req(d, "variable").asText(), c));
            }
            Abstraction ab = new Abstraction(schema, qt, ds);
            JsonNode pol = req(o, "policy");
            int[] actions = new int[pol.size()];
            for (int s = 0; s < actions.length; s++) {
                JsonNode a = pol.get(s).get("action");
                if (a == null || a.isNull()) {
                    actions[s] = Policy.NONE;
                } else {
                    actions[s] = schema.actionIndex(a.asText());
                    if (actions[s] < 0) {
                        throw new IllegalArgumentException("policy entry " + s + " names unknown action " + a);
                    }
                }
            }
            return new CompiledPolicy(ab, schema.actions(), actions);
        } catch (InvalidInputException e) {
            throw e;
        } catch (RuntimeException e) {
            throw InvalidInputException.at(file, "inconsistent model: " + e.getMessage());
        }
    }

    private static TransitionSchema schema(JsonNode s) {
        List<StateVariable> vars = new ArrayList<>();
        for (JsonNode v : req(s, "variables")) {
            String name = req(v, "name").asText();
            if ("numeric".equals(req(v, "type").asText())) {
                vars.add(StateVariable.numeric(name));
            } else {
                List<String> vals = new ArrayList<>();
                req(v, "values").forEach(x -> vals.add(x.asText()));
                vars.add(StateVariable.nominal(name, vals));
            }
        }
        List<String> actions = new ArrayList<>();
        req(s, "actions").forEach(a -> actions.add(a.asText()));
        return new TransitionSchema(vars, actions);
    }

    private static JsonNode req(JsonNode o, String field) {
        JsonNode v = o == null ? null : o.get(field);
        if (v == null || v.isNull()) {
            throw new IllegalArgumentException("missing field '" + field + "'");
        }
        return v;
    }

}
