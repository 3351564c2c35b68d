package io.github.qualmdp.dev;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.eval.Oracle;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.learn.ModelKind;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.QState;
import io.github.qualmdp.qtree.QTree;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;

/** Experimental refinements for the dev harness. */
final class Variants {
    record Ctx(TransitionDataset data, LearnedModel q, LearnedModel grid, Oracle oracle) {
    }

    interface V {
        LearnedModel apply(Ctx c);
    }

    static void register(Map<String, V> m) {
        for (int b : new int[] {64, 96, 128}) {
            m.put("vg" + b, c -> vref(c, Ref.GRID, b, 40, 1.5, 1));
            m.put("vo" + b, c -> vref(c, Ref.ORACLE, b, 40, 1.5, 1));
            m.put("vgr" + b, c -> vref(c, Ref.GRID, b, 40, 0, 1));
        }
        for (int b : new int[] {64, 96, 128}) {
            m.put("po" + b, c -> vref(c, Ref.ORACLE, b, 40, 1.5, 1, true, 10));
            m.put("pg" + b, c -> vref(c, Ref.GRID, b, 40, 1.5, 1, true, 10));
        }
        for (int b : new int[] {64, 96, 128}) {
            m.put("to" + b, c -> vref(c, Ref.ORACLE, b, 40, 1.5, 1, false, -1));
            m.put("tg" + b, c -> vref(c, Ref.GRID, b, 40, 1.5, 1, false, -1));
        }
        for (int b : new int[] {64, 96, 128}) {
            for (int k = 2; k <= 4; k++) {
                int kk = k;
                m.put("f" + k + "o" + b, c -> vref(c, Ref.ORACLE, b, 40, 1.5, 1, false, -kk));
                m.put("f" + k + "g" + b, c -> vref(c, Ref.GRID, b, 40, 1.5, 1, false, -kk));
            }
        }
        for (double k : new double[] {0.5, 1, 2, 4, 8}) {
            String ks = k == (int) k ? Integer.toString((int) k) : Double.toString(k);
            m.put("gridk" + ks, c -> Smooth.motion(c.grid(), c.data(), k));
            m.put("oldk" + ks, c -> Smooth.motion(io.github.qualmdp.refine.Refiner.refine(c.q(), c.data(),
                    io.github.qualmdp.refine.RefineOptions.defaults()).model(), c.data(), k));
        }
        for (double k : new double[] {2, 8, 32}) {
            for (double h : new double[] {-3, -6, -12}) {
                String ks = Integer.toString((int) k) + "h" + (int) -h;
                m.put("gridk" + ks, c -> Smooth.motion(c.grid(), c.data(), k, h));
                m.put("oldk" + ks, c -> Smooth.motion(io.github.qualmdp.refine.Refiner.refine(c.q(), c.data(),
                        io.github.qualmdp.refine.RefineOptions.defaults()).model(), c.data(), k, h));
            }
        }
        for (double h : new double[] {0, -6}) {
            for (double pi : new double[] {0.5, 0.9, 0.99}) {
                String ks = "b" + (int) (pi * 100) + "h" + (int) -h;
                m.put("grid" + ks, c -> Smooth.motion(c.grid(), c.data(), -pi, h));
                m.put("old" + ks, c -> Smooth.motion(io.github.qualmdp.refine.Refiner.refine(c.q(), c.data(),
                        io.github.qualmdp.refine.RefineOptions.defaults()).model(), c.data(), -pi, h));
            }
        }
        m.put("r2", c -> R2.refine(c, R2.defaults()));
        m.put("r2ns", c -> R2.refine(c, new R2.Opts(96, 30, 1.5, 1, 20, 20, 4, false, 0, 40, false, false)));
        m.put("r2c3", c -> R2.refine(c, new R2.Opts(96, 30, 1.5, 1, 20, 20, 4, true, 3, 40, false, false)));
        m.put("r2m40", c -> R2.refine(c, new R2.Opts(96, 40, 1.5, 1, 20, 20, 4, true, 0, 40, false, false)));
        m.put("r2v50", c -> R2.refine(c, new R2.Opts(96, 30, 1.5, 1, 20, 50, 4, true, 0, 40, false, false)));
        m.put("r2d50", c -> R2.refine(c, new R2.Opts(96, 30, 1.5, 1, 50, 20, 4, true, 0, 40, false, false)));
        m.put("r2dm", c -> R2.refine(c, new R2.Opts(96, 30, 1.5, 1, 20, 20, 4, true, 0, 40, true, false)));
        m.put("r2g", c -> R2.refine(c, new R2.Opts(96, 40, 1.5, 1, 20, 0, 4, true, 3, 40, false, true)));
        m.put("r2gc4", c -> R2.refine(c, new R2.Opts(96, 40, 1.5, 1, 20, 0, 4, true, 4, 40, false, true)));
        m.put("r2gc6", c -> R2.refine(c, new R2.Opts(96, 40, 1.5, 1, 20, 0, 4, true, 6, 40, false, true)));
        m.put("r2gd50", c -> R2.refine(c, new R2.Opts(96, 40, 1.5, 1, 50, 0, 4, true, 4, 40, false, true)));
        for (int ms : new int[] {5, 10, 20}) {
            m.put("oldm" + ms, c -> io.github.qualmdp.refine.Refiner.refine(c.q(), c.data(), withMin(ms)).model());
            m.put("oldm" + ms + "k2h6", c -> Smooth.motion(io.github.qualmdp.refine.Refiner.refine(c.q(), c.data(),
                    withMin(ms)).model(), c.data(), 2, -6));
        }
        m.put("gridM", c -> Learner.grid(c.data(), 0.5, c.q().options().withMotion(io.github.qualmdp.motion.MotionPrior.defaults())));
        for (int ms : new int[] {10, 20, 40}) {
            m.put("oldm" + ms + "M", c -> io.github.qualmdp.refine.Refiner.refine(Learner.qualitative(c.data(),
                    c.q().options().withMotion(io.github.qualmdp.motion.MotionPrior.defaults())), c.data(), withMin(ms)).model());
        }
        m.put("gridM48", c -> Learner.grid(c.data(), 0.5, c.q().options().withMotion(new io.github.qualmdp.motion.MotionPrior(2, 6, 48, 96))));
        m.put("gridM128", c -> Learner.grid(c.data(), 0.5, c.q().options().withMotion(new io.github.qualmdp.motion.MotionPrior(2, 6, 128, 256))));
        io.github.qualmdp.motion.MotionPrior mp = io.github.qualmdp.motion.MotionPrior.defaults();
        m.put("new", c -> io.github.qualmdp.refine.Refiner.refine(c.q(), c.data(), io.github.qualmdp.refine.RefineOptions.defaults()).model());
        m.put("newM", c -> io.github.qualmdp.refine.Refiner.refine(c.q(), c.data(), io.github.qualmdp.refine.RefineOptions.defaults(),
                c.q().options().withMotion(mp)).model());
        m.put("newMl0", c -> io.github.qualmdp.refine.Refiner.refine(c.q(), c.data(), lopt(0, 1.5),
                c.q().options().withMotion(mp)).model());
        m.put("newMl1", c -> io.github.qualmdp.refine.Refiner.refine(c.q(), c.data(), lopt(1, 1.5),
                c.q().options().withMotion(mp)).model());
        m.put("newMr1", c -> io.github.qualmdp.refine.Refiner.refine(c.q(), c.data(), lopt(0.5, 1),
                c.q().options().withMotion(mp)).model());
        for (double vc : new double[] {2, 3, 4, 6}) {
            io.github.qualmdp.motion.MotionPrior pv = new io.github.qualmdp.motion.MotionPrior(2, vc, 32, 64);
            m.put("gridV" + (int) vc, c -> Learner.grid(c.data(), 0.5, c.q().options().withMotion(pv)));
            m.put("refV" + (int) vc, c -> io.github.qualmdp.refine.Refiner.refine(c.q(), c.data(), lopt(1, 1.5),
                    c.q().options().withMotion(pv)).model());
        }
        for (double cell : new double[] {0.25, 0.333, 1.0}) {
            io.github.qualmdp.motion.MotionPrior pv = new io.github.qualmdp.motion.MotionPrior(2, 3, 32, 64);
            m.put("grid" + (int) (cell * 100) + "V3", c -> Learner.grid(c.data(), cell, c.q().options().withMotion(pv)));
        }
        io.github.qualmdp.motion.MotionPrior p3 = new io.github.qualmdp.motion.MotionPrior(2, 3, 32, 64);
        m.put("rg50", c -> RefGuide.refine(c, c.q().options().withMotion(p3), new RefGuide.Opts(0.5, 96, 5, 0.5, 1, false, 0)));
        m.put("rg25", c -> RefGuide.refine(c, c.q().options().withMotion(p3), new RefGuide.Opts(0.25, 96, 5, 0.5, 1, false, 0)));
        m.put("rg25w", c -> RefGuide.refine(c, c.q().options().withMotion(p3), new RefGuide.Opts(0.25, 96, 5, 0.5, 1, true, 0)));
        m.put("rg25m20", c -> RefGuide.refine(c, c.q().options().withMotion(p3), new RefGuide.Opts(0.25, 96, 20, 0.5, 1, false, 0)));
        m.put("rg25s1", c -> RefGuide.refine(c, c.q().options().withMotion(p3), new RefGuide.Opts(0.25, 96, 5, 1, 1, false, 0)));
        m.put("rg25wt", c -> RefGuide.refine(c, c.q().options().withMotion(p3), new RefGuide.Opts(0.25, 96, 5, 0.5, 1, true, 1e-4)));
        m.put("rg33wt", c -> RefGuide.refine(c, c.q().options().withMotion(p3), new RefGuide.Opts(0.333, 96, 5, 0.5, 1, true, 1e-4)));
        m.put("rg25wm10", c -> RefGuide.refine(c, c.q().options().withMotion(p3), new RefGuide.Opts(0.25, 96, 10, 0.5, 1, true, 1e-4)));
        for (String crit : new String[] {"wall,reference", "reward-size,wall,reference", "wall,reference,gradient",
                "reward-size,wall,size-cap,reference"}) {
            String key = "P" + crit.replace("reward-size", "r").replace("wall", "w").replace("reference", "f")
                    .replace("gradient", "g").replace("size-cap", "c").replace(",", "");
            m.put(key, c -> io.github.qualmdp.refine.Refiner.refine(c.q(), c.data(),
                    lopt(1, 1.5).withCriteria(io.github.qualmdp.refine.RefineOptions.parseCriteria(crit)),
                    c.q().options().withMotion(p3)).model());
        }
        for (double share : new double[] {0.1, 0.3}) {
            for (double side : new double[] {0.5, 1}) {
                String key = "Q" + (int) (share * 10) + "s" + (int) (side * 10);
                m.put(key, c -> io.github.qualmdp.refine.Refiner.refine(c.q(), c.data(), opt(
                        "wall,reference", share, side, 0.5), c.q().options().withMotion(p3)).model());
            }
        }
        for (double ref : new double[] {0, 0.5, 1}) {
            String key = "W" + (int) (ref * 10);
            m.put(key, c -> {
                io.github.qualmdp.refine.RefineOptions d = io.github.qualmdp.refine.RefineOptions.defaults();
                io.github.qualmdp.refine.RefineOptions o = new io.github.qualmdp.refine.RefineOptions(
                        io.github.qualmdp.refine.RefineOptions.parseCriteria("wall,reference"), d.maxQStates(), 0, 0.8,
                        d.minGain(), d.maxRounds(), d.splitsPerRound(), d.capSteps(), d.rewardSteps(), 1, 1, ref, 0.5);
                return io.github.qualmdp.refine.Refiner.refine(c.q(), c.data(), o, c.q().options().withMotion(p3)).model();
            });
        }
        m.put("rg50w", c -> RefGuide.refine(c, c.q().options().withMotion(p3), new RefGuide.Opts(0.5, 96, 5, 0.5, 1, true, 0)));
        m.put("vg96m20", c -> vref(c, Ref.GRID, 96, 20, 1.5, 1));
        m.put("vg96m60", c -> vref(c, Ref.GRID, 96, 60, 1.5, 1));
        m.put("vg96s0", c -> vref(c, Ref.GRID, 96, 40, 1.5, 0));
    }

