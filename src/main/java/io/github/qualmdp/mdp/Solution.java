package io.github.qualmdp.mdp;

import java.util.Arrays;

/**
 * The immutable result of a solver: the value of every flat state, the greedy action index per
 * state ({@link Policy#NONE} for states excluded from the model), the number of sweeps (value
 * iteration) or policy evaluations (policy iteration), the final Bellman residual
 * ‖V<sub>k+1</sub> − V<sub>k</sub>‖<sub>∞</sub> and the wall time in nanoseconds.
 */
public record Solution(double[] values, int[] policy, int iterations, double residual, long nanos) {
    public Solution {
        values = values.clone();
        policy = policy.clone();
        if (values.length != policy.length) {
            throw new IllegalArgumentException("values has " + values.length + " states, policy " + policy.length);
        }
        if (iterations < 0) {
            throw new IllegalArgumentException("iterations " + iterations);
        }
    }

    /** A copy of the values. */
    @Override
    public double[] values() {
        return values.clone();
    }

    /** A copy of the action indices. */
    @Override
    public int[] policy() {
        return policy.clone();
    }

    /** V(state), without copying. */
    public double value(int state) {
        return values[state];
    }

    /** The action index of {@code state}, without copying. */
    public int action(int state) {
        return policy[state];
    }

    /** Number of states. */
    public int states() {
        return values.length;
    }

    /** Whether the residual is below the stop threshold of {@code options}. */
    public boolean converged(ValueIterationOptions options) {
        return residual < options.stopThreshold();
    }

    /** The policy with the action names of its model. */
    public Policy toPolicy(java.util.List<String> actionNames) {
        return new Policy(actionNames, policy);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Solution s && Arrays.equals(s.values, values) && Arrays.equals(s.policy, policy)
                && s.iterations == iterations && Double.compare(s.residual, residual) == 0 && s.nanos == nanos;
    }

    @Override
    public int hashCode() {
        return 31 * Arrays.hashCode(values) + Arrays.hashCode(policy);
    }

    @Override
    public String toString() {
        return "Solution[states=" + values.length + ", iterations=" + iterations + ", residual=" + residual
                + ", nanos=" + nanos + "]";
    }
}
