package io.github.qualmdp.mdp;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;

/**
 * Value iteration over a {@link FlatMdp}: V<sub>k+1</sub>(s) = R(s) + γ max<sub>a</sub>
 * Σ<sub>s'</sub> P(s'|s,a) V<sub>k</sub>(s'), from V<sub>0</sub> = 0, until the Bellman residual
 * ‖V<sub>k+1</sub> − V<sub>k</sub>‖<sub>∞</sub> is below ε(1−γ)/(2γ) (the greedy policy of
 * V<sub>k+1</sub> is then ε-optimal) or the sweep cap is reached.
 *
 * <p>Jacobi sweeps split the states into contiguous chunks of about equal non-zeros over a small
 * fixed pool ({@code threads − 1} workers plus the calling thread); each state is computed the same
 * way whatever the thread count, so the result is identical for every thread count. With one
 * thread (or fewer than {@value #MIN_NON_ZEROS_PER_THREAD} non-zeros per thread) there is no pool.
 * Gauss–Seidel sweeps update in place in increasing state order on the calling thread.
 *
 * <p>The returned policy is greedy with respect to the returned values, ties broken towards the
 * lowest action index among actions whose Q-value is within 1e-12·max(1,|Q<sub>best</sub>|) of the
 * best. Excluded states (see {@link FactoredMdp}) get {@link Policy#NONE}.
 */
public final class ValueIteration {
    /** Below this many non-zeros per thread, Jacobi sweeps stay on the calling thread. */
    public static final int MIN_NON_ZEROS_PER_THREAD = 1 << 16;

    private ValueIteration() {
    }

    /** Solves {@code mdp}. */
    public static Solution solve(FlatMdp mdp, ValueIterationOptions options) {
        return solve(mdp, options, null, MIN_NON_ZEROS_PER_THREAD);
    }

    /** Solves {@code mdp}, telling {@code listener} (may be null) after each sweep. */
    public static Solution solve(FlatMdp mdp, ValueIterationOptions options, SweepListener listener) {
        return solve(mdp, options, listener, MIN_NON_ZEROS_PER_THREAD);
    }

    static Solution solve(FlatMdp mdp, ValueIterationOptions o, SweepListener listener, long minNonZerosPerThread) {
        long start = System.nanoTime();
        int s = mdp.states;
        double gamma = o.gamma();
        double threshold = o.stopThreshold();
        double[] v = new double[s];
        double residual = Double.POSITIVE_INFINITY;
        int it = 0;
        boolean gaussSeidel = o.sweep() == Sweep.GAUSS_SEIDEL;
        long nnz = mdp.nonZeros();
        int threads = gaussSeidel ? 1
                : (int) Math.max(1, Math.min(o.threads(), Math.min(s, nnz / Math.max(1, minNonZerosPerThread))));
        // Gauss–Seidel updates v in place; a Jacobi sweep writes next, then the two swap
        double[] next = gaussSeidel ? v : new double[s];
        if (threads == 1) {
            while (it < o.maxIterations()) {
                long t0 = System.nanoTime();
                residual = sweep(0, s, mdp.actionCount, mdp.rowPtr, mdp.colIdx, mdp.prob, mdp.reward, gamma, v,
                        next);
                double[] t = v;
                v = next;
                next = t;
                it++;
                if (listener != null) {
                    listener.afterSweep(it, residual, System.nanoTime() - t0);
                }
                if (residual < threshold) {
                    break;
                }
            }
        } else {
            int[] bounds = chunks(mdp, threads);
            ExecutorService pool = Executors.newFixedThreadPool(threads - 1, r -> {
                Thread t = new Thread(r, "value-iteration");
                t.setDaemon(true);
                return t;
            });
            try {
                List<Future<Double>> futures = new ArrayList<>(threads - 1);
                while (it < o.maxIterations()) {
                    long t0 = System.nanoTime();
                    final double[] in = v;
                    final double[] out = next;
                    futures.clear();
                    for (int c = 1; c < threads; c++) {
                        final int lo = bounds[c];
                        final int hi = bounds[c + 1];
                        futures.add(pool.submit(() -> sweep(lo, hi, mdp.actionCount, mdp.rowPtr, mdp.colIdx,
                                mdp.prob, mdp.reward, gamma, in, out)));
                    }
                    double res = sweep(bounds[0], bounds[1], mdp.actionCount, mdp.rowPtr, mdp.colIdx, mdp.prob,
                            mdp.reward, gamma, in, out);
                    for (Future<Double> f : futures) {
                        res = Math.max(res, f.get());
                    }
                    residual = res;
                    v = out;
                    next = in;
                    it++;
                    if (listener != null) {
                        listener.afterSweep(it, residual, System.nanoTime() - t0);
                    }
                    if (residual < threshold) {
                        break;
                    }
                }
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new IllegalStateException("value iteration interrupted", e);
            } catch (ExecutionException e) {
                throw new IllegalStateException("value iteration worker failed", e.getCause());
            } finally {
                pool.shutdownNow();
            }
        }
        int[] policy = greedy(mdp, v, gamma);
        return new Solution(v, policy, it, residual, System.nanoTime() - start);
    }

