package io.github.qualmdp.refine;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.learn.ModelKind;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.QState;
import io.github.qualmdp.qtree.QTree;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.HashSet;
import java.util.List;
import java.util.Objects;
import java.util.Set;

/**
 * Refines the q-states of a learned model on its exploration data (no oracle, no simulator).
 *
 * <p>First the geometric criteria ({@link Criterion#REWARD_SIZE}, {@link Criterion#SIZE_CAP}), if
 * chosen, halve boxes round after round until none is too large (they need no solution). Then,
 * if {@link Criterion#VALUE} or {@link Criterion#BLOCKED} is chosen, each round solves the current
 * model, finds the best threshold of every q-state under each chosen criterion (midpoints between
 * the sorted coordinates of its samples, on every Q-tree variable), applies the
 * {@link RefineOptions#splitsPerRound()} best candidates (one per q-state) and re-learns the DBNs
 * and the policy with {@link Learner#fromQTree} ({@link ModelKind#REFINED}). It stops when the
 * q-state budget is spent, no candidate gains more than {@link RefineOptions#minGain()}, no split
 * leaves {@link RefineOptions#minSamples()} samples on each side, or after
 * {@link RefineOptions#maxRounds()} rounds. Only {@link QTree#split} changes the tree, so every
 * q-state stays a box of the domain and the boxes tile it.
 *
 * <p>Deterministic: candidates are ranked by gain, ties by q-state id, then variable, then
 * threshold. A refinement that makes no split returns the base model itself.
 */
public final class Refiner {
    private Refiner() {
    }

    /** A proposed split of q-state {@code state} (id in the current tree). */
    record Candidate(int state, int var, double threshold, Criterion criterion, double gain) {
    }

    /** Ranking: gain descending, then state id, variable, threshold ascending. */
    static final Comparator<Candidate> RANK = Comparator.comparingDouble((Candidate c) -> -c.gain())
            .thenComparingInt(Candidate::state).thenComparingInt(Candidate::var)
            .thenComparingDouble(Candidate::threshold);

    /** Refines {@code base}, which was learned from {@code data}. */
    public static Refinement refine(LearnedModel base, TransitionDataset data, RefineOptions o) {
        Objects.requireNonNull(base, "base");
        Objects.requireNonNull(data, "data");
        Objects.requireNonNull(o, "options");
        long r0 = System.nanoTime();
        long t0 = r0 - base.learnNanos();
        QTree qt = base.abstraction().qtree();
        Samples smp = new Samples(data, qt);
        double step = smp.step();
        double background = backgroundReward(qt);
        List<Split> splits = new ArrayList<>();
        int round = 0;
        String stop = "no criterion proposed a split";
        boolean geometric = o.criteria().stream().anyMatch(Criterion::geometric);
        boolean dataDriven = o.criteria().contains(Criterion.VALUE) || o.criteria().contains(Criterion.BLOCKED);
        if (o.maxRounds() == 0) {
            stop = "max rounds (0)";
        }
        while (geometric && round < o.maxRounds()) {
            if (qt.size() >= o.maxQStates()) {
                stop = "q-state budget (" + o.maxQStates() + ")";
                break;
            }
            List<Candidate> cs = geometricCandidates(qt, smp, o, step, background);
            if (cs.isEmpty()) {
                break;
            }
            cs.sort(RANK);
            List<Candidate> chosen = cs.subList(0, Math.min(cs.size(), o.maxQStates() - qt.size()));
            round++;
            qt = apply(qt, chosen, round, splits).withStatistics(data);
        }
        LearnedModel cur = base;
        if (!splits.isEmpty()) {
            cur = Learner.fromQTree(ModelKind.REFINED, data, qt, base.rewardTree(), base.options(), t0);
        }
        if (dataDriven) {
            stop = "max rounds (" + o.maxRounds() + ")";
            while (round < o.maxRounds()) {
                if (qt.size() >= o.maxQStates()) {
                    stop = "q-state budget (" + o.maxQStates() + ")";
                    break;
                }
                List<Candidate> cs = dataCandidates(cur, smp, o);
                if (cs.isEmpty()) {
                    stop = "no split gains more than " + o.minGain() + " with " + o.minSamples()
                            + " samples on each side";
                    break;
                }
                cs.sort(RANK);
                List<Candidate> chosen = new ArrayList<>();
                Set<Integer> used = new HashSet<>();
                int room = Math.min(o.splitsPerRound(), o.maxQStates() - qt.size());
                for (Candidate c : cs) {
                    if (chosen.size() >= room) {
                        break;
                    }
                    if (used.add(c.state())) {
                        chosen.add(c);
                    }
                }
                round++;
                qt = apply(qt, chosen, round, splits).withStatistics(data);
                cur = Learner.fromQTree(ModelKind.REFINED, data, qt, base.rewardTree(), base.options(), t0);
            }
        } else if (qt.size() >= o.maxQStates()) {
            stop = "q-state budget (" + o.maxQStates() + ")";
        } else if (round >= o.maxRounds()) {
            stop = "max rounds (" + o.maxRounds() + ")";
        } else if (!splits.isEmpty()) {
            stop = "every box within its size limit (or too few samples to halve it)";
        }
        return new Refinement(cur, splits, round, stop, System.nanoTime() - r0, o);
    }

