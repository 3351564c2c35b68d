package io.github.qualmdp.dev;

import io.github.qualmdp.bn.CountTable;
import io.github.qualmdp.bn.Cpt;
import io.github.qualmdp.bn.Dbn;
import io.github.qualmdp.bn.DbnLearner;
import io.github.qualmdp.data.DiscreteDataset;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.learn.CompiledPolicy;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.mdp.FactoredMdp;
import io.github.qualmdp.mdp.FlatMdp;
import io.github.qualmdp.mdp.Solution;
import io.github.qualmdp.mdp.ValueIteration;
import io.github.qualmdp.qtree.Abstraction;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.QState;
import io.github.qualmdp.qtree.QTree;
import io.github.qualmdp.qtree.QualifiedDataset;

import java.util.ArrayList;
import java.util.List;

/** Experimental CPT smoothing of Q_t1 with a translation-invariant motion prior. */
final class Smooth {
    private Smooth() {
    }

    static LearnedModel motion(LearnedModel m, TransitionDataset data, double kappa) {
        return motion(m, data, kappa, 0);
    }

    /** Occupancy of the sample positions on a fine grid: a move whose path meets an unvisited cell is blocked. */
    static final class Occupancy {
        final double x0;
        final double y0;
        final double h;
        final int nx;
        final int ny;
        final boolean[] free;

        Occupancy(double[][] t, double[][] t1, Box dom, double h) {
            this.x0 = dom.lo(0);
            this.y0 = dom.lo(1);
            this.h = h;
            nx = Math.max(1, (int) Math.ceil((dom.hi(0) - x0) / h));
            ny = Math.max(1, (int) Math.ceil((dom.hi(1) - y0) / h));
            free = new boolean[nx * ny];
            for (double[][] c : new double[][][] {t, t1}) {
                for (int r = 0; r < c[0].length; r++) {
                    free[cell(c[0][r], c[1][r])] = true;
                }
            }
        }

        int cell(double x, double y) {
            int ix = Math.min(nx - 1, Math.max(0, (int) Math.floor((x - x0) / h)));
            int iy = Math.min(ny - 1, Math.max(0, (int) Math.floor((y - y0) / h)));
            return ix * ny + iy;
        }

        boolean pathFree(double ax, double ay, double bx, double by) {
            double len = Math.hypot(bx - ax, by - ay);
            int k = Math.max(1, (int) Math.ceil(len / (h / 2)));
            for (int i = 1; i <= k; i++) {
                double f = (double) i / k;
                if (!free[cell(ax + f * (bx - ax), ay + f * (by - ay))]) {
                    return false;
                }
            }
            return true;
        }
    }