    enum Ref { GRID, ORACLE }

    static io.github.qualmdp.refine.RefineOptions lopt(double leaf, double reward) {
        io.github.qualmdp.refine.RefineOptions d = io.github.qualmdp.refine.RefineOptions.defaults();
        return new io.github.qualmdp.refine.RefineOptions(d.criteria(), d.maxQStates(), d.minSamples(), d.sideShare(),
                d.minGain(), d.maxRounds(), d.splitsPerRound(), d.capSteps(), reward, d.minSideSteps(), leaf, 0.5, 0.5);
    }

    static io.github.qualmdp.refine.RefineOptions opt(String crit, double share, double side, double structure) {
        io.github.qualmdp.refine.RefineOptions d = io.github.qualmdp.refine.RefineOptions.defaults();
        return new io.github.qualmdp.refine.RefineOptions(io.github.qualmdp.refine.RefineOptions.parseCriteria(crit),
                d.maxQStates(), 0, share, d.minGain(), d.maxRounds(), d.splitsPerRound(), d.capSteps(), d.rewardSteps(),
                side, 1, 0.5, structure);
    }

    static io.github.qualmdp.refine.RefineOptions withMin(int ms) {
        io.github.qualmdp.refine.RefineOptions d = io.github.qualmdp.refine.RefineOptions.defaults();
        return d.withMinSamples(ms);
    }

