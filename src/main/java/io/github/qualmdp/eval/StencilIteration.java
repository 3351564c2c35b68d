package io.github.qualmdp.eval;

import io.github.qualmdp.mdp.Greedy;

import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;

/**
 * Matrix-free value iteration on an {@link OracleGrid}: Jacobi sweeps V<sub>k+1</sub>(s) = R(s) +
 * γ max<sub>a</sub> Σ<sub>o</sub> P(o) E<sub>d(a,o)</sub>(s) from V<sub>0</sub> = 0, where
 * E<sub>d</sub>(s) = Σ T(s, d)(s') V<sub>k</sub>(s') is computed for every cell at once as two 1-D
 * stencils (the y kernel within each column, then the x kernel across columns) and, for the
 * (cell, direction) pairs with explicit rows, from those rows. Stops when the residual
 * ‖V<sub>k+1</sub> − V<sub>k</sub>‖<sub>∞</sub> is below {@code threshold} or after
 * {@code maxSweeps}; the policy is greedy with respect to the returned values with the solvers' tie
 * rule ({@link Greedy}).
 *
 * <p>Columns are split into contiguous chunks over {@code threads} threads (the caller and
 * {@code threads − 1} workers); every cell is computed the same way whatever the split, so the result
 * is identical for every thread count.
 */
final class StencilIteration {
    private StencilIteration() {
    }

    /** Values, greedy policy, sweeps and final residual. */
    record Result(double[] values, int[] policy, int iterations, double residual) {
    }

    static Result solve(OracleGrid g, double gamma, double threshold, int maxSweeps, int threads) {
        return new Solver(g, gamma, Math.max(1, Math.min(threads, g.nx))).run(threshold, maxSweeps);
    }

    private static final class Solver {
        private final OracleGrid g;
        private final double gamma;
        private final int threads;
        private final int nx;
        private final int ny;
        private final int dirs;
        /** The distinct y kernels; {@code yOf[d]} is direction d's index among them. */
        private final AxisKernel[] yKernels;
        private final int[] yOf;
        private final int pad;
        /** yKernel-convolved values, one array per distinct y kernel. */
        private final double[][] conv;
        private final Scratch[] scratch;
        /** The translation-invariant form, when the grid has one; else null. */
        private final Uniform uniform;

        Solver(OracleGrid g, double gamma, int threads) {
            this.g = g;
            this.gamma = gamma;
            this.threads = threads;
            this.nx = g.nx;
            this.ny = g.ny;
            this.dirs = g.xKernel.length;
            Map<AxisKernel, Integer> ids = new IdentityHashMap<>();
            List<AxisKernel> ks = new ArrayList<>();
            yOf = new int[dirs];
            int p = 0;
            for (int d = 0; d < dirs; d++) {
                AxisKernel k = g.yKernel[d];
                Integer id = ids.get(k);
                if (id == null) {
                    id = ks.size();
                    ids.put(k, id);
                    ks.add(k);
                    p = Math.max(p, Math.max(Math.abs(k.lo), Math.abs(k.lo + k.band - 1)));
                }
                yOf[d] = id;
            }
            yKernels = ks.toArray(new AxisKernel[0]);
            pad = p;
            uniform = g.unit != null ? new Uniform(g) : null;
            conv = uniform != null ? null : new double[yKernels.length][nx * ny];
            int buffer = uniform != null ? uniform.paddedLength() : ny + 2 * pad;
            scratch = new Scratch[threads];
            for (int t = 0; t < threads; t++) {
                scratch[t] = new Scratch(buffer, dirs, ny, g.actions());
            }
        }

