package io.github.qualmdp.dev;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.learn.ModelKind;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.QState;
import io.github.qualmdp.qtree.QTree;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;

/** Experimental refinement: goal halving, a dynamics (blocked-move) test, then a value test, on significance. */
final class R2 {
    record Opts(int budget, int minSamples, double rewardSteps, double minSideSteps, double dynCrit, double valCrit,
                int perRound, boolean snap, double capSteps, int maxRounds, boolean densityMin, boolean gradient) {
        Opts withBudget(int b) {
            return new Opts(b, minSamples, rewardSteps, minSideSteps, dynCrit, valCrit, perRound, snap, capSteps, maxRounds, densityMin, gradient);
        }
    }

    static Opts defaults() {
        return new Opts(96, 30, 1.5, 1, 20, 20, 4, true, 0, 40, false, false);
    }

    record Cand(int leaf, int var, double thr, double stat) {
    }

    private final TransitionDataset data;
    private final Variants.Cols cols;
    private final Opts o;
    private final boolean[] blocked;
    private final int[][] dir; // [var][action] -> +1/-1/0
    private final double step;
    private final int minSamples;

    private R2(TransitionDataset data, QTree qt, Opts o) {
        this.data = data;
        this.cols = new Variants.Cols(data, qt);
        this.o = o;
        int n = data.size();
        blocked = new boolean[n];
        Box dom = qt.domain();
        for (int r = 0; r < n; r++) {
            boolean same = true;
            boolean edge = false;
            for (int v = 0; v < cols.t.length; v++) {
                same &= cols.t[v][r] == cols.t1[v][r];
                edge |= cols.t[v][r] <= dom.lo(v) || cols.t[v][r] >= dom.hi(v);
            }
            blocked[r] = same && !edge;
        }
        step = cols.step;
        double[][] sum = new double[cols.t.length][cols.actions];
        int[] cnt = new int[cols.actions];
        for (int r = 0; r < n; r++) {
            if (!blocked[r]) {
                cnt[cols.action[r]]++;
                for (int v = 0; v < cols.t.length; v++) {
                    sum[v][cols.action[r]] += cols.t1[v][r] - cols.t[v][r];
                }
            }
        }
        dir = new int[cols.t.length][cols.actions];
        for (int v = 0; v < cols.t.length; v++) {
            for (int a = 0; a < cols.actions; a++) {
                double m = cnt[a] == 0 ? 0 : sum[v][a] / cnt[a];
                dir[v][a] = m > step / 2 ? 1 : m < -step / 2 ? -1 : 0;
            }
        }
        if (o.densityMin()) {
            // samples in a box one step by one step: the smallest box a split may leave
            double area = dom.volume();
            minSamples = Math.max(8, (int) Math.round(o.minSamples() * n / 20000.0));
        } else {
            minSamples = o.minSamples();
        }
    }

    static LearnedModel refine(Variants.Ctx c, Opts o) {
        long t0 = System.nanoTime();
        QTree qt = c.q().abstraction().qtree();
        R2 r = new R2(c.data(), qt, o);
        return r.run(c, qt, t0);
    }