    /**
     * {@code qt} with every candidate applied (one per q-state; ids of {@code qt}), highest id first
     * so that the lower ids stay valid; each split recorded in {@code log} with {@code round}.
     */
    static QTree apply(QTree qt, List<Candidate> chosen, int round, List<Split> log) {
        List<Candidate> byId = new ArrayList<>(chosen);
        byId.sort(Comparator.comparingInt(Candidate::state).reversed());
        Set<Integer> seen = new HashSet<>();
        QTree t = qt;
        for (Candidate c : byId) {
            if (!seen.add(c.state())) {
                throw new IllegalArgumentException("two splits of q-state " + c.state() + " in one round");
            }
            t = t.split(c.state(), c.var(), c.threshold());
        }
        for (Candidate c : chosen) {
            log.add(new Split(QState.nameOf(c.state()), qt.variables().get(c.var()), c.threshold(), c.criterion(),
                    c.gain(), round));
        }
        return t;
    }

    /** The reward of the q-state with most samples (the background), NaN-safe. */
    static double backgroundReward(QTree qt) {
        QState best = null;
        for (QState s : qt.states()) {
            if (best == null || s.count() > best.count()) {
                best = s;
            }
        }
        return best == null || Double.isNaN(best.reward()) ? 0 : best.reward();
    }

    private static List<Candidate> geometricCandidates(QTree qt, Samples smp, RefineOptions o, double step,
                                                       double background) {
        int[] state = smp.statesAtT(qt);
        List<Candidate> out = new ArrayList<>();
        for (QState s : qt.states()) {
            Box b = s.box();
            boolean rewarded = o.criteria().contains(Criterion.REWARD_SIZE) && !Double.isNaN(s.reward())
                    && Math.abs(s.reward() - background) > 1e-9 * Math.max(1, Math.abs(background));
            double limit = Double.POSITIVE_INFINITY;
            Criterion why = null;
            if (o.criteria().contains(Criterion.SIZE_CAP)) {
                limit = o.capSteps() * step;
                why = Criterion.SIZE_CAP;
            }
            if (rewarded && o.rewardSteps() * step < limit) {
                limit = o.rewardSteps() * step;
                why = Criterion.REWARD_SIZE;
            }
            if (why == null) {
                continue;
            }
            // the longest side (lowest variable on ties), if too long and both halves keep samples
            int v = -1;
            double w = 0;
            for (int d = 0; d < b.dimensions(); d++) {
                double wd = b.hi(d) - b.lo(d);
                if (wd > w) {
                    w = wd;
                    v = d;
                }
            }
            if (v < 0 || !(w > limit * (1 + 1e-9))) {
                continue;
            }
            double mid = b.lo(v) + w / 2;
            if (!(mid > b.lo(v) && mid < b.hi(v))) {
                continue;
            }
            int le = 0;
            int gt = 0;
            double[] col = smp.t[v];
            for (int r = 0; r < state.length; r++) {
                if (state[r] == s.id()) {
                    if (col[r] <= mid) {
                        le++;
                    } else {
                        gt++;
                    }
                }
            }
            if (le >= o.minSamples() && gt >= o.minSamples()) {
                out.add(new Candidate(s.id(), v, mid, why, w));
            }
        }
        return out;
    }