    /** Chunk bounds over states with about equal non-zeros: chunk c is [b[c], b[c+1]). */
    static int[] chunks(FlatMdp mdp, int threads) {
        int[] b = new int[threads + 1];
        long nnz = mdp.nonZeros();
        int a = mdp.actionCount;
        int s = 0;
        for (int c = 1; c < threads; c++) {
            long target = nnz * c / threads;
            while (s < mdp.states && mdp.rowPtr[s * a] < target) {
                s++;
            }
            b[c] = s;
        }
        b[threads] = mdp.states;
        return b;
    }

    /**
     * One sweep over states [lo, hi): out[s] = R(s) + γ max_a Σ P·in. In place, in increasing state
     * order, when {@code in == out} (Gauss–Seidel). Returns max |out[s] − in[s]| over the chunk.
     *
     * <p>A Jacobi sweep walks the four quarters of the chunk side by side (states lo + i,
     * lo + q + i, lo + 2q + i, lo + 3q + i): four independent streams through the matrix keep more
     * cache misses in flight than one. Each state is computed exactly as in the in-place order (the same sums in the same
     * order), so the values do not depend on the walk.
     */
    static double sweep(int lo, int hi, int actions, int[] rowPtr, int[] col, double[] prob, double[] reward,
                        double gamma, double[] in, double[] out) {
        if (in == out) {
            return sweepInPlace(lo, hi, actions, rowPtr, col, prob, reward, gamma, in);
        }
        double res = 0;
        int q = (hi - lo) / 4;
        for (int i = 0; i < q; i++) {
            int s0 = lo + i;
            int s1 = s0 + q;
            int s2 = s1 + q;
            int s3 = s2 + q;
            int r0 = s0 * actions;
            int r1 = s1 * actions;
            int r2 = s2 * actions;
            int r3 = s3 * actions;
            double b0 = Double.NEGATIVE_INFINITY;
            double b1 = Double.NEGATIVE_INFINITY;
            double b2 = Double.NEGATIVE_INFINITY;
            double b3 = Double.NEGATIVE_INFINITY;
            for (int a = 0; a < actions; a++) {
                double x0 = rowSum(rowPtr[r0 + a], rowPtr[r0 + a + 1], col, prob, in);
                double x1 = rowSum(rowPtr[r1 + a], rowPtr[r1 + a + 1], col, prob, in);
                double x2 = rowSum(rowPtr[r2 + a], rowPtr[r2 + a + 1], col, prob, in);
                double x3 = rowSum(rowPtr[r3 + a], rowPtr[r3 + a + 1], col, prob, in);
                if (x0 > b0) {
                    b0 = x0;
                }
                if (x1 > b1) {
                    b1 = x1;
                }
                if (x2 > b2) {
                    b2 = x2;
                }
                if (x3 > b3) {
                    b3 = x3;
                }
            }
            double n0 = reward[s0] + gamma * b0;
            double n1 = reward[s1] + gamma * b1;
            double n2 = reward[s2] + gamma * b2;
            double n3 = reward[s3] + gamma * b3;
            res = Math.max(res, Math.max(Math.max(Math.abs(n0 - in[s0]), Math.abs(n1 - in[s1])),
                    Math.max(Math.abs(n2 - in[s2]), Math.abs(n3 - in[s3]))));
            out[s0] = n0;
            out[s1] = n1;
            out[s2] = n2;
            out[s3] = n3;
        }
        for (int s = lo + 4 * q; s < hi; s++) {
            int rs = s * actions;
            double bs = Double.NEGATIVE_INFINITY;
            for (int a = 0; a < actions; a++) {
                double x = rowSum(rowPtr[rs + a], rowPtr[rs + a + 1], col, prob, in);
                if (x > bs) {
                    bs = x;
                }
            }
            double ns = reward[s] + gamma * bs;
            res = Math.max(res, Math.abs(ns - in[s]));
            out[s] = ns;
        }
        return res;
    }

