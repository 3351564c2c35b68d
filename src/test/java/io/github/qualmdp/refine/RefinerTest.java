package io.github.qualmdp.refine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.eval.Evaluator;
import io.github.qualmdp.learn.CompiledPolicy;
import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.learn.ModelJson;
import io.github.qualmdp.learn.ModelKind;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.QState;
import io.github.qualmdp.qtree.QTree;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.SplittableRandom;

import com.fasterxml.jackson.databind.JsonNode;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The refinement on one-goal with 20,000 transitions: tiling, zero budget, records, effect. */
class RefinerTest {
    static Scenario scenario;
    static World world;
    static TransitionDataset data;
    static LearnedModel base;
    static Refinement refined;

    @BeforeAll
    static void learn() {
        scenario = Scenarios.load("one-goal");
        world = new World(scenario);
        data = Explorer.explore(world, 20_000, 40, 1L, x -> { });
        LearnOptions o = LearnOptions.defaults(scenario.discount()).withDomain(
                Box.domain(new double[] {0, 0}, new double[] {10, 10}));
        base = Learner.qualitative(data, o);
        refined = Refiner.refine(base, data, RefineOptions.defaults());
    }

    static String text(LearnedModel m, List<Map<String, Object>> refinements) {
        return ModelJson.toString(ModelJson.toJson(m, Map.of("seed", 1), refinements));
    }

    @Test
    void aBudgetOfZeroSplitsGivesExactlyTheUnrefinedModel() {
        String unrefined = text(base, List.of());
        for (RefineOptions o : List.of(RefineOptions.defaults().withMaxRounds(0),
                RefineOptions.defaults().withMaxQStates(base.qStates()))) {
            Refinement r = Refiner.refine(base, data, o);
            assertTrue(r.splits().isEmpty(), r.stopReason());
            assertSame(base, r.model());
            assertEquals(unrefined, text(r.model(), r.json()));
        }
    }

    /**
     * The reference's cell from the density (12 samples a cell: 1,600 cells here) is coarsened to
     * fit the q-state limit instead of refusing the run: before, a 100,000-row log over 100 m² asked
     * for 8,464 cells against the default limit of 4,096 and {@code learn --refine} stopped.
     */
    @Test
    void theReferenceFitsTheQStateLimitInsteadOfStoppingTheRun() {
        LearnOptions tight = base.options().withLimits(io.github.qualmdp.learn.Limits.DEFAULTS.with("qstates", 900));
        double density = RefineOptions.defaults().referenceCell(data.size(), 0.5, 100);
        assertTrue(Learner.finestCell(base.abstraction().qtree().domain(), 900) > density,
                "the limit binds: 900 cells are coarser than the density's " + density + " m");
        Refinement r = Refiner.refine(base, data, RefineOptions.defaults(), tight);
        QTree t = r.model().abstraction().qtree();
        assertTrue(t.size() > base.qStates() && t.size() <= RefineOptions.defaults().maxQStates(), r.stopReason());
        Tiling.assertTiles(t, new SplittableRandom(5));
    }

    @Test
    void refinedBoxesStayInsideTheDomainAndDoNotOverlap() {
        QTree t = refined.model().abstraction().qtree();
        assertEquals(ModelKind.REFINED, refined.model().kind());
        assertTrue(t.size() > base.qStates() && t.size() <= RefineOptions.defaults().maxQStates(), t.toString());
        assertEquals(t.size() - base.qStates(), refined.splits().size());
        Tiling.assertTiles(t, new SplittableRandom(3));
    }

    @Test
    void theDefaultSplitsForWallsAndTheReferenceAndEveryBoxKeepsSamples() {
        QTree t = refined.model().abstraction().qtree();
        for (QState s : t.states()) {
            assertTrue(s.count() >= ReferenceValues.MIN_SAMPLES, s + " has " + s.count() + " samples");
        }
        assertTrue(refined.splits().stream().allMatch(s -> RefineOptions.DEFAULT_CRITERIA.contains(s.criterion())),
                refined.splits().toString());
        assertTrue(refined.splits().stream().anyMatch(s -> s.criterion() == Criterion.REFERENCE));
        // one-goal has no wall: no wall split; the refinement stops when no split keeps more of the
        // reference's policy, under the budget
        assertTrue(refined.splits().stream().noneMatch(s -> s.criterion() == Criterion.WALL));
        assertTrue(t.size() <= RefineOptions.defaults().maxQStates(), t.size() + " q-states");
        assertTrue(refined.stopReason().startsWith("no split") || refined.stopReason().startsWith("q-state budget"),
                refined.stopReason());
    }

