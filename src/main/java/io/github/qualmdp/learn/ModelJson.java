package io.github.qualmdp.learn;

import io.github.qualmdp.bn.Cpt;
import io.github.qualmdp.bn.DbnLearner;
import io.github.qualmdp.bn.Dbn;
import io.github.qualmdp.data.DiscreteVariable;
import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.Json;
import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.files.Provenance;
import io.github.qualmdp.files.Quote;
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
import java.util.List;
import java.util.Map;

import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.ObjectReader;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import com.fasterxml.jackson.databind.util.RawValue;

/**
 * {@code model.json} ({@code "format": "qualmdp-model/1"}, docs/architecture.md §3): the schema of the log,
 * the factors and their values, the q-states with their boxes and rewards, the Q-tree, the
 * discretizers, one DBN per action (nodes, parents, CPT rows), the policy and value of every
 * factored state (action {@code null} where the solver left the state out), the solver's
 * settings and result, and provenance. Holds no timings, so the same inputs and seed give the
 * same bytes; timings go to {@code run.json}. {@link #readView} reads a model back and checks every
 * member that a reader uses; {@link #readPolicy} gives what {@code act} needs.
 */
public final class ModelJson {
    /** The format tag of a model without declared ranges; one with them is {@code qualmdp-model/2} ({@link ModelFormats}). */
    public static final String FORMAT = "qualmdp-model/1";
    private static final ObjectMapper MAPPER = Json.MAPPER;
    private static final ObjectReader READER = Json.strictTrees();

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
        Abstraction ab = m.abstraction();
        TransitionSchema schema = ab.schema();
        String format = ModelFormats.format(schema, m.dbns());
        o.put("format", format);
        o.put("kind", m.kind().label());
        ObjectNode sch = o.putObject("schema");
        ArrayNode vars = sch.putArray("variables");
        for (StateVariable v : schema.variables()) {
            ObjectNode vn = vars.addObject();
            vn.put("name", v.name());
            if (v.isNumeric()) {
                vn.put("type", "numeric");
                ModelFormats.write(v, vn);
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
            dbns.add(dbn(l, !ModelJson.FORMAT.equals(format)));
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

    private static ObjectNode dbn(DbnLearner.Learned l, boolean sparse) {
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
            cn.putRawValue("rows", new RawValue(sparse ? ModelFormats.sparseRowsText(c) : rowsText(c)));
        }
        return o;
    }

    /**
     * The CPT's rows as the JSON text the pretty printer writes for an array of arrays of numbers
     * ({@code [ [ p, p ], [ p, p ] ]}, numbers as {@link Double#toString}), without a node per
     * number: a grid model's CPTs hold about two million.
     */
    static String rowsText(Cpt c) {
        StringBuilder b = new StringBuilder(16 + 5 * c.rows() * c.cardinality());
        b.append('[');
        for (int r = 0; r < c.rows(); r++) {
            b.append(r == 0 ? " [ " : ", [ ");
            int e = c.start(r);
            int end = c.end(r);
            for (int k = 0; k < c.cardinality(); k++) {
                if (k > 0) {
                    b.append(", ");
                }
                if (e < end && c.value(e) == k) {
                    b.append(c.probability(e++));
                } else {
                    b.append("0.0"); // Double.toString(+0.0), the entries not stored: most of a grid's rows
                }
            }
            b.append(" ]");
        }
        return b.append(" ]").toString();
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

    /**
     * Reads a model file's JSON document: strict JSON (no duplicate member, nothing after the
     * document) holding an object with {@code "format": "qualmdp-model/1"}. Checks nothing else;
     * {@link #readView} and {@link #readPolicy} check the whole model.
     *
     * @throws InvalidInputException one line naming the file and what is wrong
     */
    public static JsonNode readTree(Path file) {
        if (!Files.exists(file)) {
            throw InvalidInputException.at(file, "no such model file");
        }
        if (!Files.isRegularFile(file)) {
            throw InvalidInputException.at(file, "is not a file (expected a model.json written by run or learn)");
        }
        JsonNode o;
        try (JsonParser p = READER.createParser(file.toFile())) {
            try {
                o = READER.readTree(p);
            } catch (com.fasterxml.jackson.core.exc.StreamConstraintsException e) {
                throw InvalidInputException.at(file, "not valid JSON: " + Quote.jsonLimit(e.getOriginalMessage())
                        + " (line " + p.currentLocation().getLineNr() + ", column " + p.currentLocation().getColumnNr()
                        + ")");
            }
            if (o != null && p.nextToken() != null) {
                throw InvalidInputException.at(file, "not valid JSON: text after the end of the document (line "
                        + p.currentLocation().getLineNr() + ", column " + p.currentLocation().getColumnNr() + ")");
            }
        } catch (JsonProcessingException e) {
            throw InvalidInputException.at(file, "not valid JSON: " + jacksonMessage(e)
                    + (e.getLocation() == null ? "" : " (line " + e.getLocation().getLineNr()
                    + ", column " + e.getLocation().getColumnNr() + ")"));
        } catch (IOException e) {
            throw InvalidInputException.at(file, "cannot read: " + Quote.oneLine(String.valueOf(e.getMessage())));
        }
        if (o == null || o.isMissingNode()) {
            throw InvalidInputException.at(file, "empty file, expected a qualmdp model (\"format\": \"" + FORMAT + "\")");
        }
        JsonNode f = o.isObject() ? o.get("format") : null;
        if (f == null || !f.isTextual() || !ModelFormats.readable(f.asText())) {
            throw InvalidInputException.at(file, "$.format: not a qualmdp model (expected \"format\": \"" + FORMAT
                    + "\" or \"" + ModelFormats.FORMAT_RANGES + "\", got " + QTreeJson.brief(f) + ")");
        }
        return o;
    }

    /** Jackson's message without its own source and location (we give the file, line and column). */
    static String jacksonMessage(JsonProcessingException e) {
        String m = String.valueOf(e.getOriginalMessage());
        int at = m.indexOf(" (start marker at [Source");
        if (at >= 0) {
            m = m.substring(0, at);
        }
        return Quote.oneLine(m);
    }

    /**
     * The policy of a model file: all that {@code act} needs, after checking the whole model (DBNs
     * included, so that a corrupt file is refused whatever the caller uses).
     *
     * @throws InvalidInputException when the file is missing, not a model or inconsistent
     */
    public static CompiledPolicy readPolicy(Path file) {
        return readView(file).policy();
    }

    /**
     * A model file, checked member by member (see {@link ModelReader}): its kind, the compiled
     * policy, the value of every factored state in the policy's mixed-radix order and the DBNs.
     *
     * @throws InvalidInputException when the file is missing, not a model or inconsistent: one line
     *         {@code "file: $.json.path: what is wrong"}
     */
    public static ModelView readView(Path file) {
        return new ModelReader(file).read(readTree(file));
    }

}
