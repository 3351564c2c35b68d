package io.github.qualmdp.mdp;

import io.github.qualmdp.bn.Cpt;
import io.github.qualmdp.bn.Dbn;
import io.github.qualmdp.data.DiscreteVariable;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.List;
import java.util.Objects;

/**
 * A factored MDP: state variables (factors), one two-stage {@link Dbn} per action, and a reward
 * per state.
 *
 * <p><b>Flat states.</b> A state is one value per factor; its flat index is the mixed-radix number
 * of the values with the <em>last</em> factor varying fastest (the convention of {@link Cpt} rows):
 * {@code index = ((v0 · c1 + v1) · c2 + v2) …}.
 *
 * <p><b>Transitions.</b> P(s' | s, a) is the product of the t+1 CPTs of action a's DBN, node by
 * node in the t+1 order (chain rule: a t+1 node's parents are t-slice nodes and earlier t+1
 * nodes). {@link #successors(int, int)} enumerates it depth first, pruning zero-probability
 * branches, so zero-probability successors are never materialised; successors come in increasing
 * flat index.
 *
 * <p><b>Reward</b> R(s) is the reward of the state being left (docs/architecture.md §2); value iteration solves
 * V(s) = R(s) + γ max<sub>a</sub> Σ<sub>s'</sub> P(s'|s,a) V(s').
 *
 * <p><b>Unreached states.</b> By default every state is part of the model. States that the data
 * never reached have CPT rows that only reflect the estimator's prior, so a caller that knows which
 * states were observed at t passes them to {@link #restrictedToReachable(boolean[])}: the model
 * then keeps the closure of the observed states under all actions (every state reachable from an
 * observed one with positive probability) and <em>excludes</em> the rest. An excluded state is
 * treated as absorbing with zero reward: its value is 0 and its policy action is
 * {@link Policy#NONE}; because the included set is closed, excluded states never influence the
 * values of included ones.
 */
public final class FactoredMdp {
    private final List<DiscreteVariable> factors;
    private final List<String> actions;
    private final List<Dbn> dbns;
    private final double[] rewards;
    private final boolean[] included; // null: all states
    private final int[] card;
    private final int states;

    /**
     * A factored MDP over {@code factors} with one DBN per action (action names are the DBNs'
     * {@link Dbn#action()}), and {@code rewards[state]} per flat state.
     */
    public FactoredMdp(List<DiscreteVariable> factors, List<Dbn> dbns, double[] rewards) {
        this(factors, dbns, rewards.clone(), null, true);
    }

    private FactoredMdp(List<DiscreteVariable> factors, List<Dbn> dbns, double[] rewards, boolean[] included,
                        boolean validate) {
        this.factors = List.copyOf(factors);
        this.dbns = List.copyOf(dbns);
        this.rewards = rewards;
        this.included = included;
        int n = this.factors.size();
        card = new int[n];
        long s = 1;
        for (int i = 0; i < n; i++) {
            card[i] = this.factors.get(i).cardinality();
            s *= card[i];
            if (s > Integer.MAX_VALUE - 8) {
                throw new ModelTooLargeException("factored MDP with more than 2^31 states", Long.MAX_VALUE);
            }
        }
        states = (int) s;
        List<String> names = new ArrayList<>();
        for (Dbn d : this.dbns) {
            names.add(d.action());
        }
        this.actions = List.copyOf(names);
        if (validate) {
            validate();
        }
    }

