package io.github.qualmdp.learn;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.bn.Cpt;
import io.github.qualmdp.bn.Dbn;
import io.github.qualmdp.bn.DbnLearner;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.mdp.FactoredMdp;
import io.github.qualmdp.mdp.Policy;
import io.github.qualmdp.qtree.QState;
import io.github.qualmdp.scenario.Area;
import io.github.qualmdp.scenario.Exploration;
import io.github.qualmdp.scenario.Noise;
import io.github.qualmdp.scenario.Point;
import io.github.qualmdp.scenario.Rect;
import io.github.qualmdp.scenario.Region;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class LearnerTest {
    static Scenario scenario;
    static World world;
    static TransitionDataset data;
    static LearnedModel qualitative;
    static LearnedModel grid;

    @BeforeAll
    static void learn() {
        scenario = Scenarios.load("one-goal");
        world = new World(scenario);
        data = Explorer.explore(world, 20_000, 40, 1, x -> { });
        LearnOptions o = LearnOptions.defaults(scenario.discount());
        qualitative = Learner.qualitative(data, o);
        grid = Learner.grid(data, 0.5, o);
    }

    @Test
    void qualitativeStatesDependOnThePreviousQStateUnderEveryAction() {
        for (LearnedModel m : new LearnedModel[] {qualitative, grid}) {
            for (DbnLearner.Learned l : m.dbns()) {
                Dbn d = l.dbn();
                int[] parents = d.parentsOf(0);
                assertTrue(Arrays.stream(parents).anyMatch(p -> p == 0),
                        m.kind() + " " + d.action() + ": Q_t1 parents " + Arrays.toString(parents));
                for (int i = 0; i < d.sliceSize(); i++) {
                    Cpt c = d.cptOf(i);
                    for (int r = 0; r < c.rows(); r++) {
                        double sum = Arrays.stream(c.distribution(r)).sum();
                        assertEquals(1.0, sum, 1e-12, d.action() + " node " + c.node() + " row " + r);
                    }
                }
            }
        }
    }

    @Test
    void theGridHasOneQStatePerCellAndIsLargerThanTheQualitativeModel() {
        assertEquals(400, grid.qStates());
        assertTrue(qualitative.qStates() < 40, "q-states: " + qualitative.qStates());
        assertTrue(grid.states() > 5 * qualitative.states(), grid.states() + " vs " + qualitative.states());
    }

    @Test
    void theLearnedPolicyHeadsForTheGoalFromTheFarSide() {
        // far left of the goal ([7.3, 9.1] x [7.7, 9.4]), bound sensors none/none
        int a = qualitative.act(new double[] {4.0, 8.5, 1, 1});
        assertTrue(a == World.RIGHT || a == World.UP || a == World.DOWN, "action " + a);
        assertEquals(World.RIGHT, grid.act(new double[] {4.2, 8.4, 1, 1}));
    }

    @Test
    void aModelFileActsExactlyAsTheModel(@TempDir Path dir) {
        for (LearnedModel m : new LearnedModel[] {qualitative, grid}) {
            Path file = dir.resolve(m.kind().label() + ".json");
            ModelJson.write(m, Map.of("seed", 1), file, false);
            CompiledPolicy p = ModelJson.readPolicy(file);
            SplittableRandom rng = new SplittableRandom(5);
            double[] s = new double[4];
            for (int i = 0; i < 10_000; i++) {
                s[0] = rng.nextDouble() * 10;
                s[1] = rng.nextDouble() * 10;
                s[2] = world.boundX(s[0]);
                s[3] = world.boundY(s[1]);
                assertEquals(m.act(s), p.act(s), "state " + Arrays.toString(s));
            }
        }
    }

    @Test
    void learningIsDeterministic() {
        LearnedModel again = Learner.qualitative(data, qualitative.options());
        String a = ModelJson.toString(ModelJson.toJson(qualitative, Map.of()));
        String b = ModelJson.toString(ModelJson.toJson(again, Map.of()));
        assertEquals(a, b);
    }

    @Test
    void undefinedStatesFallBackToTheirQState() {
        CompiledPolicy p = qualitative.policy();
        int perQ = p.states() / qualitative.qStates();
        for (int s = 0; s < p.states(); s++) {
            if (p.solverAction(s) == Policy.NONE) {
                int q = s / perQ;
                int expected = -1;
                for (int t = q * perQ; t < (q + 1) * perQ && expected < 0; t++) {
                    if (p.solverAction(t) != Policy.NONE) {
                        expected = p.solverAction(t);
                    }
                }
                if (expected >= 0) {
                    assertEquals(expected, p.actionOfState(s), "state " + s);
                }
            } else {
                assertEquals(p.solverAction(s), p.actionOfState(s));
            }
        }
    }

    @Test
    void aQStateWithoutSamplesTakesTheBackgroundRewardNotZero() {
        // a step costs 1 everywhere but in the goal; 400 transitions leave many 50 cm cells empty
        Scenario s = new Scenario("cost", "", new Area(0, 10, 0, 10), 0.5, new Noise(0.1, 0.05), new Point(0.25, 0.25),
                -1, List.of(new Region("goal", new Rect(8, 10, 8, 10), 0)), List.of(), true, 0.9,
                new Exploration(400, 40, 2));
        TransitionDataset d = Explorer.explore(new World(s), 400, 40, 2L, x -> { });
        LearnedModel g = Learner.grid(d, 0.5, LearnOptions.defaults(0.9));
        assertEquals(-1, Learner.background(g.abstraction().qtree().states()));
        FactoredMdp mdp = g.mdp();
        int empty = 0;
        for (int st = 0; st < mdp.stateCount(); st++) {
            if (!mdp.isIncluded(st)) {
                continue;
            }
            QState q = g.abstraction().qtree().state(mdp.stateValues(st)[0]);
            if (q.count() == 0) {
                empty++;
                assertEquals(-1, mdp.reward(st), q.name() + " has no sample: it costs what the background costs");
            } else {
                assertEquals(q.reward(), mdp.reward(st), q.name());
            }
        }
        assertTrue(empty > 0, "some reachable cell holds no sample");
    }

    /** finestCell against the grids QTree builds: it fits the limit, and a cell 0.11% finer does not. */
    @Test
    void finestCellIsTheFinestGridWithinTheLimit() {
        double[][][] domains = {{{0, 0}, {10, 10}}, {{0.3, -2}, {10.3, 5.7}}, {{0, 3}, {10, 3}}, {{1000, 0}, {1010, 1}}};
        for (double[][] d : domains) {
            io.github.qualmdp.qtree.Box box = io.github.qualmdp.qtree.Box.domain(d[0], d[1]);
            for (long max : new long[] {1, 7, 400, 900, 1600}) {
                double c = Learner.finestCell(box, max);
                if (d[0][1] < 0 && max == 1) {
                    // y spans 0, where every grid cuts: no cell fits, and the coarsest grid comes back
                    assertEquals(2, io.github.qualmdp.qtree.QTree.uniformGrid(List.of("x", "y"), d[0], d[1], c).size());
                    assertEquals(2, io.github.qualmdp.qtree.QTree.uniformGrid(List.of("x", "y"), d[0], d[1], 10 * c).size());
                    continue;
                }
                int fits = io.github.qualmdp.qtree.QTree.uniformGrid(List.of("x", "y"), d[0], d[1], c).size();
                assertTrue(fits <= max, Arrays.toString(d[0]) + " " + max + ": " + c + " m gives " + fits);
                int finer = io.github.qualmdp.qtree.QTree.uniformGrid(List.of("x", "y"), d[0], d[1], c / 1.0011).size();
                assertTrue(finer > max, Arrays.toString(d[0]) + " " + max + ": " + c / 1.0011 + " m gives " + finer);
            }
        }
        assertEquals(0, Learner.finestCell(io.github.qualmdp.qtree.Box.domain(new double[] {1, 1},
                new double[] {1, 1}), 5), "a point fits any cell");
    }
}