    /**
     * Σ prob[k] · v[col[k]] over k in [from, to), summed in increasing k from 0. Rows of one to
     * three successors (most of a grid's) are summed without a loop: the compiled loop's set-up
     * costs more than such a row.
     */
    private static double rowSum(int from, int to, int[] col, double[] prob, double[] v) {
        switch (to - from) {
            case 1:
                return 0.0 + prob[from] * v[col[from]];
            case 2: {
                double sum = 0.0 + prob[from] * v[col[from]];
                return sum + prob[from + 1] * v[col[from + 1]];
            }
            case 3: {
                double sum = 0.0 + prob[from] * v[col[from]];
                sum += prob[from + 1] * v[col[from + 1]];
                return sum + prob[from + 2] * v[col[from + 2]];
            }
            default: {
                double sum = 0;
                for (int k = from; k < to; k++) {
                    sum += prob[k] * v[col[k]];
                }
                return sum;
            }
        }
    }

    /**
     * max over the four rows rs … rs + 3 of their sums, the rows summed side by side (four
     * independent chains of additions) but each in increasing k from 0, as {@link #rowSum} does.
     */
    private static double bestOfFour(int[] rowPtr, int rs, int[] col, double[] prob, double[] v) {
        int k0 = rowPtr[rs];
        int e0 = rowPtr[rs + 1];
        int k1 = e0;
        int e1 = rowPtr[rs + 2];
        int k2 = e1;
        int e2 = rowPtr[rs + 3];
        int k3 = e2;
        int e3 = rowPtr[rs + 4];
        int n = Math.min(Math.min(e0 - k0, e1 - k1), Math.min(e2 - k2, e3 - k3));
        double s0 = 0;
        double s1 = 0;
        double s2 = 0;
        double s3 = 0;
        for (int j = 0; j < n; j++) {
            s0 += prob[k0 + j] * v[col[k0 + j]];
            s1 += prob[k1 + j] * v[col[k1 + j]];
            s2 += prob[k2 + j] * v[col[k2 + j]];
            s3 += prob[k3 + j] * v[col[k3 + j]];
        }
        for (int k = k0 + n; k < e0; k++) {
            s0 += prob[k] * v[col[k]];
        }
        for (int k = k1 + n; k < e1; k++) {
            s1 += prob[k] * v[col[k]];
        }
        for (int k = k2 + n; k < e2; k++) {
            s2 += prob[k] * v[col[k]];
        }
        for (int k = k3 + n; k < e3; k++) {
            s3 += prob[k] * v[col[k]];
        }
        double best = s0;
        if (s1 > best) {
            best = s1;
        }
        if (s2 > best) {
            best = s2;
        }
        if (s3 > best) {
            best = s3;
        }
        return best;
    }

    private static double sweepInPlace(int lo, int hi, int actions, int[] rowPtr, int[] col, double[] prob,
                                       double[] reward, double gamma, double[] v) {
        double res = 0;
        for (int s = lo; s < hi; s++) {
            int rs = s * actions;
            double best;
            if (actions == 4) {
                best = bestOfFour(rowPtr, rs, col, prob, v);
            } else {
                best = Double.NEGATIVE_INFINITY;
                for (int a = 0; a < actions; a++) {
                    double x = rowSum(rowPtr[rs + a], rowPtr[rs + a + 1], col, prob, v);
                    if (x > best) {
                        best = x;
                    }
                }
            }
            double nv = reward[s] + gamma * best;
            res = Math.max(res, Math.abs(nv - v[s]));
            v[s] = nv;
        }
        return res;
    }

    /** The greedy policy of {@code v} with the documented tie-break; NONE for excluded states. */
    static int[] greedy(FlatMdp mdp, double[] v, double gamma) {
        int a = mdp.actionCount;
        int[] policy = new int[mdp.states];
        double[] q = new double[a];
        for (int s = 0; s < mdp.states; s++) {
            if (!mdp.isIncluded(s)) {
                policy[s] = Policy.NONE;
                continue;
            }
            qValues(mdp, v, gamma, s, q);
            policy[s] = Greedy.select(q, a);
        }
        return policy;
    }

    /** q[a] = R(s) + γ Σ P(s'|s,a) v(s'). */
    static void qValues(FlatMdp mdp, double[] v, double gamma, int s, double[] q) {
        int a = mdp.actionCount;
        for (int ac = 0; ac < a; ac++) {
            int row = s * a + ac;
            double sum = 0;
            for (int k = mdp.rowPtr[row]; k < mdp.rowPtr[row + 1]; k++) {
                sum += mdp.prob[k] * v[mdp.colIdx[k]];
            }
            q[ac] = mdp.reward[s] + gamma * sum;
        }
    }
}
