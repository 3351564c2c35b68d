package io.github.qualmdp.mdp;

import io.github.qualmdp.bn.Cpt;
import io.github.qualmdp.bn.Dbn;

/**
 * Value iteration computed through the DBN factors, without a flat transition matrix: the
 * expectation Σ<sub>s'</sub> P(s'|s,a) V(s') is evaluated for every (state, action) at every sweep
 * by nested sums over the t+1 nodes in their order (x'<sub>1</sub> outermost), each node's CPT
 * row chosen from the t values and the t+1 values already fixed, over the row's non-zero entries
 * only. It shares no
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
    private final int[][][] parents;
    // per action and t+1 node, the non-zero entries of each CPT row: row r holds
    // values nzValue[nzStart[r] … nzStart[r+1]-1] with probabilities nzProb[…]
    private final int[][][] nzStart;
    private final int[][][] nzValue;
    private final double[][][] nzProb;
    private final int[] assignment;
    private double[] v;

    private FactoredValueIteration(FactoredMdp mdp) {
        n = mdp.factorCount();
        card = mdp.cardinalities();
        int actions = mdp.actions().size();
        parents = new int[actions][n][];
        nzStart = new int[actions][n][];
        nzValue = new int[actions][n][];
        nzProb = new double[actions][n][];
        for (int a = 0; a < actions; a++) {
            Dbn d = mdp.dbn(a);
            for (int i = 0; i < n; i++) {
                Cpt c = d.cptOf(i);
                parents[a][i] = c.parents();
                int rows = c.rows();
                int nz = 0;
                for (int e = 0; e < c.entries(); e++) {
                    if (c.probability(e) != 0) {
                        nz++;
                    }
                }
                int[] start = new int[rows + 1];
                int[] val = new int[nz];
                double[] prob = new double[nz];
                int m = 0;
                for (int r = 0; r < rows; r++) {
                    for (int e = c.start(r); e < c.end(r); e++) {
                        if (c.probability(e) != 0) {
                            val[m] = c.value(e);
                            prob[m] = c.probability(e);
                            m++;
                        }
                    }
                    start[r + 1] = m;
                }
                nzStart[a][i] = start;
                nzValue[a][i] = val;
                nzProb[a][i] = prob;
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
        int[] val = nzValue[action][i];
        double[] prob = nzProb[action][i];
        int end = nzStart[action][i][row + 1];
        double sum = 0;
        for (int k = nzStart[action][i][row]; k < end; k++) {
            assignment[n + i] = val[k];
            sum += prob[k] * expect(action, i + 1, prefix * c + val[k]);
        }
        return sum;
    }
}
