package io.github.qualmdp.learn;

import io.github.qualmdp.bn.Cpt;
import io.github.qualmdp.bn.Dbn;
import io.github.qualmdp.bn.DbnLearner;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.qtree.QualifiedDataset;

import java.util.ArrayList;
import java.util.List;

/**
 * The terminal states of an episodic task in a learned model: a q-state is terminal when more of
 * the log's moves end in it at a terminal state (a row's state at t+1 that ended its episode) than
 * start in it, and a terminal q-state is absorbing with reward 0 (no reward follows it), so its
 * value is 0 and the policy is drawn to it or kept from it by the rewards on the way. The reward
 * tree learns the terminal states' region from the ending states themselves, taken as samples of
 * reward 0 ({@link #rewardSamples}), so that it is a q-state of its own wherever its reward differs
 * from the states around it. A log without terminal rows has none.
 */
final class Terminals {
    private Terminals() {
    }

    /**
     * {@code samples} with, for every terminal row of {@code data}, its state at t+1 as a row at t of
     * reward 0; {@code samples} itself when {@code data} has no terminal row.
     */
    static TransitionDataset rewardSamples(TransitionDataset samples, TransitionDataset data) {
        if (!data.hasTerminals()) {
            return samples;
        }
        int k = data.schema().size();
        TransitionDataset.Builder b = new TransitionDataset.Builder(samples.schema(), samples.size());
        double[] t = new double[k];
        double[] t1 = new double[k];
        for (int r = 0; r < samples.size(); r++) {
            for (int v = 0; v < k; v++) {
                t[v] = samples.valueT(v, r);
                t1[v] = samples.valueT1(v, r);
            }
            b.add(t, samples.action(r), t1, samples.reward(r));
        }
        for (int r = 0; r < data.size(); r++) {
            if (data.terminal(r)) {
                for (int v = 0; v < k; v++) {
                    t[v] = data.valueT1(v, r);
                }
                b.add(t, data.action(r), t, 0);
            }
        }
        return b.build();
    }

    /** Per q-state, whether it is terminal; null when {@code data} has no terminal row. */
    static boolean[] of(TransitionDataset data, QualifiedDataset qd, int qStates) {
        if (!data.hasTerminals()) {
            return null;
        }
        long[] ends = new long[qStates];
        long[] starts = new long[qStates];
        for (int r = 0; r < qd.size(); r++) {
            starts[qd.valueT(0, r)]++;
            if (data.terminal(r)) {
                ends[qd.valueT1(0, r)]++;
            }
        }
        boolean[] terminal = new boolean[qStates];
        boolean any = false;
        for (int q = 0; q < qStates; q++) {
            terminal[q] = ends[q] > starts[q];
            any |= terminal[q];
        }
        return any ? terminal : null;
    }

    /**
     * The DBNs with every row of {@code Q_t1}'s CPT whose {@code Q_t} is terminal replaced by a
     * point mass on that q-state (absorbing); a DBN whose {@code Q_t1} has no {@code Q_t} parent is
     * kept (the learner keeps that parent where terminals exist).
     */
    static List<DbnLearner.Learned> absorbing(List<DbnLearner.Learned> dbns, boolean[] terminal) {
        List<DbnLearner.Learned> out = new ArrayList<>(dbns.size());
        for (DbnLearner.Learned l : dbns) {
            Dbn dbn = l.dbn();
            Cpt old = dbn.cptOf(0);
            int[] parents = old.parents();
            int[] pc = old.parentCardinalities();
            int at = -1;
            for (int i = 0; i < parents.length; i++) {
                if (parents[i] == 0) {
                    at = i;
                }
            }
            if (at < 0) {
                out.add(l);
                continue;
            }
            int stride = 1;
            for (int i = parents.length - 1; i > at; i--) {
                stride *= pc[i];
            }
            Cpt.Builder table = Cpt.builder(old.node(), parents, pc, old.cardinality());
            for (int j = 0; j < old.rows(); j++) {
                int q = (j / stride) % pc[at];
                if (terminal[q]) {
                    double[] p = new double[old.cardinality()];
                    p[q] = 1;
                    table.addRow(p);
                } else {
                    table.addRow(old, j);
                }
            }
            List<Cpt> cpts = new ArrayList<>(dbn.cpts());
            cpts.set(0, table.build());
            out.add(new DbnLearner.Learned(new Dbn(dbn.action(), dbn.nodes(), dbn.sliceSize(), cpts), l.structure()));
        }
        return out;
    }
}