        Result run(double threshold, int maxSweeps) {
            int n = nx * ny;
            double[] v = new double[n];
            double[] next = new double[n];
            int[] policy = new int[n];
            double residual = Double.POSITIVE_INFINITY;
            int it = 0;
            ExecutorService pool = threads > 1 ? Executors.newFixedThreadPool(threads - 1, r -> {
                Thread t = new Thread(r, "oracle-sweep");
                t.setDaemon(true);
                return t;
            }) : null;
            try {
                while (it < maxSweeps) {
                    if (Thread.interrupted()) {
                        // the run that asked for the oracle failed and cancelled it
                        Thread.currentThread().interrupt();
                        throw new IllegalStateException("oracle value iteration interrupted");
                    }
                    residual = bellman(pool, v, next, null);
                    double[] t = v;
                    v = next;
                    next = t;
                    it++;
                    if (residual < threshold) {
                        break;
                    }
                }
                bellman(pool, v, null, policy);
            } finally {
                if (pool != null) {
                    pool.shutdownNow();
                }
            }
            return new Result(v, policy, it, residual);
        }

        /** One Bellman update of {@code in} into {@code out} (its residual), or, with out null, the greedy policy. */
        private double bellman(ExecutorService pool, double[] in, double[] out, int[] policy) {
            if (uniform != null) {
                parallel(pool, nx, (lo, hi, t) -> uniform.convolveY(lo, hi, in, scratch[t].padded));
                parallel(pool, uniform.rows, (lo, hi, t) -> uniform.convolveX(lo, hi));
            } else {
                parallel(pool, nx, (lo, hi, t) -> {
                    convolveY(lo, hi, in, scratch[t]);
                    return 0.0;
                });
            }
            return parallel(pool, nx, (lo, hi, t) -> combine(lo, hi, in, out, policy, scratch[t]));
        }

        interface Chunk {
            double run(int lo, int hi, int thread);
        }

        /** Runs {@code task} over [0, n) split in chunks over all threads; the max of the chunks' results. */
        private double parallel(ExecutorService pool, int n, Chunk task) {
            if (pool == null) {
                return task.run(0, n, 0);
            }
            List<Future<Double>> fs = new ArrayList<>(threads - 1);
            for (int t = 1; t < threads; t++) {
                final int tt = t;
                fs.add(pool.submit(() -> task.run(bound(n, tt), bound(n, tt + 1), tt)));
            }
            double r = task.run(bound(n, 0), bound(n, 1), 0);
            try {
                for (Future<Double> f : fs) {
                    r = Math.max(r, f.get());
                }
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new IllegalStateException("oracle value iteration interrupted", e);
            } catch (ExecutionException e) {
                throw new IllegalStateException("oracle value iteration worker failed", e.getCause());
            }
            return r;
        }

        private int bound(int n, int t) {
            return (int) ((long) n * t / threads);
        }

        /** conv[m] for columns [lo, hi): the y kernel m applied within each column of {@code v}. */
        private void convolveY(int lo, int hi, double[] v, Scratch s) {
            double[] buf = s.padded;
            for (int ix = lo; ix < hi; ix++) {
                int base = ix * ny;
                System.arraycopy(v, base, buf, pad, ny);
                double first = v[base];
                double last = v[base + ny - 1];
                for (int i = 0; i < pad; i++) {
                    buf[i] = first;
                    buf[pad + ny + i] = last;
                }
                for (int m = 0; m < yKernels.length; m++) {
                    AxisKernel k = yKernels[m];
                    double[] out = conv[m];
                    double[] w = k.w;
                    java.util.Arrays.fill(out, base, base + ny, 0.0);
                    for (int b = 0; b < k.band; b++) {
                        multiplyAdd(out, base, w, b * ny, buf, pad + k.lo + b, ny);
                    }
                }
            }
        }

        /** E_d of column ix: the x kernel of d over conv (the y kernel of d applied within the columns). */
        private void expectation(int d, int ix, double[] ed) {
            AxisKernel k = g.xKernel[d];
            double[] src = conv[yOf[d]];
            java.util.Arrays.fill(ed, 0.0);
            for (int a = 0; a < k.band; a++) {
                double wa = k.w[a * nx + ix];
                if (wa == 0) {
                    continue;
                }
                axpy(ed, 0, wa, src, Math.min(nx - 1, Math.max(0, ix + k.lo + a)) * ny, ny);
            }
        }

