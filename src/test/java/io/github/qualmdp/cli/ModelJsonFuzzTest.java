package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.data.DiscreteVariable;
import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.learn.ModelJson;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.DoubleNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import com.fasterxml.jackson.databind.node.TextNode;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.lifecycle.AfterContainer;
import net.jqwik.api.lifecycle.BeforeContainer;

/**
 * Fuzzing {@code model.json} through {@code act}: malformed variants of one small valid model
 * (members deleted, duplicated or of the wrong type, numbers out of range, probabilities off,
 * truncated text) each end in exit 2 with one line naming the file; random byte damage ends in
 * an answer or such a refusal. Never a trace, exit 1 or a hang.
 */
class ModelJsonFuzzTest {
    static final ObjectMapper MAPPER = new ObjectMapper();
    static final String STATE = "--state=x=1.3,y=2.2,boundX=none,boundY=none";
    /** Members that no reader uses: free-form provenance, the solver's record, the split log. */
    static final Set<String> UNREAD = Set.of("provenance", "solver", "refinements");

    static Path dir;
    static Path file;
    static String text;
    static JsonNode model;
    /** Every member a reader uses, grouped by top-level section so that small sections are drawn too. */
    static List<List<List<Object>>> sections;

    @BeforeContainer
    static void writeOneSmallModel() throws IOException {
        dir = Fuzz.tempDir("model-fuzz");
        Scenario s = Scenarios.load("one-goal");
        LearnedModel m = Learner.qualitative(Explorer.explore(new World(s), 400, 40, 1, x -> { }),
                LearnOptions.defaults(s.discount()));
        for (DiscreteVariable f : m.abstraction().factors()) {
            assertTrue(f.cardinality() >= 2, "every factor has two values, so that no deletion leaves a valid model");
        }
        Path valid = dir.resolve("valid.json");
        ModelJson.write(m, Map.of("seed", 1), valid, false);
        text = Files.readString(valid);
        model = MAPPER.readTree(text);
        assertEquals(0, CliHarness.run("act", "--model", valid.toString(), STATE).status());
        file = dir.resolve("fuzzed-model.json");
        Map<String, List<List<Object>>> bySection = new LinkedHashMap<>();
        collect(model, new ArrayList<>(), bySection);
        sections = new ArrayList<>(bySection.values());
    }

    @AfterContainer
    static void removeFiles() {
        Fuzz.delete(dir);
    }

    private static void collect(JsonNode n, List<Object> path, Map<String, List<List<Object>>> out) {
        if (!path.isEmpty()) {
            String top = (String) path.get(0);
            if (UNREAD.contains(top) || path.equals(List.of("qtree", "semantics"))) {
                return;
            }
            out.computeIfAbsent(top, k -> new ArrayList<>()).add(List.copyOf(path));
        }
        if (n.isObject()) {
            for (Iterator<String> it = n.fieldNames(); it.hasNext(); ) {
                String f = it.next();
                path.add(f);
                collect(n.get(f), path, out);
                path.remove(path.size() - 1);
            }
        } else if (n.isArray()) {
            for (int i = 0; i < n.size(); i++) {
                path.add(i);
                collect(n.get(i), path, out);
                path.remove(path.size() - 1);
            }
        }
    }

    static JsonNode at(JsonNode root, List<Object> path) {
        JsonNode n = root;
        for (Object p : path) {
            n = p instanceof String s ? n.get(s) : n.get((Integer) p);
        }
        return n;
    }

    static void replace(JsonNode root, List<Object> path, JsonNode value) {
        JsonNode parent = at(root, path.subList(0, path.size() - 1));
        Object last = path.get(path.size() - 1);
        if (last instanceof String s) {
            ((ObjectNode) parent).set(s, value);
        } else {
            ((ArrayNode) parent).set((Integer) last, value);
        }
    }

    static void remove(JsonNode root, List<Object> path) {
        JsonNode parent = at(root, path.subList(0, path.size() - 1));
        Object last = path.get(path.size() - 1);
        if (last instanceof String s) {
            ((ObjectNode) parent).remove(s);
        } else {
            ((ArrayNode) parent).remove((Integer) last);
        }
    }