    private LearnedModel run(Variants.Ctx c, QTree qt0, long t0) {
        QTree qt = qt0;
        List<Variants.Leaf> leaves = new ArrayList<>();
        int n = data.size();
        int[] state = new int[n];
        double[] p = new double[cols.t.length];
        for (int r = 0; r < n; r++) {
            for (int v = 0; v < p.length; v++) {
                p[v] = cols.t[v][r];
            }
            state[r] = qt.lookup(p);
        }
        for (QState s : qt.states()) {
            leaves.add(new Variants.Leaf(s.box(), Variants.rowsOf(state, s.id()), s.reward()));
        }
        double background = 0;
        int most = -1;
        for (QState s : qt.states()) {
            if (s.count() > most) {
                most = s.count();
                background = Double.isNaN(s.reward()) ? 0 : s.reward();
            }
        }
        double minSide = o.minSideSteps() * step;
        int rounds = 0;
        // geometric rounds: per box a significant dynamics split, else a halving (goal size, size cap)
        int geoBudget = (o.valCrit() > 0 || o.gradient()) ? Math.max(1, o.budget() - o.perRound()) : o.budget();
        while (leaves.size() < geoBudget && rounds < o.maxRounds()) {
            List<Cand> cs = new ArrayList<>();
            for (int i = 0; i < leaves.size(); i++) {
                Variants.Leaf l = leaves.get(i);
                Cand cd = o.dynCrit() > 0 ? dynamics(i, l, minSide) : null;
                if (cd != null && cd.stat() > o.dynCrit()) {
                    cs.add(new Cand(i, cd.var(), cd.thr(), 1e6 + cd.stat()));
                    continue;
                }
                boolean goal = l.reward > background + 1e-9;
                double limit = goal && o.rewardSteps() > 0 ? o.rewardSteps() * step
                        : o.capSteps() > 0 ? o.capSteps() * step : Double.POSITIVE_INFINITY;
                int v = Variants.longest(l.box);
                double w = l.box.hi(v) - l.box.lo(v);
                if (w <= limit * (1 + 1e-9)) {
                    continue;
                }
                double mid = l.box.lo(v) + w / 2;
                if (Variants.admissible(l, v, mid, cols, minSamples, 0)) {
                    cs.add(new Cand(i, v, mid, w));
                }
            }
            if (cs.isEmpty()) {
                break;
            }
            rounds++;
            qt = apply(qt, leaves, cs, geoBudget - leaves.size());
        }
        qt = qt.withStatistics(data);
        LearnedModel cur = Learner.fromQTree(ModelKind.REFINED, data, qt, c.q().rewardTree(), c.q().options(), t0);
        // phase 2: value test
        double gamma = c.q().options().solver().gamma();
        double[] next = new double[data.schema().size()];
        while (leaves.size() < o.budget() && rounds < o.maxRounds() && (o.valCrit() > 0 || o.gradient())) {
            double[] y = new double[n];
            for (int r = 0; r < n; r++) {
                for (int v = 0; v < next.length; v++) {
                    next[v] = data.valueT1(v, r);
                }
                y[r] = cols.reward[r] + gamma * cur.solution().value(cur.policy().stateOf(next));
            }
            List<Cand> cs = o.gradient() ? gradient(cur, leaves, state(qt), minSide) : new ArrayList<>();
            double[][] f = {y};
            for (int i = 0; i < leaves.size() && !o.gradient(); i++) {
                Variants.Cand b = Variants.bestSplitMulti(leaves.get(i), cols, f, minSamples, minSide);
                if (b != null && b.gain() > o.valCrit()) {
                    cs.add(new Cand(i, b.var(), b.thr(), b.gain()));
                }
            }
            if (cs.isEmpty()) {
                break;
            }
            cs.sort(Comparator.comparingDouble((Cand x) -> -x.stat()).thenComparingInt(Cand::leaf));
            rounds++;
            qt = apply(qt, leaves, cs.subList(0, Math.min(cs.size(), o.perRound())), o.budget() - leaves.size());
            qt = qt.withStatistics(data);
            cur = Learner.fromQTree(ModelKind.REFINED, data, qt, c.q().rewardTree(), c.q().options(), t0);
        }
        if (cur.abstraction().qtree().size() != leaves.size()) {
            qt = qt.withStatistics(data);
            cur = Learner.fromQTree(ModelKind.REFINED, data, qt, c.q().rewardTree(), c.q().options(), t0);
        }
        return cur;
    }

    private int[] state(QTree qt) {
        int n = data.size();
        int[] st = new int[n];
        double[] p = new double[cols.t.length];
        for (int r = 0; r < n; r++) {
            for (int v = 0; v < p.length; v++) {
                p[v] = cols.t[v][r];
            }
            st[r] = qt.lookup(p);
        }
        return st;
    }

    /** Halvings of boxes whose mean value differs from a connected neighbour's (old GRADIENT). */
    private List<Cand> gradient(LearnedModel m, List<Variants.Leaf> leaves, int[] state, double minSide) {
        int q = leaves.size();
        int n = state.length;
        double[] sum = new double[q];
        int[] cnt = new int[q];
        double[] p = new double[data.schema().size()];
        for (int r = 0; r < n; r++) {
            for (int v = 0; v < p.length; v++) {
                p[v] = data.valueT(v, r);
            }
            sum[state[r]] += m.solution().value(m.policy().stateOf(p));
            cnt[state[r]]++;
        }
        QTree qt = m.abstraction().qtree();
        int[][] moves = new int[q][q];
        double[] x = new double[cols.t.length];
        for (int r = 0; r < n; r++) {
            if (blocked[r]) {
                continue;
            }
            for (int v = 0; v < x.length; v++) {
                x[v] = cols.t1[v][r];
            }
            int to = qt.lookup(x);
            if (to != state[r]) {
                moves[state[r]][to]++;
                moves[to][state[r]]++;
            }
        }
        int minMoves = Math.max(1, (int) Math.ceil(minSamples / 3.0));
        List<Cand> out = new ArrayList<>();
        for (int s = 0; s < q; s++) {
            if (cnt[s] < 2 * minSamples) {
                continue;
            }
            double ms = sum[s] / cnt[s];
            double spread = 0;
            for (int t = 0; t < q; t++) {
                if (t != s && moves[s][t] >= minMoves && cnt[t] > 0) {
                    spread = Math.max(spread, Math.abs(ms - sum[t] / cnt[t]));
                }
            }
            if (!(spread > 0)) {
                continue;
            }
            Variants.Leaf l = leaves.get(s);
            int v = Variants.longest(l.box);
            double w = l.box.hi(v) - l.box.lo(v);
            double mid = l.box.lo(v) + w / 2;
            if (Variants.admissible(l, v, mid, cols, minSamples, minSide)) {
                out.add(new Cand(s, v, mid, spread * w));
            }
        }
        return out;
    }