    static LearnedModel motion(LearnedModel m, TransitionDataset data, double kappa, double occH) {
        long t0 = System.nanoTime();
        Abstraction ab = m.abstraction();
        QTree qt = ab.qtree();
        QualifiedDataset qd = ab.qualify(data);
        int[] idx = qt.schemaIndex(data.schema());
        int n = data.size();
        double[][] t = new double[idx.length][];
        double[][] t1 = new double[idx.length][];
        for (int v = 0; v < idx.length; v++) {
            t[v] = data.columnT(idx[v]);
            t1[v] = data.columnT1(idx[v]);
        }
        int[] act = data.actions();
        int A = data.schema().actions().size();
        int Q = qt.size();
        // positions per q-state
        int[] state = new int[n];
        double[] p = new double[idx.length];
        List<List<Integer>> pos = new ArrayList<>();
        for (int q = 0; q < Q; q++) {
            pos.add(new ArrayList<>());
        }
        for (int r = 0; r < n; r++) {
            for (int v = 0; v < p.length; v++) {
                p[v] = t[v][r];
            }
            state[r] = qt.lookup(p);
            pos.get(state[r]).add(r);
        }
        List<List<double[]>> disp = new ArrayList<>();
        for (int a = 0; a < A; a++) {
            disp.add(new ArrayList<>());
        }
        for (int r = 0; r < n; r++) {
            double[] d = new double[idx.length];
            boolean moved = false;
            for (int v = 0; v < d.length; v++) {
                d[v] = t1[v][r] - t[v][r];
                moved |= d[v] != 0;
            }
            if (moved) {
                disp.get(act[r]).add(d);
            }
        }
        Box dom = qt.domain();
        Occupancy occ = null;
        if (occH != 0) {
            double h = occH > 0 ? occH : Math.sqrt(-occH * dom.volume() / (2.0 * n));
            occ = new Occupancy(t, t1, dom, h);
        }
        List<Dbn> nets = new ArrayList<>();
        List<DbnLearner.Learned> learned = new ArrayList<>();
        for (int a = 0; a < A; a++) {
            DbnLearner.Learned l = m.dbns().get(a);
            Dbn dbn = l.dbn();
            int sl = dbn.sliceSize();
            int node = sl; // Q_t1
            Cpt old = dbn.cptOf(0);
            int[] par = old.parents();
            int qpos = -1;
            for (int i = 0; i < par.length; i++) {
                if (par[i] == 0) {
                    qpos = i;
                }
            }
            if (qpos < 0 || kappa == 0) {
                nets.add(dbn);
                learned.add(l);
                continue;
            }
            DiscreteDataset ds = qd.forAction(a);
            CountTable ct = CountTable.count(ds, node, par);
            int[] c = ct.counts();
            int r = old.cardinality();
            int rows = old.rows();
            int[] pc = old.parentCardinalities();
            double[][] prior = new double[Q][];
            double[] table = old.tableView().clone();
            int[] digits = new int[par.length];
            List<double[]> da = disp.get(a);
            for (int j = 0; j < rows; j++) {
                int q = digits[qpos];
                if (prior[q] == null) {
                    prior[q] = conv(pos.get(q), da, t, qt, dom, Q, occ);
                }
                int nij = 0;
                for (int k = 0; k < r; k++) {
                    nij += c[j * r + k];
                }
                double[] pr = prior[q];
                if (pr != null && kappa < 0) {
                    // Bayesian model averaging: motion prior (H0) vs local counts (H1)
                    double pi0 = -kappa >= 1 ? 0.9 : -kappa;
                    double eps = 1e-3;
                    double l0 = 0;
                    int support = 0;
                    double l1 = 0;
                    double alpha = 0.5;
                    for (int k = 0; k < r; k++) {
                        int ck = c[j * r + k];
                        if (ck > 0) {
                            l0 += ck * Math.log(Math.max(pr[k], eps));
                        }
                        if (ck > 0 || pr[k] > 0) {
                            support++;
                            l1 += lgamma(ck + alpha) - lgamma(alpha);
                        }
                    }
                    l1 += lgamma(support * alpha) - lgamma(nij + support * alpha);
                    double w0 = 1 / (1 + Math.exp(Math.log((1 - pi0) / pi0) + l1 - l0));
                    double tot = 0;
                    for (int k = 0; k < r; k++) {
                        table[j * r + k] = w0 * pr[k] + (1 - w0) * table[j * r + k];
                        tot += table[j * r + k];
                    }
                    for (int k = 0; k < r; k++) {
                        table[j * r + k] /= tot;
                    }
                } else if (pr != null) {
                    double tot = 0;
                    for (int k = 0; k < r; k++) {
                        table[j * r + k] = (c[j * r + k] + kappa * pr[k]) / (nij + kappa);
                        tot += table[j * r + k];
                    }
                    for (int k = 0; k < r; k++) {
                        table[j * r + k] /= tot;
                    }
                }
                for (int i = par.length - 1; i >= 0; i--) {
                    if (++digits[i] < pc[i]) {
                        break;
                    }
                    digits[i] = 0;
                }
            }
            List<Cpt> cpts = new ArrayList<>(dbn.cpts());
            cpts.set(0, new Cpt(node, par, pc, r, table));
            Dbn nd = new Dbn(dbn.action(), dbn.nodes(), sl, cpts);
            nets.add(nd);
            learned.add(new DbnLearner.Learned(nd, l.structure()));
        }
        List<QState> qs = qt.states();
        double[] rq = new double[qs.size()];
        for (int i = 0; i < rq.length; i++) {
            double rr = qs.get(i).reward();
            rq[i] = Double.isFinite(rr) ? rr : 0;
        }
        FactoredMdp full = FactoredMdp.withFactorReward(ab.factors(), nets, 0, rq);
        boolean[] seen = new boolean[full.stateCount()];
        int w = qd.factors().size();
        int[] vv = new int[w];
        for (int row = 0; row < qd.size(); row++) {
            for (int f = 0; f < w; f++) {
                vv[f] = qd.valueT(f, row);
            }
            seen[full.stateIndex(vv)] = true;
        }
        FactoredMdp mdp = full.restrictedToReachable(seen);
        long learnNanos = m.learnNanos() + System.nanoTime() - t0;
        long s0 = System.nanoTime();
        FlatMdp flat = FlatMdp.fromFactored(mdp);
        Solution sol = ValueIteration.solve(flat, m.options().solver());
        long solveNanos = System.nanoTime() - s0;
        CompiledPolicy policy = new CompiledPolicy(ab, data.schema().actions(), sol.policy());
        return new LearnedModel(m.kind(), ab, m.rewardTree(), learned, mdp, flat.nonZeros(), sol, policy, m.options(),
                learnNanos, solveNanos);
    }

    static double lgamma(double x) {
        return org.apache.commons.math3.special.Gamma.logGamma(x);
    }

    private static double[] conv(List<Integer> rows, List<double[]> disp, double[][] t, QTree qt, Box dom, int Q,
                                 Occupancy occ) {
        if (rows.isEmpty() || disp.isEmpty()) {
            return null;
        }
        int ns = Math.min(rows.size(), 48);
        int nd = Math.min(disp.size(), 96);
        double[] out = new double[Q];
        double[] p = new double[t.length];
        for (int i = 0; i < ns; i++) {
            int r = rows.get((int) ((long) i * rows.size() / ns));
            for (int k = 0; k < nd; k++) {
                double[] d = disp.get((int) ((long) k * disp.size() / nd));
                for (int v = 0; v < p.length; v++) {
                    p[v] = Math.max(dom.lo(v), Math.min(dom.hi(v), t[v][r] + d[v]));
                }
                if (occ != null && !occ.pathFree(t[0][r], t[1][r], p[0], p[1])) {
                    p[0] = t[0][r];
                    p[1] = t[1][r];
                }
                out[qt.lookup(p)] += 1;
            }
        }
        for (int q = 0; q < Q; q++) {
            out[q] /= ns * nd;
        }
        return out;
    }
}
