package io.github.qualmdp.learn;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.bn.Cpt;
import io.github.qualmdp.bn.Dbn;
import io.github.qualmdp.bn.DbnLearner;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * The DBNs learned on the qualified data of each of the paper's four scenarios (20,000
 * transitions, the scenario's seed): Q_t1 has Q_t among its parents under every action, and every
 * CPT row is a distribution. Prints the structures.
 */
class ScenarioDbnTest {
    @ParameterizedTest
    @ValueSource(strings = {"one-goal", "multi-goal", "goals-and-pits", "mixed"})
    void qStatesFollowTheirPredecessorAndCptRowsAreDistributions(String name) {
        Scenario s = Scenarios.load(name);
        TransitionDataset data = Explorer.explore(new World(s), 20_000, s.exploration().episodeLength(),
                s.exploration().seed(), null);
        LearnedModel m = Learner.qualitative(data, LearnOptions.defaults(s.discount()));
        List<String> lines = new ArrayList<>();
        for (DbnLearner.Learned l : m.dbns()) {
            Dbn d = l.dbn();
            assertTrue(Arrays.stream(d.parentsOf(0)).anyMatch(p -> p == 0),
                    name + " " + d.action() + ": parents of Q_t1 " + Arrays.toString(d.parentsOf(0)));
            StringBuilder b = new StringBuilder(name + " " + d.action() + ":");
            for (int i = 0; i < d.sliceSize(); i++) {
                Cpt c = d.cptOf(i);
                b.append(' ').append(d.nodes().get(c.node()).name()).append(" <- ")
                        .append(Arrays.stream(c.parents()).mapToObj(p -> d.nodes().get(p).name()).toList()).append(';');
                for (int r = 0; r < c.rows(); r++) {
                    double sum = 0;
                    for (int k = 0; k < c.cardinality(); k++) {
                        double p = c.p(r, k);
                        assertTrue(p >= 0 && p <= 1, "probability " + p);
                        sum += p;
                    }
                    assertEquals(1.0, sum, 1e-12, name + " " + d.action() + " node " + c.node() + " row " + r);
                }
            }
            lines.add(b.toString());
        }
        lines.forEach(System.out::println);
    }
}
