package io.github.qualmdp.learn;

import io.github.qualmdp.data.DiscreteVariable;
import io.github.qualmdp.mdp.Policy;
import io.github.qualmdp.qtree.Abstraction;

import java.util.List;

/**
 * A factored policy made ready to act on continuous states: the abstraction qualifies a state
 * into factor values ({@code Q}, discretized and discrete variables), whose mixed-radix index
 * (last factor fastest) selects the action. A factored state that the solver left out (never
 * observed nor reachable, {@link Policy#NONE}) acts as the first defined state, in index order,
 * with the same q-state; when the whole q-state is undefined, as the first defined state overall.
 * The same rule serves the pipeline's evaluation and {@code qualmdp act}, so both give the same
 * action for the same state. Immutable and thread-safe.
 */
public final class CompiledPolicy {
    private final Abstraction abstraction;
    private final List<String> actionNames;
    private final int[] radix;
    private final int[] actions;
    private final int[] raw;

    /**
     * @param abstraction the state abstraction whose factors index {@code policy}
     * @param policy      an action per factored state, {@link Policy#NONE} where undefined
     * @throws IllegalArgumentException when {@code policy} does not have one entry per factored
     *         state, an entry is not an action index or {@code NONE}, or no entry is defined
     */
    public CompiledPolicy(Abstraction abstraction, List<String> actionNames, int[] policy) {
        this.abstraction = abstraction;
        this.actionNames = List.copyOf(actionNames);
        List<DiscreteVariable> f = abstraction.factors();
        radix = new int[f.size()];
        long states = 1;
        for (int i = 0; i < radix.length; i++) {
            radix[i] = f.get(i).cardinality();
            states *= radix[i];
        }
        if (states != policy.length) {
            throw new IllegalArgumentException("policy has " + policy.length + " entries for " + states
                    + " factored states");
        }
        int firstDefined = -1;
        for (int s = 0; s < policy.length; s++) {
            if (policy[s] != Policy.NONE && (policy[s] < 0 || policy[s] >= this.actionNames.size())) {
                throw new IllegalArgumentException("policy entry " + s + " is " + policy[s] + ", not an action index in [0, "
                        + this.actionNames.size() + ")");
            }
            if (firstDefined < 0 && policy[s] != Policy.NONE) {
                firstDefined = policy[s];
            }
        }
        if (firstDefined < 0) {
            throw new IllegalArgumentException("the policy defines no action in any of its " + policy.length + " states");
        }
        raw = policy.clone();
        actions = policy.clone();
        int perQ = policy.length / radix[0];
        for (int q = 0; q < radix[0]; q++) {
            int fallback = firstDefined;
            for (int s = q * perQ; s < (q + 1) * perQ; s++) {
                if (policy[s] != Policy.NONE) {
                    fallback = policy[s];
                    break;
                }
            }
            for (int s = q * perQ; s < (q + 1) * perQ; s++) {
                if (actions[s] == Policy.NONE) {
                    actions[s] = fallback;
                }
            }
        }
    }

    /** The factored state of a continuous state given in the schema's variable order. */
    public int stateOf(double[] state) {
        int[] v = abstraction.qualify(state);
        int s = 0;
        for (int i = 0; i < v.length; i++) {
            s = s * radix[i] + v[i];
        }
        return s;
    }

    /** The action index for a continuous state given in the schema's variable order. */
    public int act(double[] state) {
        return actions[stateOf(state)];
    }

    /** The action for factored state {@code s}, the fallback applied. */
    public int actionOfState(int s) {
        return actions[s];
    }

    /** The solver's own action for factored state {@code s}, {@link Policy#NONE} where undefined. */
    public int solverAction(int s) {
        return raw[s];
    }

    public List<String> actionNames() {
        return actionNames;
    }

    public Abstraction abstraction() {
        return abstraction;
    }

    /** Number of factored states. */
    public int states() {
        return actions.length;
    }
}