    /** Columns the split search needs. */
    static final class Cols {
        final double[][] t;
        final double[][] t1;
        final int[] action;
        final double[] reward;
        final int actions;
        final double step;

        Cols(TransitionDataset data, QTree qt) {
            int[] idx = qt.schemaIndex(data.schema());
            t = new double[idx.length][];
            t1 = new double[idx.length][];
            for (int v = 0; v < idx.length; v++) {
                t[v] = data.columnT(idx[v]);
                t1[v] = data.columnT1(idx[v]);
            }
            action = data.actions();
            reward = data.rewards();
            actions = data.schema().actions().size();
            double[] d = new double[action.length];
            int k = 0;
            for (int r = 0; r < action.length; r++) {
                double m = 0;
                for (int v = 0; v < t.length; v++) {
                    m = Math.max(m, Math.abs(t1[v][r] - t[v][r]));
                }
                if (m > 0) {
                    d[k++] = m;
                }
            }
            double[] s = Arrays.copyOf(d, k);
            Arrays.sort(s);
            step = k == 0 ? 1 : s[k / 2];
        }
    }

    record Cand(int var, double thr, double gain) {
    }

    static final class Leaf {
        Box box;
        int[] rows;
        Cand best;
        double reward;

        Leaf(Box box, int[] rows, double reward) {
            this.box = box;
            this.rows = rows;
            this.reward = reward;
        }
    }