        /**
         * For columns [lo, hi): E_d by the x kernels over conv (explicit rows from {@code v}), then
         * either the Bellman update into {@code out} (returning the chunk's residual) or, when
         * {@code out} is null, the greedy action into {@code policy}.
         */
        private double combine(int lo, int hi, double[] v, double[] out, int[] policy, Scratch s) {
            double res = 0;
            double[][] e = s.e;
            int actions = g.actions();
            for (int ix = lo; ix < hi; ix++) {
                int base = ix * ny;
                for (int d = 0; d < dirs; d++) {
                    if (uniform != null) {
                        uniform.expectation(d, ix, e[d]);
                    } else {
                        expectation(d, ix, e[d]);
                    }
                    explicitRows(g.explicit[d], ix, base, v, e[d]);
                }
                if (out == null) {
                    greedy(base, e, s.q, policy);
                    continue;
                }
                double[] best = s.best;
                for (int a = 0; a < actions; a++) {
                    int[] dd = g.outcomeDirection[a];
                    double[] p = g.outcomeProbability[a];
                    mix(best, a == 0, p[0], e[dd[0]], p[1], e[dd[1]], p[2], e[dd[2]], ny);
                }
                res = Math.max(res, update(g.reward, base, gamma, best, v, out, ny));
            }
            return res;
        }

        /** The greedy actions of column {@code base / ny} into {@code policy}. */
        private void greedy(int base, double[][] e, double[] q, int[] policy) {
            int actions = g.actions();
            for (int iy = 0; iy < ny; iy++) {
                int c = base + iy;
                for (int a = 0; a < actions; a++) {
                    double[] p = g.outcomeProbability[a];
                    int[] dd = g.outcomeDirection[a];
                    q[a] = g.reward[c] + gamma * (p[0] * e[dd[0]][iy] + p[1] * e[dd[1]][iy] + p[2] * e[dd[2]][iy]);
                }
                policy[c] = Greedy.select(q, actions);
            }
        }
    }

    // Small kernels, shared by both sweeps: each is compiled once and early.

    /** y[yo + i] += a · x[xo + i] for i in [0, n). */
    static void axpy(double[] y, int yo, double a, double[] x, int xo, int n) {
        for (int i = 0; i < n; i++) {
            y[yo + i] += a * x[xo + i];
        }
    }

    /** y[yo + i] += w[wo + i] · x[xo + i] for i in [0, n). */
    static void multiplyAdd(double[] y, int yo, double[] w, int wo, double[] x, int xo, int n) {
        for (int i = 0; i < n; i++) {
            y[yo + i] += w[wo + i] * x[xo + i];
        }
    }

    /** best[i] = (first ? · : max(best[i], ·)) of p0·e0[i] + p1·e1[i] + p2·e2[i], for i in [0, n). */
    static void mix(double[] best, boolean first, double p0, double[] e0, double p1, double[] e1, double p2,
                    double[] e2, int n) {
        if (first) {
            for (int i = 0; i < n; i++) {
                best[i] = p0 * e0[i] + p1 * e1[i] + p2 * e2[i];
            }
        } else {
            for (int i = 0; i < n; i++) {
                best[i] = Math.max(best[i], p0 * e0[i] + p1 * e1[i] + p2 * e2[i]);
            }
        }
    }

    /** out[base + i] = reward[base + i] + γ·best[i] for i in [0, n); the largest change from v. */
    static double update(double[] reward, int base, double gamma, double[] best, double[] v, double[] out, int n) {
        double res = 0;
        for (int i = 0; i < n; i++) {
            double nv = reward[base + i] + gamma * best[i];
            res = Math.max(res, Math.abs(nv - v[base + i]));
            out[base + i] = nv;
        }
        return res;
    }

    /** ed[cell − base] = Σ P V over the explicit rows of column ix. */
    static void explicitRows(ObstacleRows x, int ix, int base, double[] v, double[] ed) {
        for (int r = x.firstOfColumn[ix]; r < x.firstOfColumn[ix + 1]; r++) {
            double sum = 0;
            for (int j = x.ptr[r]; j < x.ptr[r + 1]; j++) {
                sum += x.p[j] * v[x.col[j]];
            }
            ed[x.cells[r] - base] = sum;
        }
    }

