package io.github.qualmdp.learn;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.bn.DbnLearner;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;
import java.util.function.Consumer;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.DoubleNode;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** A model read back equals the one written; each kind of fault is refused with its JSON path. */
class ModelReaderTest {
    static final ObjectMapper MAPPER = new ObjectMapper();

    @TempDir
    static Path tmp;
    static World world;
    static LearnedModel qualitative;
    static LearnedModel grid;
    static Path modelFile;
    static Path gridFile;
    static String modelText;

    @BeforeAll
    static void learnOnce() throws IOException {
        Scenario s = Scenarios.load("one-goal");
        world = new World(s);
        TransitionDataset data = Explorer.explore(world, 2_000, 40, 1, x -> { });
        LearnOptions o = LearnOptions.defaults(s.discount());
        qualitative = Learner.qualitative(data, o);
        grid = Learner.grid(data, 2.5, o);
        modelFile = tmp.resolve("model.json");
        gridFile = tmp.resolve("grid-model.json");
        ModelJson.write(qualitative, Map.of("seed", 1), modelFile, false);
        ModelJson.write(grid, Map.of(), gridFile, false);
        modelText = Files.readString(modelFile);
    }

    @Test
    void aModelReadsBackAsItWasLearned() {
        for (LearnedModel m : List.of(qualitative, grid)) {
            ModelView v = ModelJson.readView(m == grid ? gridFile : modelFile);
            assertEquals(m.kind().label(), v.kind());
            assertEquals(m.dbns().stream().map(DbnLearner.Learned::dbn).toList(), v.dbns());
            assertEquals(m.solution().states(), v.policy().states());
            for (int s = 0; s < v.policy().states(); s++) {
                assertEquals(m.solution().action(s), v.policy().solverAction(s), "state " + s);
                assertEquals(m.solution().value(s), v.valueOfState(s), "state " + s);
            }
            SplittableRandom rng = new SplittableRandom(3);
            double[] o = new double[world.schema().size()];
            for (int i = 0; i < 2_000; i++) {
                world.observe(rng.nextDouble() * 10, rng.nextDouble() * 10, o);
                assertEquals(m.act(o), v.policy().act(o));
            }
        }
    }

    /** Applies {@code change} to the model's tree, writes it and returns the reader's message. */
    static String refused(String name, Consumer<ObjectNode> change) throws IOException {
        ObjectNode o = (ObjectNode) MAPPER.readTree(modelText);
        change.accept(o);
        return refusedText(name, MAPPER.writeValueAsString(o));
    }

    static String refusedText(String name, String text) throws IOException {
        Path f = tmp.resolve(name + ".json");
        Files.writeString(f, text);
        InvalidInputException e = assertThrows(InvalidInputException.class, () -> ModelJson.readView(f), name);
        assertTrue(e.getMessage().startsWith(f + ": "), e.getMessage());
        assertFalse(e.getMessage().contains("\n") || e.getMessage().contains("Exception"), e.getMessage());
        return e.getMessage();
    }

    static void assertHas(String message, String... parts) {
        for (String p : parts) {
            assertTrue(message.contains(p), "'" + p + "' not in: " + message);
        }
    }

    static ArrayNode row(ObjectNode o, int dbn, int cpt, int row) {
        return (ArrayNode) o.get("dbns").get(dbn).get("cpts").get(cpt).get("rows").get(row);
    }