    private void validate() {
        int n = factors.size();
        if (n == 0) {
            throw new IllegalArgumentException("factors: a factored MDP needs at least one state variable");
        }
        if (dbns.isEmpty()) {
            throw new IllegalArgumentException("dbns: a factored MDP needs at least one action");
        }
        if (new HashSet<>(actions).size() != actions.size()) {
            throw new IllegalArgumentException("dbns: duplicate action names " + actions);
        }
        for (Dbn d : dbns) {
            if (d.sliceSize() != n) {
                throw new IllegalArgumentException("dbn " + d.action() + " has a slice of " + d.sliceSize()
                        + " nodes, expected " + n + " factors");
            }
            for (int i = 0; i < n; i++) {
                List<String> values = factors.get(i).values();
                if (!d.nodes().get(i).values().equals(values) || !d.nodes().get(n + i).values().equals(values)) {
                    throw new IllegalArgumentException("dbn " + d.action() + ": nodes of factor "
                            + factors.get(i).name() + " have values " + d.nodes().get(i).values() + " / "
                            + d.nodes().get(n + i).values() + ", expected " + values);
                }
            }
            for (int i = 0; i < n; i++) {
                Cpt c = d.cptOf(i);
                for (int row = 0; row < c.rows(); row++) {
                    double sum = 0; // the entries not stored are +0.0: they pass and add nothing
                    for (int e = c.start(row); e < c.end(row); e++) {
                        double p = c.probability(e);
                        if (!(p >= 0) || p > 1) {
                            throw new IllegalArgumentException("dbn " + d.action() + ": CPT of "
                                    + d.nodes().get(n + i).name() + " row " + row + " has probability " + p);
                        }
                        sum += p;
                    }
                    if (Math.abs(sum - 1) > 1e-9) {
                        throw new IllegalArgumentException("dbn " + d.action() + ": CPT of "
                                + d.nodes().get(n + i).name() + " row " + row + " sums to " + sum);
                    }
                }
            }
        }
        if (rewards.length != states) {
            throw new IllegalArgumentException("rewards has " + rewards.length + " entries for " + states + " states");
        }
        for (int s = 0; s < states; s++) {
            if (!Double.isFinite(rewards[s])) {
                throw new IllegalArgumentException("rewards[" + s + "] = " + rewards[s]);
            }
        }
    }

    /**
     * A factored MDP whose reward depends on one factor only: R(s) = {@code rewardPerValue[v]} where
     * v is the value of factor {@code rewardFactor} in s (e.g. the reward of each q-state of Q),
     * expanded over the flat states.
     */
    public static FactoredMdp withFactorReward(List<DiscreteVariable> factors, List<Dbn> dbns, int rewardFactor,
                                               double[] rewardPerValue) {
        Objects.checkIndex(rewardFactor, factors.size());
        int c = factors.get(rewardFactor).cardinality();
        if (rewardPerValue.length != c) {
            throw new IllegalArgumentException("rewardPerValue has " + rewardPerValue.length + " entries for the "
                    + c + " values of " + factors.get(rewardFactor).name());
        }
        long s = 1;
        long stride = 1;
        for (int i = 0; i < factors.size(); i++) {
            s *= factors.get(i).cardinality();
            if (i > rewardFactor) {
                stride *= factors.get(i).cardinality();
            }
        }
        ModelTooLargeException.requireFits("rewards of " + s + " states", 8 * s);
        double[] r = new double[(int) s];
        for (int st = 0; st < r.length; st++) {
            r[st] = rewardPerValue[(int) ((st / stride) % c)];
        }
        return new FactoredMdp(factors, dbns, r, null, true);
    }

    /**
     * The same model restricted to the closure of {@code observed} (indexed by flat state): every
     * state reachable with positive probability, under any action, from a state observed at t.
     * The other states are excluded (value 0, policy {@link Policy#NONE}).
     */
    public FactoredMdp restrictedToReachable(boolean[] observed) {
        if (observed.length != states) {
            throw new IllegalArgumentException("observed has " + observed.length + " entries for " + states + " states");
        }
        boolean[] in = new boolean[states];
        ArrayDeque<Integer> queue = new ArrayDeque<>();
        for (int s = 0; s < states; s++) {
            if (observed[s] && isIncluded(s)) {
                in[s] = true;
                queue.add(s);
            }
        }
        SuccessorEnumerator e = new SuccessorEnumerator(this);
        while (!queue.isEmpty()) {
            int s = queue.poll();
            for (int a = 0; a < actions.size(); a++) {
                int k = e.enumerate(s, a);
                for (int j = 0; j < k; j++) {
                    int t = e.state(j);
                    if (!in[t]) {
                        in[t] = true;
                        queue.add(t);
                    }
                }
            }
        }
        return new FactoredMdp(factors, dbns, rewards, in, false);
    }