    @Test
    void theGeometricCriteriaKeepTheMinimumOfSamplesAndHalveTheGoal() {
        RefineOptions d = RefineOptions.defaults().withCriteria(
                Set.of(Criterion.REWARD_SIZE, Criterion.WALL, Criterion.SIZE_CAP, Criterion.GRADIENT));
        Refinement geometric = Refiner.refine(base, data, d);
        QTree t = geometric.model().abstraction().qtree();
        QTree bt = base.abstraction().qtree();
        int min = d.minSamplesFor(data.size(), bt.domain().volume(), new Samples(data, bt).step(), 2);
        for (QState s : t.states()) {
            assertTrue(s.count() >= min, s + " has " + s.count() + " samples");
            if (s.reward() > 5) {
                // the goal (reward 10) is halved until both sides are at most 2 steps (1 m)
                for (int v = 0; v < 2; v++) {
                    assertTrue(s.box().hi(v) - s.box().lo(v) <= 1.0 + 1e-6, s.toString());
                }
            }
        }
        assertTrue(geometric.splits().stream().anyMatch(s -> s.criterion() == Criterion.REWARD_SIZE));
        assertTrue(geometric.splits().stream().anyMatch(s -> s.criterion() == Criterion.GRADIENT));
        // the geometric rounds leave room for a data round
        long structure = geometric.splits().stream().filter(s -> s.criterion().phase() == Criterion.Phase.STRUCTURE)
                .count();
        assertTrue(base.qStates() + structure <= d.maxQStates() - d.splitsPerRound(), structure + " geometric splits");
    }

    @Test
    void refinementIsDeterministicAndRecordedInTheModelFile(@TempDir Path dir) {
        Refinement again = Refiner.refine(base, data, RefineOptions.defaults());
        assertEquals(refined.splits(), again.splits());
        String a = text(refined.model(), refined.json());
        assertEquals(a, text(again.model(), again.json()));
        Path f = dir.resolve("refined-model.json");
        ModelJson.write(refined.model(), Map.of("seed", 1), refined.json(), f, false);
        JsonNode o = ModelJson.readTree(f);
        assertEquals(ModelJson.FORMAT, o.get("format").asText());
        assertEquals(refined.splits().size(), o.get("refinements").size());
        JsonNode first = o.get("refinements").get(0);
        for (String field : List.of("round", "state", "variable", "threshold", "criterion", "gain")) {
            assertTrue(first.has(field), field);
        }
        // readers ignore the array and act as the in-memory policy does
        CompiledPolicy p = ModelJson.readPolicy(f);
        SplittableRandom rng = new SplittableRandom(5);
        double[] obs = new double[data.schema().size()];
        for (int i = 0; i < 2000; i++) {
            world.observe(rng.nextDouble() * 10, rng.nextDouble() * 10, obs);
            assertEquals(refined.model().act(obs), p.act(obs));
        }
    }

    @Test
    void refiningOneGoalImprovesTheReturnOfItsPolicy() {
        Evaluator ev = new Evaluator(world, scenario.discount(), new Evaluator.Options(200, 11L));
        double unrefined = ev.evaluate(base::act).mean();
        double better = ev.evaluate(refined.model()::act).mean();
        assertTrue(better > unrefined + 0.2 * Math.abs(unrefined), unrefined + " -> " + better);
    }

    @Test
    void eachCriterionAloneSplitsOnlyForItsOwnReason() {
        for (Criterion c : List.of(Criterion.REWARD_SIZE, Criterion.SIZE_CAP, Criterion.GRADIENT)) {
            Refinement r = Refiner.refine(base, data, RefineOptions.defaults().withCriteria(Set.of(c)));
            assertTrue(r.splits().stream().allMatch(s -> s.criterion() == c), c.toString());
            assertNotEquals(0, r.splits().size(), c.toString());
            Tiling.assertTiles(r.model().abstraction().qtree(), new SplittableRandom(7));
        }
        // one-goal has no obstacle: moves are blocked only where the area's edge clips them, so a
        // blocked split, if any, lies within a step of the edge (CriteriaTest has one by a wall)
        Refinement b = Refiner.refine(base, data, RefineOptions.defaults().withCriteria(Set.of(Criterion.BLOCKED)));
        for (Split s : b.splits()) {
            assertEquals(Criterion.BLOCKED, s.criterion());
            assertTrue(s.threshold() < 0.6 || s.threshold() > 9.4, "a blocked split in the open: " + s);
        }
    }
    /**
     * Reward-size halves goals, never pits: on goals-and-pits every goal box ends at most
     * {@code rewardSteps} steps wide while a pit stays wider.
     */
    @Test
    void rewardSizeHalvesGoalsButNotPits() {
        Scenario s = Scenarios.load("goals-and-pits");
        TransitionDataset d = Explorer.explore(new World(s), 20_000, 40, 1L, x -> { });
        LearnedModel b = Learner.qualitative(d, LearnOptions.defaults(s.discount()).withDomain(
                Box.domain(new double[] {0, 0}, new double[] {10, 10})));
        RefineOptions def = RefineOptions.defaults();
        // 30 samples a side: enough to halve every goal of goals-and-pits to rewardSteps
        RefineOptions o = def.withCriteria(Set.of(Criterion.REWARD_SIZE)).withMinSamples(30);
        Refinement r = Refiner.refine(b, d, o);
        assertFalse(r.splits().isEmpty());
        double widest = 0;
        double widestPit = 0;
        for (var q : r.model().abstraction().qtree().states()) {
            double w = Math.max(q.box().hi(0) - q.box().lo(0), q.box().hi(1) - q.box().lo(1));
            if (q.reward() > 0) {
                widest = Math.max(widest, w);
            } else if (q.reward() < 0) {
                widestPit = Math.max(widestPit, w);
            }
        }
        assertTrue(widest <= o.rewardSteps() * s.step() * (1 + 1e-9), "widest goal box " + widest);
        assertTrue(widestPit > o.rewardSteps() * s.step(), "widest pit box " + widestPit);
    }
}