    static LearnedModel vref(Ctx c, Ref ref, int budget, int minSamples, double rewardSteps, double minSideSteps) {
        return vref(c, ref, budget, minSamples, rewardSteps, minSideSteps, false, 10);
    }

    static LearnedModel vref(Ctx c, Ref ref, int budget, int minSamples, double rewardSteps, double minSideSteps,
                             boolean policy, double prior) {
        long t0 = System.nanoTime();
        TransitionDataset data = c.data();
        QTree qt = c.q().abstraction().qtree();
        Cols cols = new Cols(data, qt);
        int n = data.size();
        double gamma = c.q().options().solver().gamma();
        double[] y = new double[n];
        double[] next = new double[data.schema().size()];
        for (int r = 0; r < n; r++) {
            for (int v = 0; v < next.length; v++) {
                next[v] = data.valueT1(v, r);
            }
            double vr = ref == Ref.ORACLE ? c.oracle().value(next[0], next[1])
                    : c.grid().solution().value(c.grid().policy().stateOf(next));
            y[r] = cols.reward[r] + gamma * vr;
        }
        List<Leaf> leaves = new ArrayList<>();
        int[] state = new int[n];
        double[] p = new double[cols.t.length];
        for (int r = 0; r < n; r++) {
            for (int v = 0; v < p.length; v++) {
                p[v] = cols.t[v][r];
            }
            state[r] = qt.lookup(p);
        }
        for (QState s : qt.states()) {
            leaves.add(new Leaf(s.box(), rowsOf(state, s.id()), s.reward()));
        }
        double background = 0;
        int most = -1;
        for (QState s : qt.states()) {
            if (s.count() > most) {
                most = s.count();
                background = Double.isNaN(s.reward()) ? 0 : s.reward();
            }
        }
        double minSide = minSideSteps * cols.step;
        // goals halved until "stay inside" is representable
        if (rewardSteps > 0) {
            boolean changed = true;
            while (changed && leaves.size() < budget) {
                changed = false;
                for (int i = 0; i < leaves.size() && leaves.size() < budget; i++) {
                    Leaf l = leaves.get(i);
                    if (!(l.reward > background + 1e-9)) {
                        continue;
                    }
                    int v = longest(l.box);
                    double w = l.box.hi(v) - l.box.lo(v);
                    if (w <= rewardSteps * cols.step * (1 + 1e-9)) {
                        continue;
                    }
                    double mid = l.box.lo(v) + w / 2;
                    if (!admissible(l, v, mid, cols, minSamples, 0)) {
                        continue;
                    }
                    qt = qt.split(i, v, mid);
                    split(leaves, i, v, mid, cols);
                    changed = true;
                    i++;
                }
            }
        }
        double[][] feats = null;
        if (prior <= -2) {
            double[] blocked = new double[n];
            double[] dx = new double[n];
            double[] dy = new double[n];
            for (int r = 0; r < n; r++) {
                dx[r] = cols.t1[0][r] - cols.t[0][r];
                dy[r] = cols.t1[1][r] - cols.t[1][r];
                blocked[r] = dx[r] == 0 && dy[r] == 0 ? 1 : 0;
            }
            feats = prior == -2 ? new double[][] {y, blocked} : prior == -3 ? new double[][] {y, dx, dy}
                    : new double[][] {blocked};
        }
        final double[][] ff = feats;
        java.util.function.Function<Leaf, Cand> bs = ff == null ? l -> bestSplit(l, cols, y, minSamples, minSide, policy, prior)
                : l -> bestSplitMulti(l, cols, ff, minSamples, minSide);
        for (Leaf l : leaves) {
            l.best = bs.apply(l);
        }
        while (leaves.size() < budget) {
            int bi = -1;
            for (int i = 0; i < leaves.size(); i++) {
                Cand b = leaves.get(i).best;
                if (b != null && (bi < 0 || b.gain() > leaves.get(bi).best.gain())) {
                    bi = i;
                }
            }
            if (bi < 0) {
                break;
            }
            Cand b = leaves.get(bi).best;
            qt = qt.split(bi, b.var(), b.thr());
            split(leaves, bi, b.var(), b.thr(), cols);
            leaves.get(bi).best = bs.apply(leaves.get(bi));
            leaves.get(bi + 1).best = bs.apply(leaves.get(bi + 1));
        }
        qt = qt.withStatistics(data);
        return Learner.fromQTree(ModelKind.REFINED, data, qt, c.q().rewardTree(), c.q().options(), t0);
    }