    /** The best data-driven split of every q-state under the chosen criteria (one per q-state). */
    static List<Candidate> dataCandidates(LearnedModel m, Samples smp, RefineOptions o) {
        QTree qt = m.abstraction().qtree();
        int[] state = smp.statesAtT(qt);
        int n = state.length;
        int actions = smp.actionCount;
        List<double[]> targets = new ArrayList<>();
        List<Criterion> which = new ArrayList<>();
        if (o.criteria().contains(Criterion.VALUE)) {
            double gamma = m.options().solver().gamma();
            double[] y = new double[n];
            double[] next = new double[smp.schemaSize];
            for (int r = 0; r < n; r++) {
                smp.stateT1(r, next);
                y[r] = smp.reward[r] + gamma * m.solution().value(m.policy().stateOf(next));
            }
            targets.add(y);
            which.add(Criterion.VALUE);
        }
        if (o.criteria().contains(Criterion.BLOCKED)) {
            double[] y = new double[n];
            for (int r = 0; r < n; r++) {
                y[r] = smp.blocked[r] ? 1 : 0;
            }
            targets.add(y);
            which.add(Criterion.BLOCKED);
        }
        // rows of each q-state
        int q = qt.size();
        int[] cnt = new int[q];
        for (int s : state) {
            cnt[s]++;
        }
        int[][] rows = new int[q][];
        for (int s = 0; s < q; s++) {
            rows[s] = new int[cnt[s]];
        }
        int[] fill = new int[q];
        for (int r = 0; r < n; r++) {
            rows[state[r]][fill[state[r]]++] = r;
        }
        Candidate[] best = new Candidate[q];
        for (int c = 0; c < targets.size(); c++) {
            double[] y = targets.get(c);
            // centre each (q-state, action) group on its mean; total remaining squared error
            double[] centred = new double[n];
            double total = 0;
            for (int s = 0; s < q; s++) {
                double[] sum = new double[actions];
                int[] na = new int[actions];
                for (int r : rows[s]) {
                    sum[smp.action[r]] += y[r];
                    na[smp.action[r]]++;
                }
                for (int r : rows[s]) {
                    int a = smp.action[r];
                    centred[r] = y[r] - sum[a] / na[a];
                    total += centred[r] * centred[r];
                }
            }
            if (!(total > 1e-12)) {
                continue;
            }
            for (int s = 0; s < q; s++) {
                Candidate cand = bestSplit(s, qt.state(s).box(), o.minSideSteps() * smp.step(), rows[s], centred,
                        smp, o.minSamples(), actions, which.get(c), total);
                if (cand != null && cand.gain() > o.minGain()
                        && (best[s] == null || cand.gain() > best[s].gain())) {
                    best[s] = cand;
                }
            }
        }
        List<Candidate> out = new ArrayList<>();
        for (Candidate c : best) {
            if (c != null) {
                out.add(c);
            }
        }
        return out;
    }

