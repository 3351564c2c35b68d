package io.github.qualmdp.mdp;

import java.util.Arrays;
import java.util.Objects;

/**
 * The discounted state occupancy of a fixed policy: {@code d = Σ_t γ^t μ P_π^t}, the expected
 * discounted number of visits to every state when the start is drawn from {@code μ} and the
 * policy is followed. It is what the performance-difference lemma weighs a policy's per-state
 * loss by: {@code J(π*) − J(π) = Σ_s d_π(s) (V*(s) − Q*(s, π(s)))}. The total mass is
 * {@code Σ μ / (1 − γ)}; a state whose action is {@link Policy#NONE} ends the walk (no mass moves on).
 */
public final class Occupancy {
    private Occupancy() {
    }

    /**
     * The occupancy of {@code policy} (one action index per state of {@code mdp}) from the start
     * weights {@code mu} (not negative, any total) with discount {@code gamma} in [0, 1), summed
     * until the mass still to move is below {@code tolerance} times the start's total.
     */
    public static double[] discounted(FlatMdp mdp, int[] policy, double[] mu, double gamma, double tolerance) {
        Objects.requireNonNull(mdp, "mdp");
        int n = mdp.stateCount();
        if (policy.length != n || mu.length != n) {
            throw new IllegalArgumentException("policy has " + policy.length + " states and mu " + mu.length
                    + ", the MDP " + n);
        }
        if (!(gamma >= 0 && gamma < 1)) {
            throw new IllegalArgumentException("gamma must be in [0, 1), got " + gamma);
        }
        if (!(tolerance > 0)) {
            throw new IllegalArgumentException("tolerance must be > 0, got " + tolerance);
        }
        double total = 0;
        for (double m : mu) {
            if (!(m >= 0) || !Double.isFinite(m)) {
                throw new IllegalArgumentException("start weights must be finite and >= 0, got " + m);
            }
            total += m;
        }
        // the policy's rows, copied once: every step of the walk reads them all
        int[][] succ = new int[n][];
        double[][] prob = new double[n][];
        for (int s = 0; s < n; s++) {
            if (policy[s] != Policy.NONE) {
                succ[s] = mdp.successors(s, policy[s]);
                prob[s] = mdp.probabilities(s, policy[s]);
            }
        }
        double[] d = mu.clone();
        double[] term = mu.clone();
        double[] next = new double[n];
        double mass = total;
        while (mass > tolerance * total) {
            Arrays.fill(next, 0);
            for (int s = 0; s < n; s++) {
                if (term[s] == 0 || succ[s] == null) {
                    continue;
                }
                int[] to = succ[s];
                double[] p = prob[s];
                for (int i = 0; i < to.length; i++) {
                    next[to[i]] += gamma * p[i] * term[s];
                }
            }
            mass = 0;
            for (int s = 0; s < n; s++) {
                d[s] += next[s];
                mass += next[s];
            }
            double[] t = term;
            term = next;
            next = t;
        }
        return d;
    }
}