    /** Applies up to room candidates (ranked by stat), highest leaf index first. */
    private QTree apply(QTree qt, List<Variants.Leaf> leaves, List<Cand> cs, int room) {
        List<Cand> ranked = new ArrayList<>(cs);
        ranked.sort(Comparator.comparingDouble((Cand x) -> -x.stat()).thenComparingInt(Cand::leaf));
        List<Cand> chosen = new ArrayList<>(ranked.subList(0, Math.min(room, ranked.size())));
        chosen.sort(Comparator.comparingInt(Cand::leaf).reversed());
        for (Cand cd : chosen) {
            qt = qt.split(cd.leaf(), cd.var(), cd.thr());
            Variants.split(leaves, cd.leaf(), cd.var(), cd.thr(), cols);
        }
        return qt;
    }

    /**
     * The most significant threshold separating blocked from free moves, per action, as a
     * G-statistic summed over actions (2x2 side x blocked tables).
     */
    private Cand dynamics(int li, Variants.Leaf l, double minSide) {
        int n = l.rows.length;
        if (n < 2 * minSamples) {
            return null;
        }
        int A = cols.actions;
        int[] nAll = new int[A];
        int[] bAll = new int[A];
        for (int r : l.rows) {
            nAll[cols.action[r]]++;
            bAll[cols.action[r]] += blocked[r] ? 1 : 0;
        }
        int tot = 0;
        for (int b : bAll) {
            tot += b;
        }
        if (tot < 3) {
            return null;
        }
        Cand best = null;
        int[] na = new int[A];
        int[] ba = new int[A];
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
            Arrays.fill(na, 0);
            Arrays.fill(ba, 0);
            for (int i = 0; i < n - 1; i++) {
                int r = order[i];
                na[cols.action[r]]++;
                ba[cols.action[r]] += blocked[r] ? 1 : 0;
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
                double g = 0;
                for (int a = 0; a < A; a++) {
                    g += gstat(ba[a], na[a] - ba[a], bAll[a] - ba[a], nAll[a] - na[a] - (bAll[a] - ba[a]));
                }
                if (g > 0 && (best == null || g > best.stat())) {
                    best = new Cand(li, v, thr, g);
                }
            }
        }
        if (best != null && o.snap()) {
            double t = snap(l, best.var(), best.thr(), minSide);
            best = new Cand(li, best.var(), t, best.stat());
        }
        return best;
    }

    /**
     * The threshold moved to the middle of a significantly wide empty gap in the positions of the
     * box's samples within one step of it (the robot is never inside an obstacle), if there is one.
     */
    private double snap(Variants.Leaf l, int v, double thr, double minSide) {
        double[] col = cols.t[v];
        int k = 0;
        double[] xs = new double[l.rows.length];
        for (int r : l.rows) {
            if (Math.abs(col[r] - thr) <= step) {
                xs[k++] = col[r];
            }
        }
        if (k < 10) {
            return thr;
        }
        double[] s = Arrays.copyOf(xs, k);
        Arrays.sort(s);
        double spacing = (s[k - 1] - s[0]) / (k - 1);
        double gap = 0;
        double mid = thr;
        for (int i = 0; i + 1 < k; i++) {
            double g = s[i + 1] - s[i];
            if (g > gap) {
                gap = g;
                mid = s[i] + g / 2;
            }
        }
        // P(a gap this wide among k uniform points) ~ k exp(-gap/spacing): significant below 1e-3
        if (gap / spacing > Math.log(k) + Math.log(1e3) && Variants.admissible(l, v, mid, cols, minSamples, minSide)) {
            return mid;
        }
        return thr;
    }

    /** G statistic of a 2x2 table [[a, b], [c, d]]. */
    static double gstat(int a, int b, int c, int d) {
        double n = a + b + c + d;
        if (n == 0) {
            return 0;
        }
        double r1 = a + b;
        double r2 = c + d;
        double c1 = a + c;
        double c2 = b + d;
        return 2 * (xlogx(a, r1 * c1 / n) + xlogx(b, r1 * c2 / n) + xlogx(c, r2 * c1 / n) + xlogx(d, r2 * c2 / n));
    }

    private static double xlogx(double o, double e) {
        return o > 0 ? o * Math.log(o / e) : 0;
    }
}