    static CliHarness.Result act(String content) {
        try {
            Files.writeString(file, content);
        } catch (IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
        return Fuzz.run("act", "--model", file.toString(), STATE);
    }

    static String json(JsonNode n) {
        try {
            return MAPPER.writerWithDefaultPrettyPrinter().writeValueAsString(n) + "\n";
        } catch (IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }

    /** A member a reader uses: a section, then a member within it. */
    @Provide
    Arbitrary<List<Object>> member() {
        return Arbitraries.integers().between(0, sections.size() - 1).flatMap(s -> Arbitraries.of(sections.get(s)));
    }

    @Property(tries = 250, seed = "1301")
    void aDeletedMemberIsRefused(@ForAll("member") List<Object> path) {
        JsonNode m = model.deepCopy();
        remove(m, path);
        Fuzz.assertRefused(act(json(m)), file.toString(), "deleted " + path);
    }

    enum Kind { STRING, NUMBER, BOOLEAN, NULL, OBJECT, ARRAY }

    static Kind kindOf(JsonNode n) {
        return switch (n.getNodeType()) {
            case STRING -> Kind.STRING;
            case NUMBER -> Kind.NUMBER;
            case BOOLEAN -> Kind.BOOLEAN;
            case NULL -> Kind.NULL;
            case OBJECT -> Kind.OBJECT;
            default -> Kind.ARRAY;
        };
    }

    /** Null is valid where a leaf's reward is unknown and where the solver left a state out. */
    static boolean mayBeNull(List<Object> path) {
        Object last = path.get(path.size() - 1);
        return path.get(0).equals("qtree") && "reward".equals(last) || path.get(0).equals("policy")
                && "action".equals(last);
    }

    static JsonNode valueOf(Kind k, int salt) {
        JsonNodeFactory f = JsonNodeFactory.instance;
        return switch (k) {
            case STRING -> TextNode.valueOf(salt % 3 == 0 ? "" : "zz" + salt);
            case NUMBER -> salt % 2 == 0 ? f.numberNode(salt) : DoubleNode.valueOf(salt / 7.0);
            case BOOLEAN -> f.booleanNode(salt % 2 == 0);
            case NULL -> f.nullNode();
            case OBJECT -> salt % 2 == 0 ? f.objectNode() : f.objectNode().put("zz", salt);
            case ARRAY -> salt % 2 == 0 ? f.arrayNode() : f.arrayNode().add(salt);
        };
    }

    @Property(tries = 250, seed = "1302")
    void aMemberOfAnotherTypeIsRefused(@ForAll("member") List<Object> path, @ForAll int salt) {
        JsonNode m = model.deepCopy();
        Kind was = kindOf(at(m, path));
        List<Kind> other = new ArrayList<>();
        for (Kind k : Kind.values()) {
            if (k != was && !(k == Kind.NULL && mayBeNull(path))) {
                other.add(k);
            }
        }
        Kind k = other.get(Math.floorMod(salt, other.size()));
        replace(m, path, valueOf(k, salt));
        Fuzz.assertRefused(act(json(m)), file.toString(), path + " as " + k);
    }

    /** Numbers a reader uses. */
    @Provide
    Arbitrary<List<Object>> number() {
        return Arbitraries.integers().between(0, sections.size() - 1)
                .map(s -> sections.get(s).stream().filter(p -> at(model, p).isNumber()).toList())
                .filter(l -> !l.isEmpty()).flatMap(Arbitraries::of);
    }

    @Property(tries = 250, seed = "1303")
    void aNumberOutOfRangeIsRefused(@ForAll("number") List<Object> path, @ForAll boolean infinite,
                                    @ForAll("deltas") double delta) {
        JsonNode m = model.deepCopy();
        Object last = path.get(path.size() - 1);
        boolean anyFinite = "value".equals(last) || "score".equals(last);
        String content;
        if (infinite || anyFinite) {
            replace(m, path, TextNode.valueOf("@@BIG@@"));
            content = json(m).replace("\"@@BIG@@\"", delta < 0 ? "-1e400" : "1e400");
        } else {
            replace(m, path, DoubleNode.valueOf(at(m, path).doubleValue() + delta));
            content = json(m);
        }
        Fuzz.assertRefused(act(content), file.toString(), path + (infinite || anyFinite ? " infinite" : " + " + delta));
    }

    @Provide
    Arbitrary<Double> deltas() {
        Arbitrary<Double> magnitude = Arbitraries.doubles().between(-6, 6).ofScale(3).map(e -> Math.pow(10, e));
        return Combinators.combine(magnitude, Arbitraries.of(-1.0, 1.0)).as((a, s) -> a * s);
    }

    /** A CPT entry: dbn, cpt, row, value. */
    @Provide
    Arbitrary<List<Object>> probability() {
        return Arbitraries.of(sections.stream().flatMap(List::stream)
                .filter(p -> p.size() == 7 && "rows".equals(p.get(4))).toList());
    }

    @Property(tries = 150, seed = "1304")
    void aProbabilityOffIsRefused(@ForAll("probability") List<Object> path, @ForAll("offsets") double offset) {
        JsonNode m = model.deepCopy();
        double p = at(m, path).doubleValue();
        double q = offset > 1 ? offset : offset < -1 ? offset + 1 : p + offset; // beyond [0, 1], or shifted
        replace(m, path, DoubleNode.valueOf(q));
        Fuzz.assertRefused(act(json(m)), file.toString(), path + " " + p + " -> " + q);
    }

    /** A shift of at least 1e-7 (the rows must sum to 1 within 1e-9), or a value beyond [0, 1]. */
    @Provide
    Arbitrary<Double> offsets() {
        Arbitrary<Double> shift = Arbitraries.doubles().between(-7, -0.4).ofScale(3).map(e -> Math.pow(10, e));
        Arbitrary<Double> beyond = Arbitraries.doubles().between(-6, 1).ofScale(3).map(e -> 1 + Math.pow(10, e));
        return Combinators.combine(Arbitraries.oneOf(shift, beyond), Arbitraries.of(-1.0, 1.0))
                .as((a, sign) -> a * sign);
    }

    /** Every object of the document, provenance included: a duplicated member is refused wherever it is. */
    @Provide
    Arbitrary<Integer> anyObject() {
        return Arbitraries.integers().between(0, objects(model, new ArrayList<>()).size() - 1);
    }

    static List<JsonNode> objects(JsonNode n, List<JsonNode> out) {
        if (n.isObject() && n.size() > 0) {
            out.add(n);
        }
        n.forEach(c -> objects(c, out));
        return out;
    }

    @Property(tries = 150, seed = "1305")
    void aDuplicatedMemberIsRefused(@ForAll("anyObject") int which, @ForAll int member) {
        JsonNode m = model.deepCopy();
        JsonNode target = objects(m, new ArrayList<>()).get(which);
        List<String> names = new ArrayList<>();
        target.fieldNames().forEachRemaining(names::add);
        String twice = names.get(Math.floorMod(member, names.size()));
        StringBuilder b = new StringBuilder();
        write(m, target, twice, b);
        Fuzz.assertRefused(act(b.toString()), file.toString(), "duplicated " + twice);
    }

    /** Compact JSON of {@code n} where object {@code target} lists member {@code twice} twice. */
    static void write(JsonNode n, JsonNode target, String twice, StringBuilder b) {
        if (n.isObject()) {
            b.append('{');
            boolean first = true;
            for (Iterator<Map.Entry<String, JsonNode>> it = n.fields(); it.hasNext(); ) {
                Map.Entry<String, JsonNode> e = it.next();
                int times = n == target && e.getKey().equals(twice) ? 2 : 1;
                for (int t = 0; t < times; t++) {
                    b.append(first ? "" : ",").append(TextNode.valueOf(e.getKey())).append(':');
                    write(e.getValue(), target, twice, b);
                    first = false;
                }
            }
            b.append('}');
        } else if (n.isArray()) {
            b.append('[');
            for (int i = 0; i < n.size(); i++) {
                b.append(i == 0 ? "" : ",");
                write(n.get(i), target, twice, b);
            }
            b.append(']');
        } else {
            b.append(n);
        }
    }

    @Property(tries = 150, seed = "1306")
    void aTruncatedFileIsRefused(@ForAll("cut") int length) {
        Fuzz.assertRefused(act(text.substring(0, length)), file.toString(), "first " + length + " characters");
    }

    /** A proper prefix that stops before the document's closing brace. */
    @Provide
    Arbitrary<Integer> cut() {
        return Arbitraries.integers().between(0, text.lastIndexOf('}') - 1);
    }

    @Property(tries = 150, seed = "1307")
    void randomByteDamageIsAnsweredOrRefused(@ForAll("position") int at, @ForAll byte[] bytes, @ForAll boolean over) {
        byte[] orig = text.getBytes(StandardCharsets.UTF_8);
        int n = Math.min(bytes.length, 16);
        byte[] out = new byte[orig.length + (over ? 0 : n)];
        System.arraycopy(orig, 0, out, 0, at);
        System.arraycopy(bytes, 0, out, at, Math.min(n, out.length - at));
        int rest = over ? at + n : at;
        if (rest < orig.length) {
            System.arraycopy(orig, rest, out, at + n, orig.length - rest);
        }
        try {
            Files.write(file, out);
        } catch (IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
        Fuzz.assertAnsweredOrRefused(Fuzz.run("act", "--model", file.toString(), STATE), file.toString(),
                n + " bytes at " + at);
    }

    @Provide
    Arbitrary<Integer> position() {
        return Arbitraries.integers().between(0, text.length() - 17);
    }
}
