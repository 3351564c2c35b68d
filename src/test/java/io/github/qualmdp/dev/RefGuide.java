package io.github.qualmdp.dev;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.learn.ModelKind;
import io.github.qualmdp.mdp.FlatMdp;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.QState;
import io.github.qualmdp.qtree.QTree;
import io.github.qualmdp.refine.RefineOptions;
import io.github.qualmdp.refine.Refiner;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/** Experimental: q-states chosen to keep a fine reference model's policy (policy-loss tree on its Q). */
final class RefGuide {
    record Opts(double refCell, int budget, int minSamples, double minSideSteps, double leafSteps, boolean walls,
                double valueTie) {
    }

    static LearnedModel refine(Variants.Ctx c, LearnOptions learn, Opts o) {
        long t0 = System.nanoTime();
        TransitionDataset data = c.data();
        LearnedModel ref = Learner.grid(data, o.refCell(), learn);
        FlatMdp flat = FlatMdp.fromFactored(ref.mdp());
        double[] v = ref.solution().values();
        double gamma = learn.solver().gamma();
        int A = flat.actionCount();
        int n = data.size();
        double[][] q = new double[n][A];
        double[] st = new double[data.schema().size()];
        for (int r = 0; r < n; r++) {
            for (int k = 0; k < st.length; k++) {
                st[k] = data.valueT(k, r);
            }
            int s = ref.policy().stateOf(st);
            for (int a = 0; a < A; a++) {
                if (!flat.isIncluded(s)) {
                    q[r][a] = 0;
                    continue;
                }
                int[] succ = flat.successors(s, a);
                double[] p = flat.probabilities(s, a);
                double sum = flat.reward(s);
                for (int i = 0; i < succ.length; i++) {
                    sum += gamma * p[i] * v[succ[i]];
                }
                q[r][a] = sum;
            }
        }
        // start: the base tree, slivers undone, walls first (the shipped refiner with walls alone)
        QTree qt;
        if (o.walls()) {
            RefineOptions w = RefineOptions.defaults().withCriteria(java.util.Set.of(io.github.qualmdp.refine.Criterion.WALL))
                    .withMaxQStates(o.budget() / 2);
            w = new RefineOptions(w.criteria(), w.maxQStates(), w.minSamples(), w.sideShare(), w.minGain(), w.maxRounds(),
                    w.splitsPerRound(), w.capSteps(), w.rewardSteps(), w.minSideSteps(), o.leafSteps(), 0.5, 0.5);
            qt = Refiner.refine(c.q(), data, w).model().abstraction().qtree();
        } else {
            Variants.Cols cols0 = new Variants.Cols(data, c.q().abstraction().qtree());
            qt = c.q().abstraction().qtree().withoutThinSplits(o.leafSteps() * cols0.step).withStatistics(data);
        }
        Variants.Cols cols = new Variants.Cols(data, qt);
        double minSide = o.minSideSteps() * cols.step;
        List<Variants.Leaf> leaves = new ArrayList<>();
        int[] state = new int[n];
        double[] p = new double[cols.t.length];
        for (int r = 0; r < n; r++) {
            for (int k = 0; k < p.length; k++) {
                p[k] = cols.t[k][r];
            }
            state[r] = qt.lookup(p);
        }
        for (QState s : qt.states()) {
            leaves.add(new Variants.Leaf(s.box(), Variants.rowsOf(state, s.id()), s.reward()));
        }
        for (Variants.Leaf l : leaves) {
            l.best = best(l, cols, q, o.minSamples(), minSide, o.valueTie());
        }
        while (leaves.size() < o.budget()) {
            int bi = -1;
            for (int i = 0; i < leaves.size(); i++) {
                Variants.Cand b = leaves.get(i).best;
                if (b != null && (bi < 0 || b.gain() > leaves.get(bi).best.gain())) {
                    bi = i;
                }
            }
            if (bi < 0) {
                break;
            }
            Variants.Cand b = leaves.get(bi).best;
            qt = qt.split(bi, b.var(), b.thr());
            Variants.split(leaves, bi, b.var(), b.thr(), cols);
            leaves.get(bi).best = best(leaves.get(bi), cols, q, o.minSamples(), minSide, o.valueTie());
            leaves.get(bi + 1).best = best(leaves.get(bi + 1), cols, q, o.minSamples(), minSide, o.valueTie());
        }
        qt = qt.withStatistics(data);
        return Learner.fromQTree(ModelKind.REFINED, data, qt, c.q().rewardTree(), learn, t0);
    }

    /** The split with the largest reduction of the policy loss sum_i (max_a Q_i - Q_i(a_side)). */
    static Variants.Cand best(Variants.Leaf l, Variants.Cols cols, double[][] q, int minSamples, double minSide,
                              double valueTie) {
        int n = l.rows.length;
        if (n < 2 * minSamples) {
            return null;
        }
        int A = q[0].length;
        double[] all = new double[A];
        double[] allV = new double[2];
        for (int r : l.rows) {
            double m = Double.NEGATIVE_INFINITY;
            for (int a = 0; a < A; a++) {
                all[a] += q[r][a];
                m = Math.max(m, q[r][a]);
            }
            allV[0] += m;
            allV[1] += m * m;
        }
        double parent = max(all);
        Variants.Cand best = null;
        double[] left = new double[A];
        Integer[] order = new Integer[n];
        for (int v = 0; v < cols.t.length; v++) {
            double[] col = cols.t[v];
            for (int i = 0; i < n; i++) {
                order[i] = l.rows[i];
            }
            Arrays.sort(order, (a, b) -> {
                int cmp = Double.compare(col[a], col[b]);
                return cmp != 0 ? cmp : Integer.compare(a, b);
            });
            Arrays.fill(left, 0);
            double lv = 0;
            double lvv = 0;
            for (int i = 0; i < n - 1; i++) {
                int r = order[i];
                double m = Double.NEGATIVE_INFINITY;
                for (int a = 0; a < A; a++) {
                    left[a] += q[r][a];
                    m = Math.max(m, q[r][a]);
                }
                lv += m;
                lvv += m * m;
                int k = i + 1;
                if (k < minSamples || n - k < minSamples) {
                    continue;
                }
                double x0 = col[r];
                double x1 = col[order[i + 1]];
                if (!(x1 > x0)) {
                    continue;
                }
                double thr = x0 + (x1 - x0) / 2;
                if (!(thr > x0 && thr < x1) || thr - l.box.lo(v) < minSide || l.box.hi(v) - thr < minSide) {
                    continue;
                }
                double bl = Double.NEGATIVE_INFINITY;
                double br = Double.NEGATIVE_INFINITY;
                for (int a = 0; a < A; a++) {
                    bl = Math.max(bl, left[a]);
                    br = Math.max(br, all[a] - left[a]);
                }
                double gain = bl + br - parent;
                if (valueTie > 0) {
                    // value SSE reduction of max_a Q, scaled
                    double rv = allV[0] - lv;
                    double rvv = allV[1] - lvv;
                    double sse = (allV[1] - allV[0] * allV[0] / n) - ((lvv - lv * lv / k) + (rvv - rv * rv / (n - k)));
                    gain += valueTie * sse;
                }
                if (gain > 1e-9 && (best == null || gain > best.gain())) {
                    best = new Variants.Cand(v, thr, gain);
                }
            }
        }
        return best;
    }

    private static double max(double[] x) {
        double m = Double.NEGATIVE_INFINITY;
        for (double d : x) {
            m = Math.max(m, d);
        }
        return m;
    }
}
