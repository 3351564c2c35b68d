package io.github.qualmdp.mdp;

import org.apache.commons.math3.linear.Array2DRowRealMatrix;
import org.apache.commons.math3.linear.ArrayRealVector;
import org.apache.commons.math3.linear.LUDecomposition;
import org.apache.commons.math3.linear.RealVector;

/**
 * Howard's policy iteration over a {@link FlatMdp}, a second solver independent of value
 * iteration. Starts from action 0 everywhere; evaluates each policy exactly — a dense LU solve of
 * (I − γP<sub>π</sub>)V = R (commons-math) up to {@value #DIRECT_LIMIT} states, else Gauss–Seidel
 * iterations until the error bound is below 1e-13·max(1, ‖V‖<sub>∞</sub>) — and improves it,
 * switching a state's action only when another is better by more than the tie tolerance, until
 * no state switches or {@code maxIterations} evaluations.
 *
 * <p>The returned values are those of the final policy; the returned policy is the greedy one of
 * those values with the common tie-break (lowest action index within 1e-12·max(1,|Q|) of the
 * best); {@code iterations} counts policy evaluations and {@code residual} is the Bellman residual
 * ‖TV − V‖<sub>∞</sub> of the returned values. {@code sweep} and {@code threads} are ignored.
 */
public final class PolicyIteration {
    /** Largest state count evaluated by a direct (dense LU) solve. */
    public static final int DIRECT_LIMIT = 200;

    private PolicyIteration() {
    }

    /** Solves {@code mdp}. */
    public static Solution solve(FlatMdp mdp, ValueIterationOptions options) {
        long start = System.nanoTime();
        int s = mdp.states;
        int a = mdp.actionCount;
        double gamma = options.gamma();
        int[] pi = new int[s];
        double[] v = new double[s];
        double[] q = new double[a];
        int it = 0;
        while (it < options.maxIterations()) {
            v = evaluate(mdp, pi, gamma, v, options.maxIterations());
            it++;
            int changes = 0;
            for (int st = 0; st < s; st++) {
                ValueIteration.qValues(mdp, v, gamma, st, q);
                double best = Double.NEGATIVE_INFINITY;
                for (int ac = 0; ac < a; ac++) {
                    best = Math.max(best, q[ac]);
                }
                if (q[pi[st]] < best - Greedy.tolerance(best)) {
                    pi[st] = Greedy.select(q, a);
                    changes++;
                }
            }
            if (changes == 0) {
                break;
            }
        }
        double residual = 0;
        for (int st = 0; st < s; st++) {
            ValueIteration.qValues(mdp, v, gamma, st, q);
            double best = Double.NEGATIVE_INFINITY;
            for (int ac = 0; ac < a; ac++) {
                best = Math.max(best, q[ac]);
            }
            residual = Math.max(residual, Math.abs(best - v[st]));
        }
        int[] policy = ValueIteration.greedy(mdp, v, gamma);
        return new Solution(v, policy, it, residual, System.nanoTime() - start);
    }

    /** The exact values of policy {@code pi}. */
    static double[] evaluate(FlatMdp mdp, int[] pi, double gamma, double[] guess, int maxSweeps) {
        int s = mdp.states;
        int a = mdp.actionCount;
        if (s <= DIRECT_LIMIT) {
            double[][] m = new double[s][s];
            for (int st = 0; st < s; st++) {
                m[st][st] = 1;
                int row = st * a + pi[st];
                for (int k = mdp.rowPtr[row]; k < mdp.rowPtr[row + 1]; k++) {
                    m[st][mdp.colIdx[k]] -= gamma * mdp.prob[k];
                }
            }
            RealVector x = new LUDecomposition(new Array2DRowRealMatrix(m, false)).getSolver()
                    .solve(new ArrayRealVector(mdp.reward, false));
            return x.toArray();
        }
        return evaluateIteratively(mdp, pi, gamma, guess, maxSweeps);
    }

    /** The values of policy {@code pi} by Gauss–Seidel sweeps from {@code guess}. */
    static double[] evaluateIteratively(FlatMdp mdp, int[] pi, double gamma, double[] guess, int maxSweeps) {
        int s = mdp.states;
        int a = mdp.actionCount;
        double[] v = guess.clone();
        for (int sweep = 0; sweep < maxSweeps; sweep++) {
            double delta = 0;
            double norm = 0;
            for (int st = 0; st < s; st++) {
                int row = st * a + pi[st];
                double sum = 0;
                for (int k = mdp.rowPtr[row]; k < mdp.rowPtr[row + 1]; k++) {
                    sum += mdp.prob[k] * v[mdp.colIdx[k]];
                }
                double nv = mdp.reward[st] + gamma * sum;
                delta = Math.max(delta, Math.abs(nv - v[st]));
                norm = Math.max(norm, Math.abs(nv));
                v[st] = nv;
            }
            if (delta * gamma / (1 - gamma) < 1e-13 * Math.max(1, norm)) {
                break;
            }
        }
        return v;
    }
}