    @Test
    void probabilitiesOutsideTheUnitIntervalOrRowsThatDoNotSumToOneAreRefused() throws IOException {
        assertHas(refused("negative", o -> row(o, 1, 0, 0).set(0, DoubleNode.valueOf(-0.5))),
                "$.dbns[1].cpts[0].rows[0][0]", "outside [0, 1]");
        assertHas(refused("seven", o -> row(o, 2, 1, 0).set(0, DoubleNode.valueOf(7))),
                "$.dbns[2].cpts[1].rows[0][0]", "outside [0, 1]");
        assertHas(refused("sum", o -> {
            ArrayNode r = row(o, 0, 0, 1);
            int big = 0;
            for (int i = 1; i < r.size(); i++) {
                big = r.get(i).doubleValue() > r.get(big).doubleValue() ? i : big;
            }
            r.set(big, DoubleNode.valueOf(r.get(big).doubleValue() * 0.999));
        }), "$.dbns[0].cpts[0].rows[1]", "sum to");
        assertHas(refused("short-row", o -> row(o, 0, 1, 0).remove(0)), "$.dbns[0].cpts[1].rows[0]", "probabilities");
        assertHas(refused("rows", o -> ((ArrayNode) o.get("dbns").get(3).get("cpts").get(0).get("rows")).remove(0)),
                "$.dbns[3].cpts[0].rows", "expected");
        assertHas(refused("string-p", o -> row(o, 0, 0, 0).set(0, "0.5")), "$.dbns[0].cpts[0].rows[0][0]", "finite");
    }

    @Test
    void parentsMustBeEarlierNodesNamedOnce() throws IOException {
        assertHas(refused("unknown-parent", o -> ((ArrayNode) o.get("dbns").get(0).get("cpts").get(0).get("parents"))
                .set(0, "nowhere_t")), "$.dbns[0].cpts[0].parents[0]", "not a node before");
        assertHas(refused("later-parent", o -> ((ArrayNode) o.get("dbns").get(0).get("cpts").get(0).get("parents"))
                .set(0, "boundY_t1")), "$.dbns[0].cpts[0].parents[0]", "not a node before");
        assertHas(refused("twice", o -> {
            ArrayNode p = (ArrayNode) o.get("dbns").get(0).get("cpts").get(1).get("parents");
            p.add(p.get(0));
        }), "$.dbns[0].cpts[1].parents", "comes twice");
        assertHas(refused("nodes", o -> ((ArrayNode) o.get("dbns").get(1).get("nodes")).set(0, "P_t")),
                "$.dbns[1].nodes[0]", "Q_t");
        assertHas(refused("action", o -> ((ObjectNode) o.get("dbns").get(1)).put("action", "jump")),
                "$.dbns[1].action", "jump");
    }

    @Test
    void missingSectionsAndABogusKindAreRefused() throws IOException {
        for (String f : List.of("dbns", "qstates", "factors", "policy", "qtree", "schema", "discretizers", "kind")) {
            assertHas(refused("no-" + f, o -> o.remove(f)), "$." + f, "missing");
        }
        assertHas(refused("kind", o -> o.put("kind", "bogus")), "$.kind", "bogus");
        // format 2 is read (ranges, sparse rows): a format this build does not know is refused
        assertHas(refused("format", o -> o.put("format", "qualmdp-model/3")), "$.format");
        assertHas(refusedText("array", "[1, 2]"), "$.format", "not a qualmdp model");
        assertHas(refusedText("empty", ""), "empty file");
    }

    @Test
    void boxesOutsideTheDomainOrDisagreeingWithTheTreeAreRefused() throws IOException {
        assertHas(refused("box", o -> ((ObjectNode) o.get("qstates").get(0).get("box")).putArray("x").add(-5).add(3)),
                "$.qstates[0].box.x", "not the Q-tree leaf's box");
        assertHas(refused("leaf-box", o -> {
            JsonNode n = o.get("qtree").get("root");
            while (n.has("var")) {
                n = n.get("le");
            }
            ((ObjectNode) n.get("box")).putArray("y").add(-50).add(1e9);
        }), "$.qtree.root", "box");
        assertHas(refused("threshold", o -> ((ObjectNode) o.get("qtree").get("root")).put("threshold", 12.5)),
                "$.qtree.root.threshold", "not inside");
        assertHas(refused("infinite-threshold", o -> ((ObjectNode) o.get("qtree").get("root")).put("threshold", 1e300 * 1e300)),
                "$.qtree.root.threshold", "finite");
        assertHas(refused("no-child", o -> ((ObjectNode) o.get("qtree").get("root")).remove("gt")),
                "$.qtree.root.gt", "missing");
        assertHas(refused("domain", o -> ((ObjectNode) o.get("qtree").get("domain")).putArray("x").add(10).add(0)),
                "$.qtree.domain.x");
        assertHas(refused("qstates", o -> ((ArrayNode) o.get("qstates")).remove(0)), "$.qstates", "leaves");
        assertHas(refused("reward", o -> ((ObjectNode) o.get("qstates").get(1)).put("reward", 99)),
                "$.qstates[1].reward");
        assertHas(refused("cuts", o -> o.putArray("discretizers").addObject().put("variable", "x").putArray("cuts")
                .add(1)), "$.discretizers", "reward variable");
    }