    /** The state variables, in flat-index order (last fastest). */
    public List<DiscreteVariable> factors() {
        return factors;
    }

    /** Number of factors. */
    public int factorCount() {
        return factors.size();
    }

    /** The cardinality of each factor (a copy). */
    public int[] cardinalities() {
        return card.clone();
    }

    /** The action names, in DBN order (the action index of the solvers). */
    public List<String> actions() {
        return actions;
    }

    /** The DBNs, one per action. */
    public List<Dbn> dbns() {
        return dbns;
    }

    /** The DBN of action {@code action}. */
    public Dbn dbn(int action) {
        return dbns.get(action);
    }

    /** Number of flat states (product of the cardinalities). */
    public int stateCount() {
        return states;
    }

    /** R(state). */
    public double reward(int state) {
        return rewards[state];
    }

    /** A copy of the rewards per flat state. */
    public double[] rewards() {
        return rewards.clone();
    }

    /** Whether {@code state} is part of the model (always true unless restricted). */
    public boolean isIncluded(int state) {
        return included == null || included[state];
    }

    /** Whether some states are excluded. */
    public boolean isRestricted() {
        return included != null;
    }

    /** Number of included states. */
    public int includedCount() {
        if (included == null) {
            return states;
        }
        int k = 0;
        for (boolean b : included) {
            if (b) {
                k++;
            }
        }
        return k;
    }

    /** The flat index of one value per factor. */
    public int stateIndex(int... values) {
        if (values.length != card.length) {
            throw new IllegalArgumentException(values.length + " values for " + card.length + " factors");
        }
        int idx = 0;
        for (int i = 0; i < card.length; i++) {
            Objects.checkIndex(values[i], card[i]);
            idx = idx * card[i] + values[i];
        }
        return idx;
    }

    /** The value of each factor in {@code state}. */
    public int[] stateValues(int state) {
        Objects.checkIndex(state, states);
        int[] v = new int[card.length];
        int rest = state;
        for (int i = card.length - 1; i >= 0; i--) {
            v[i] = rest % card[i];
            rest /= card[i];
        }
        return v;
    }

    /**
     * The successor distribution of ({@code state}, {@code action}): states in increasing flat
     * index, every probability positive. An excluded state has itself as its only successor.
     */
    public Successors successors(int state, int action) {
        Objects.checkIndex(state, states);
        Objects.checkIndex(action, actions.size());
        if (!isIncluded(state)) {
            return new Successors(new int[] {state}, new double[] {1.0});
        }
        SuccessorEnumerator e = new SuccessorEnumerator(this);
        int k = e.enumerate(state, action);
        return new Successors(Arrays.copyOf(e.statesView(), k), Arrays.copyOf(e.probabilitiesView(), k));
    }

    /** A successor distribution: parallel arrays of flat states and their positive probabilities. */
    public record Successors(int[] states, double[] probabilities) {
        public Successors {
            states = states.clone();
            probabilities = probabilities.clone();
            if (states.length != probabilities.length) {
                throw new IllegalArgumentException("states and probabilities differ in length");
            }
        }

        @Override
        public int[] states() {
            return states.clone();
        }

        @Override
        public double[] probabilities() {
            return probabilities.clone();
        }

        /** Number of successors. */
        public int size() {
            return states.length;
        }

        @Override
        public boolean equals(Object o) {
            return o instanceof Successors s && Arrays.equals(s.states, states)
                    && Arrays.equals(s.probabilities, probabilities);
        }

        @Override
        public int hashCode() {
            return 31 * Arrays.hashCode(states) + Arrays.hashCode(probabilities);
        }

        @Override
        public String toString() {
            return "Successors" + Arrays.toString(states) + Arrays.toString(probabilities);
        }
    }
}