    /**
     * The threshold that most reduces the summed per-action squared error of {@code y} (centred
     * per action) among q-state {@code s}'s rows, over every variable; null when no threshold
     * leaves {@code minSamples} rows and {@code minSide} of width on each side or none reduces the error.
     */
    static Candidate bestSplit(int s, Box box, double minSide, int[] rows, double[] y, Samples smp, int minSamples,
                               int actions, Criterion criterion, double total) {
        int n = rows.length;
        if (n < 2 * minSamples) {
            return null;
        }
        double[] sumAll = new double[actions];
        double[] sqAll = new double[actions];
        int[] nAll = new int[actions];
        for (int r : rows) {
            int a = smp.action[r];
            sumAll[a] += y[r];
            sqAll[a] += y[r] * y[r];
            nAll[a]++;
        }
        double parent = 0;
        for (int a = 0; a < actions; a++) {
            parent += sse(sqAll[a], sumAll[a], nAll[a]);
        }
        double bestGain = 0;
        int bestVar = -1;
        double bestThr = Double.NaN;
        Integer[] order = new Integer[n];
        double[] sum = new double[actions];
        double[] sq = new double[actions];
        int[] na = new int[actions];
        for (int v = 0; v < smp.t.length; v++) {
            double[] col = smp.t[v];
            for (int i = 0; i < n; i++) {
                order[i] = rows[i];
            }
            Arrays.sort(order, Comparator.comparingDouble((Integer r) -> col[r]).thenComparingInt(r -> r));
            Arrays.fill(sum, 0);
            Arrays.fill(sq, 0);
            Arrays.fill(na, 0);
            for (int i = 0; i < n - 1; i++) {
                int r = order[i];
                int a = smp.action[r];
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
                if (!(thr > x0 && thr < x1) || thr - box.lo(v) < minSide || box.hi(v) - thr < minSide) {
                    continue;
                }
                double child = 0;
                for (int b = 0; b < actions; b++) {
                    child += sse(sq[b], sum[b], na[b]) + sse(sqAll[b] - sq[b], sumAll[b] - sum[b], nAll[b] - na[b]);
                }
                double gain = (parent - child) / total;
                if (gain > bestGain) {
                    bestGain = gain;
                    bestVar = v;
                    bestThr = thr;
                }
            }
        }
        return bestVar < 0 ? null : new Candidate(s, bestVar, bestThr, criterion, bestGain);
    }

    private static double sse(double sq, double sum, int n) {
        return n == 0 ? 0 : Math.max(0, sq - sum * sum / n);
    }

    /** The exploration data in the columns refinement needs. */
    static final class Samples {
        final double[][] t;
        final double[][] t1;
        final int[] action;
        final double[] reward;
        final boolean[] blocked;
        final int actionCount;
        final int schemaSize;
        private final TransitionDataset data;

        Samples(TransitionDataset data, QTree qt) {
            this.data = data;
            TransitionSchema schema = data.schema();
            int[] idx = qt.schemaIndex(schema);
            t = new double[idx.length][];
            t1 = new double[idx.length][];
            for (int v = 0; v < idx.length; v++) {
                t[v] = data.columnT(idx[v]);
                t1[v] = data.columnT1(idx[v]);
            }
            action = data.actions();
            reward = data.rewards();
            actionCount = schema.actions().size();
            schemaSize = schema.size();
            int n = data.size();
            blocked = new boolean[n];
            for (int r = 0; r < n; r++) {
                boolean same = true;
                for (int v = 0; v < t.length && same; v++) {
                    same = t[v][r] == t1[v][r];
                }
                blocked[r] = same;
            }
        }

        private double step = Double.NaN;

        /** The median move length (largest coordinate change) of the rows that moved; 1 if none. */
        double step() {
            if (Double.isNaN(step)) {
                step = medianMove();
            }
            return step;
        }

        private double medianMove() {
            int n = blocked.length;
            double[] d = new double[n];
            int k = 0;
            for (int r = 0; r < n; r++) {
                if (!blocked[r]) {
                    double m = 0;
                    for (int v = 0; v < t.length; v++) {
                        m = Math.max(m, Math.abs(t1[v][r] - t[v][r]));
                    }
                    d[k++] = m;
                }
            }
            if (k == 0) {
                return 1;
            }
            double[] s = Arrays.copyOf(d, k);
            Arrays.sort(s);
            return s[k / 2] > 0 ? s[k / 2] : 1;
        }

        /** The q-state of every row's state at t in {@code qt}. */
        int[] statesAtT(QTree qt) {
            int n = action.length;
            int[] out = new int[n];
            double[] p = new double[t.length];
            for (int r = 0; r < n; r++) {
                for (int v = 0; v < p.length; v++) {
                    p[v] = t[v][r];
                }
                out[r] = qt.lookup(p);
            }
            return out;
        }

        /** Row {@code r}'s state at t+1 in schema order. */
        void stateT1(int r, double[] out) {
            for (int v = 0; v < out.length; v++) {
                out[v] = data.valueT1(v, r);
            }
        }
    }
}