    static void split(List<Leaf> leaves, int i, int v, double thr, Cols cols) {
        Leaf l = leaves.get(i);
        double[] lo = l.box.lo();
        double[] hi = l.box.hi();
        double[] hi1 = hi.clone();
        hi1[v] = thr;
        double[] lo2 = lo.clone();
        lo2[v] = thr;
        int k = 0;
        for (int r : l.rows) {
            if (cols.t[v][r] <= thr) {
                k++;
            }
        }
        int[] a = new int[k];
        int[] b = new int[l.rows.length - k];
        int ia = 0;
        int ib = 0;
        for (int r : l.rows) {
            if (cols.t[v][r] <= thr) {
                a[ia++] = r;
            } else {
                b[ib++] = r;
            }
        }
        leaves.set(i, new Leaf(new Box(lo, hi1), a, l.reward));
        leaves.add(i + 1, new Leaf(new Box(lo2, hi), b, l.reward));
    }

    static boolean admissible(Leaf l, int v, double t, Cols cols, int minSamples, double minSide) {
        if (!(t > l.box.lo(v) && t < l.box.hi(v)) || t - l.box.lo(v) < minSide || l.box.hi(v) - t < minSide) {
            return false;
        }
        int le = 0;
        for (int r : l.rows) {
            if (cols.t[v][r] <= t) {
                le++;
            }
        }
        return le >= minSamples && l.rows.length - le >= minSamples;
    }