    /**
     * The sweep of a translation-invariant grid: one kernel w (offsets lo … lo+band−1) on both axes,
     * a step of m cells. With D = K<sub>x</sub> K<sub>y</sub> V over the grid extended by m cells on
     * each side (V read at clamped indices: the area clips every move into its edge cells), a move
     * along d from cell (ix, iy) has E<sub>d</sub>(ix, iy) = D(ix + m·dx, iy + m·dy): two 1-D
     * stencils per sweep serve all four directions.
     */
    private static final class Uniform {
        private final int nx;
        private final int ny;
        private final int m;
        private final int lo;
        private final int band;
        private final double[] w;
        /** Rows of D (ix from −m to nx + m − 1) and their length (iy from −m to ny + m − 1). */
        final int rows;
        private final int len;
        /** y-convolved values: nx columns of len. */
        private final double[] y;
        /** D: rows × len. */
        private final double[] d;
        /** Offset into D of E_dir at cell (0, 0). */
        private final int[] origin;
        private final int reach;

        Uniform(OracleGrid g) {
            nx = g.nx;
            ny = g.ny;
            m = g.shiftCells;
            lo = g.unit.lo;
            band = g.unit.band;
            w = new double[band];
            for (int k = 0; k < band; k++) {
                w[k] = g.unit.weight(k, 0);
            }
            rows = nx + 2 * m;
            len = ny + 2 * m;
            y = new double[nx * len];
            d = new double[rows * len];
            reach = m + Math.max(Math.abs(lo), Math.abs(lo + band - 1));
            int dirs = g.xKernel.length;
            origin = new int[dirs];
            for (int dir = 0; dir < dirs; dir++) {
                double[] u = io.github.qualmdp.sim.World.unit(dir);
                int dx = (int) Math.signum(u[0]) * m;
                int dy = (int) Math.signum(u[1]) * m;
                origin[dir] = (m + dx) * len + (m + dy);
            }
        }

        int paddedLength() {
            return ny + 2 * reach;
        }

        /** y for columns [lo, hi): y(ix, iy) = Σ_l w[l] V(ix, clamp(iy + lo + l)), iy from −m. */
        double convolveY(int from, int to, double[] v, double[] buf) {
            for (int ix = from; ix < to; ix++) {
                int base = ix * ny;
                System.arraycopy(v, base, buf, reach, ny);
                double first = v[base];
                double last = v[base + ny - 1];
                for (int i = 0; i < reach; i++) {
                    buf[i] = first;
                    buf[reach + ny + i] = last;
                }
                int out = ix * len;
                java.util.Arrays.fill(y, out, out + len, 0.0);
                for (int l = 0; l < band; l++) {
                    axpy(y, out, w[l], buf, reach - m + lo + l, len);
                }
            }
            return 0;
        }

        /** D for rows [from, to) (row r is ix = r − m): D(ix, ·) = Σ_k w[k] y(clamp(ix + lo + k), ·). */
        double convolveX(int from, int to) {
            for (int r = from; r < to; r++) {
                int ix = r - m;
                int out = r * len;
                java.util.Arrays.fill(d, out, out + len, 0.0);
                for (int k = 0; k < band; k++) {
                    axpy(d, out, w[k], y, Math.min(nx - 1, Math.max(0, ix + lo + k)) * len, len);
                }
            }
            return 0;
        }

        /** E_dir of column ix into ed. */
        void expectation(int dir, int ix, double[] ed) {
            System.arraycopy(d, origin[dir] + ix * len, ed, 0, ny);
        }
    }

    /** Per-thread buffers. */
    private static final class Scratch {
        final double[] padded;
        final double[][] e;
        final double[] q;
        final double[] best;

        Scratch(int padded, int dirs, int ny, int actions) {
            this.padded = new double[padded];
            this.best = new double[ny];
            this.e = new double[dirs][ny];
            this.q = new double[actions];
        }
    }
}
