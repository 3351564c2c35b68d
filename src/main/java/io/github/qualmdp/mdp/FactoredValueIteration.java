package io.github.qualmdp.mdp;

import io.github.qualmdp.bn.Cpt;
import io.github.qualmdp.bn.Dbn;

/**
 * Value iteration computed through the DBN factors, without a flat transition matrix: the
 * expectation Σ<sub>s'</sub> P(s'|s,a) V(s') is evaluated for every (state, action) at every sweep
 * by nested sums over the t+1 nodes in their order (x'<sub>1</sub> outermost), each node's CPT
 * row chosen from the t values and the t+1 values already fixed, zero entries skipped. It shares no
 * code with {@link FlatMdp} or its enumerator, so it is an independent check of
 * {@link ValueIteration}; it is meant for the pipeline's small models (hundreds of states).
 *
 * <p>Same semantics, stopping rule and tie-break as {@link ValueIteration}; both sweeps are
 * supported; {@code threads} is ignored (single-threaded). Excluded states keep value 0 and get
 * {@link Policy#NONE}.
 */
public final class FactoredValueIteration {
    private final int n;
    private final int[] card;
    private final double[][][] tables;
    private final int[][][] parents;
    private final int[] assignment;
    private double[] v;

    private FactoredValueIteration(FactoredMdp mdp) {
        n = mdp.factorCount();
        card = mdp.cardinalities();
        int actions = mdp.actions().size();
        tables = new double[actions][n][];
        parents = new int[actions][n][];
        for (int a = 0; a < actions; a++) {
            Dbn d = mdp.dbn(a);
            for (int i = 0; i < n; i++) {
                Cpt c = d.cptOf(i);
                tables[a][i] = c.tableView();
                parents[a][i] = c.parents();
            }
        }
        assignment = new int[2 * n];
    }

    /** Solves {@code mdp}. */
    public static Solution solve(FactoredMdp mdp, ValueIterationOptions options) {
        return solve(mdp, options, null);
    }

    /** Solves {@code mdp}, telling {@code listener} (may be null) after each sweep. */
    public static Solution solve(FactoredMdp mdp, ValueIterationOptions options, SweepListener listener) {
        long start = System.nanoTime();
        FactoredValueIteration f = new FactoredValueIteration(mdp);
        int s = mdp.stateCount();
        int actions = mdp.actions().size();
        ModelTooLargeException.requireFits("factored value iteration over " + s + " states", 20L * s);
        double gamma = options.gamma();
        double threshold = options.stopThreshold();
        boolean jacobi = options.sweep() == Sweep.JACOBI;
        double[] v = new double[s];
        double[] next = jacobi ? new double[s] : v;
        double residual = Double.POSITIVE_INFINITY;
        int it = 0;
        while (it < options.maxIterations()) {
            long t0 = System.nanoTime();
            f.v = v;
            double res = 0;
            for (int st = 0; st < s; st++) {
                if (!mdp.isIncluded(st)) {
                    next[st] = 0;
                    continue;
                }
                f.setState(st);
                double best = Double.NEGATIVE_INFINITY;
                for (int a = 0; a < actions; a++) {
                    double e = f.expect(a, 0, 0);
                    if (e > best) {
                        best = e;
                    }
                }
                double nv = mdp.reward(st) + gamma * best;
                res = Math.max(res, Math.abs(nv - v[st]));
                next[st] = nv;
            }
            residual = res;
            if (jacobi) {
                double[] t = v;
                v = next;
                next = t;
            }
            it++;
            if (listener != null) {
                listener.afterSweep(it, residual, System.nanoTime() - t0);
            }
            if (residual < threshold) {
                break;
            }
        }
        f.v = v;
        int[] policy = new int[s];
        double[] q = new double[actions];
        for (int st = 0; st < s; st++) {
            if (!mdp.isIncluded(st)) {
                policy[st] = Policy.NONE;
                continue;
            }
            f.setState(st);
            for (int a = 0; a < actions; a++) {
                q[a] = mdp.reward(st) + gamma * f.expect(a, 0, 0);
            }
            policy[st] = Greedy.select(q, actions);
        }
        return new Solution(v, policy, it, residual, System.nanoTime() - start);
    }

    private void setState(int state) {
        int rest = state;
        for (int i = n - 1; i >= 0; i--) {
            assignment[i] = rest % card[i];
            rest /= card[i];
        }
    }

    /** Σ over t+1 nodes i … n-1 of their CPT products times V, given nodes before i fixed. */
    private double expect(int action, int i, int prefix) {
        if (i == n) {
            return v[prefix];
        }
        int[] par = parents[action][i];
        int row = 0;
        for (int p : par) {
            row = row * (p < n ? card[p] : card[p - n]) + assignment[p];
        }
        int c = card[i];
        double[] t = tables[action][i];
        double sum = 0;
        for (int val = 0; val < c; val++) {
            double q = t[row * c + val];
            if (q != 0) {
                assignment[n + i] = val;
                sum += q * expect(action, i + 1, prefix * c + val);
            }
        }
        return sum;
    }
}