    static int longest(Box b) {
        int v = 0;
        for (int d = 1; d < b.dimensions(); d++) {
            if (b.hi(d) - b.lo(d) > b.hi(v) - b.lo(v)) {
                v = d;
            }
        }
        return v;
    }

    static int[] rowsOf(int[] state, int id) {
        int k = 0;
        for (int s : state) {
            if (s == id) {
                k++;
            }
        }
        int[] out = new int[k];
        k = 0;
        for (int r = 0; r < state.length; r++) {
            if (state[r] == id) {
                out[k++] = r;
            }
        }
        return out;
    }

    /** Best SSE reduction of the per-action centred targets over every variable and midpoint. */
    static Cand bestSplit(Leaf l, Cols cols, double[] y, int minSamples, double minSide, boolean policy, double prior) {
        int n = l.rows.length;
        if (n < 2 * minSamples) {
            return null;
        }
        int A = cols.actions;
        double[] sumAll = new double[A];
        double[] sqAll = new double[A];
        int[] nAll = new int[A];
        for (int r : l.rows) {
            int a = cols.action[r];
            sumAll[a] += y[r];
            sqAll[a] += y[r] * y[r];
            nAll[a]++;
        }
        double parent = 0;
        for (int a = 0; a < A; a++) {
            parent += sse(sqAll[a], sumAll[a], nAll[a]);
        }
        Cand best = null;
        double[] sum = new double[A];
        double[] sq = new double[A];
        int[] na = new int[A];
        long[] keys = new long[n];
        for (int v = 0; v < cols.t.length; v++) {
            double[] col = cols.t[v];
            Integer[] order = new Integer[n];
            for (int i = 0; i < n; i++) {
                order[i] = l.rows[i];
            }
            Arrays.sort(order, (a, b) -> {
                int c = Double.compare(col[a], col[b]);
                return c != 0 ? c : Integer.compare(a, b);
            });
            Arrays.fill(sum, 0);
            Arrays.fill(sq, 0);
            Arrays.fill(na, 0);
            for (int i = 0; i < n - 1; i++) {
                int r = order[i];
                int a = cols.action[r];
                sum[a] += y[r];
                sq[a] += y[r] * y[r];
                na[a]++;
                int left = i + 1;
                if (left < minSamples || n - left < minSamples) {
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
                double gain;
                if (policy) {
                    double bl = Double.NEGATIVE_INFINITY;
                    double br = Double.NEGATIVE_INFINITY;
                    double one = Double.NEGATIVE_INFINITY;
                    for (int b = 0; b < A; b++) {
                        if (nAll[b] == 0) {
                            continue;
                        }
                        double mean = sumAll[b] / nAll[b];
                        double ml = (sum[b] + prior * mean) / (na[b] + prior);
                        double mr = (sumAll[b] - sum[b] + prior * mean) / (nAll[b] - na[b] + prior);
                        bl = Math.max(bl, ml);
                        br = Math.max(br, mr);
                        one = Math.max(one, left * ml + (n - left) * mr);
                    }
                    gain = left * bl + (n - left) * br - one;
                } else if (prior < 0) {
                    // scale-free: sum over actions of n_a times the fraction of variance explained
                    gain = 0;
                    for (int b = 0; b < A; b++) {
                        double ps = sse(sqAll[b], sumAll[b], nAll[b]);
                        if (ps > 1e-12 * (1 + sqAll[b])) {
                            double ch = sse(sq[b], sum[b], na[b]) + sse(sqAll[b] - sq[b], sumAll[b] - sum[b], nAll[b] - na[b]);
                            gain += nAll[b] * (ps - ch) / ps;
                        }
                    }
                } else {
                    double child = 0;
                    for (int b = 0; b < A; b++) {
                        child += sse(sq[b], sum[b], na[b]) + sse(sqAll[b] - sq[b], sumAll[b] - sum[b], nAll[b] - na[b]);
                    }
                    gain = parent - child;
                }
                if (gain > 1e-12 && (best == null || gain > best.gain())) {
                    best = new Cand(v, thr, gain);
                }
            }
        }
        return best;
    }

    /** Scale-free multi-feature statistic: sum over features and actions of n_a R^2. */
    static Cand bestSplitMulti(Leaf l, Cols cols, double[][] f, int minSamples, double minSide) {
        int n = l.rows.length;
        if (n < 2 * minSamples) {
            return null;
        }
        int A = cols.actions;
        int F = f.length;
        double[][] sumAll = new double[F][A];
        double[][] sqAll = new double[F][A];
        int[] nAll = new int[A];
        for (int r : l.rows) {
            int a = cols.action[r];
            nAll[a]++;
            for (int k = 0; k < F; k++) {
                sumAll[k][a] += f[k][r];
                sqAll[k][a] += f[k][r] * f[k][r];
            }
        }
        double[][] ps = new double[F][A];
        for (int k = 0; k < F; k++) {
            for (int a = 0; a < A; a++) {
                ps[k][a] = sse(sqAll[k][a], sumAll[k][a], nAll[a]);
                if (!(ps[k][a] > 1e-9 * (1 + sqAll[k][a]))) {
                    ps[k][a] = 0;
                }
            }
        }
        Cand best = null;
        double[][] sum = new double[F][A];
        double[][] sq = new double[F][A];
        int[] na = new int[A];
        for (int v = 0; v < cols.t.length; v++) {
            double[] col = cols.t[v];
            Integer[] order = new Integer[n];
            for (int i = 0; i < n; i++) {
                order[i] = l.rows[i];
            }
            Arrays.sort(order, (a, b) -> {
                int c = Double.compare(col[a], col[b]);
                return c != 0 ? c : Integer.compare(a, b);
            });
            for (double[] x : sum) {
                Arrays.fill(x, 0);
            }
            for (double[] x : sq) {
                Arrays.fill(x, 0);
            }
            Arrays.fill(na, 0);
            for (int i = 0; i < n - 1; i++) {
                int r = order[i];
                int a = cols.action[r];
                na[a]++;
                for (int k = 0; k < F; k++) {
                    sum[k][a] += f[k][r];
                    sq[k][a] += f[k][r] * f[k][r];
                }
                int left = i + 1;
                if (left < minSamples || n - left < minSamples) {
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
                double gain = 0;
                for (int k = 0; k < F; k++) {
                    for (int b = 0; b < A; b++) {
                        if (ps[k][b] > 0) {
                            double ch = sse(sq[k][b], sum[k][b], na[b])
                                    + sse(sqAll[k][b] - sq[k][b], sumAll[k][b] - sum[k][b], nAll[b] - na[b]);
                            gain += nAll[b] * (ps[k][b] - ch) / ps[k][b];
                        }
                    }
                }
                if (gain > 1e-12 && (best == null || gain > best.gain())) {
                    best = new Cand(v, thr, gain);
                }
            }
        }
        return best;
    }

    static double sse(double sq, double sum, int n) {
        return n == 0 ? 0 : Math.max(0, sq - sum * sum / n);
    }
}