    @Test
    void policyEntriesMustBeObjectsWithAKnownActionAndAFiniteValue() throws IOException {
        assertHas(refused("not-array", o -> o.put("policy", 3)), "$.policy", "expected an array");
        assertHas(refused("null-entry", o -> ((ArrayNode) o.get("policy")).set(2, (JsonNode) null)), "$.policy[2]",
                "expected an object");
        assertHas(refused("string-entry", o -> ((ArrayNode) o.get("policy")).set(4, "right")), "$.policy[4]",
                "expected an object");
        assertHas(refused("unknown-action", o -> ((ObjectNode) o.get("policy").get(0)).put("action", "jump")),
                "$.policy[0].action", "jump");
        assertHas(refused("number-action", o -> ((ObjectNode) o.get("policy").get(0)).put("action", 0)),
                "$.policy[0].action");
        assertHas(refused("all-null", o -> o.get("policy").forEach(e -> ((ObjectNode) e).putNull("action"))),
                "$.policy", "no entry names an action");
        assertHas(refused("value", o -> ((ObjectNode) o.get("policy").get(1)).put("value", "NaN")),
                "$.policy[1].value", "finite");
        assertHas(refused("state", o -> ((ArrayNode) o.get("policy").get(1).get("state")).set(0, "q4")),
                "$.policy[1].state[0]", "mixed-radix");
        assertHas(refused("size", o -> ((ArrayNode) o.get("policy")).remove(0)), "$.policy", "one per factored state");
    }

    @Test
    void jsonThatIsNotStrictIsRefusedWithItsLine() throws IOException {
        assertHas(refusedText("truncated", modelText.substring(0, modelText.length() / 2)), "not valid JSON", "line");
        assertHas(refusedText("trailing", modelText + "{}"), "not valid JSON");
        assertHas(refusedText("duplicate", modelText.replaceFirst("\"kind\"", "\"kind\" : \"grid\", \"kind\"")),
                "not valid JSON", "Duplicate");
        assertHas(refusedText("huge", modelText.replaceFirst("\"value\" : [-0-9.eE]+", "\"value\" : 1e400")),
                "$.policy[0].value", "finite");
        assertHas(refusedText("nan", modelText.replaceFirst("\"value\" : [-0-9.eE]+", "\"value\" : NaN")),
                "not valid JSON");
    }

    @Test
    void aPolicyWithEveryActionUndefinedCannotBeCompiled() {
        int[] none = new int[qualitative.solution().states()];
        java.util.Arrays.fill(none, io.github.qualmdp.mdp.Policy.NONE);
        assertThrows(IllegalArgumentException.class,
                () -> new CompiledPolicy(qualitative.abstraction(), List.of("right", "left", "up", "down"), none));
        int[] bad = qualitative.solution().policy().clone();
        bad[0] = 4;
        assertThrows(IllegalArgumentException.class,
                () -> new CompiledPolicy(qualitative.abstraction(), List.of("right", "left", "up", "down"), bad));
    }
}
