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
 * <p>First the criteria that need no solution ({@link Criterion#WALL}, {@link Criterion#REWARD_SIZE},
 * {@link Criterion#SIZE_CAP}), if chosen, split boxes round after round, one split per box and
 * round (a wall face or end when the box has one, else a halving), until none applies or, when a
 * data-driven criterion is chosen, they reach the budget less {@link RefineOptions#splitsPerRound()}
 * q-states (room for at least one data round). Then, if
 * {@link Criterion#VALUE}, {@link Criterion#POLICY}, {@link Criterion#BLOCKED} or
 * {@link Criterion#GRADIENT} is chosen, each round solves the current model, finds the best split
 * of every q-state under each chosen criterion (midpoints between the sorted coordinates of its
 * samples, on every Q-tree variable; a halving for the gradient), applies the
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
        boolean dataDriven = o.criteria().contains(Criterion.VALUE) || o.criteria().contains(Criterion.POLICY)
                || o.criteria().contains(Criterion.BLOCKED) || o.criteria().contains(Criterion.GRADIENT);
        if (o.maxRounds() == 0) {
            stop = "max rounds (0)";
        }
        // with a data-driven criterion the geometric rounds leave room for one data round
        int geoBudget = dataDriven ? Math.max(1, o.maxQStates() - o.splitsPerRound()) : o.maxQStates();
        while (geometric && round < o.maxRounds()) {
            if (qt.size() >= geoBudget) {
                stop = "q-state budget (" + geoBudget + ")";
                break;
            }
            List<Candidate> cs = geometricCandidates(qt, smp, o, step, background);
            if (cs.isEmpty()) {
                break;
            }
            cs.sort(RANK);
            List<Candidate> chosen = cs.subList(0, Math.min(cs.size(), geoBudget - qt.size()));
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
                List<Candidate> gs = o.criteria().contains(Criterion.GRADIENT)
                        ? gradientCandidates(cur, smp, o) : List.of();
                if (cs.isEmpty() && gs.isEmpty()) {
                    stop = "no split gains more than " + o.minGain() + " with " + o.minSamples()
                            + " samples on each side";
                    break;
                }
                cs.sort(RANK);
                gs = new ArrayList<>(gs);
                gs.sort(RANK);
                int room = Math.min(o.splitsPerRound(), o.maxQStates() - qt.size());
                List<Candidate> chosen = interleave(cs, gs, room);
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

    /**
     * Up to {@code room} candidates, one per q-state, taken alternately from the ranked lists
     * {@code a} and {@code b} (first from {@code a}); when one list runs out the other fills the room.
     */
    static List<Candidate> interleave(List<Candidate> a, List<Candidate> b, int room) {
        List<Candidate> chosen = new ArrayList<>();
        Set<Integer> used = new HashSet<>();
        int i = 0;
        int j = 0;
        boolean fromA = true;
        while (chosen.size() < room && (i < a.size() || j < b.size())) {
            boolean takeA = i < a.size() && (fromA || j >= b.size());
            Candidate c = takeA ? a.get(i++) : b.get(j++);
            if (used.add(c.state())) {
                chosen.add(c);
                fromA = !takeA;
            }
        }
        return chosen;
    }

    /**
     * The {@link Criterion#GRADIENT} candidates: every q-state with samples whose mean value differs
     * from a neighbour's (a face-sharing box with at least a third of {@code minSamples} samples
     * moving between the two, see {@link #moves}: V jumps across a wall, which no halving fixes), halved at the midpoint of its longer side when both halves
     * keep {@code minSamples} samples and {@code minSideSteps} steps of width; gain = the largest
     * difference times that side's length.
     */
    static List<Candidate> gradientCandidates(LearnedModel m, Samples smp, RefineOptions o) {
        QTree qt = m.abstraction().qtree();
        int[] state = smp.statesAtT(qt);
        int q = qt.size();
        double[] sum = new double[q];
        int[] cnt = new int[q];
        double[] p = new double[smp.schemaSize];
        for (int r = 0; r < state.length; r++) {
            smp.stateT(r, p);
            sum[state[r]] += m.solution().value(m.policy().stateOf(p));
            cnt[state[r]]++;
        }
        double[] mean = new double[q];
        for (int s = 0; s < q; s++) {
            mean[s] = cnt[s] == 0 ? Double.NaN : sum[s] / cnt[s];
        }
        double minSide = o.minSideSteps() * smp.step();
        int[][] moves = moves(qt, smp, state);
        int minMoves = Math.max(1, (int) Math.ceil(o.minSamples() / 3.0));
        List<Candidate> out = new ArrayList<>();
        for (int s = 0; s < q; s++) {
            if (cnt[s] < 2 * o.minSamples()) {
                continue;
            }
            Box b = qt.state(s).box();
            double spread = 0;
            for (int t = 0; t < q; t++) {
                if (t != s && moves[s][t] >= minMoves && !Double.isNaN(mean[t]) && adjacent(b, qt.state(t).box())) {
                    spread = Math.max(spread, Math.abs(mean[s] - mean[t]));
                }
            }
            if (!(spread > 0)) {
                continue;
            }
            int v = longestSide(b);
            double w = b.hi(v) - b.lo(v);
            double mid = b.lo(v) + w / 2;
            if (!admissible(v, mid, b, rows(state, s), smp, o.minSamples(), minSide)) {
                continue;
            }
            double gain = spread * w;
            out.add(new Candidate(s, v, mid, Criterion.GRADIENT, gain));
        }
        return out;
    }

    /**
     * {@code [s][t]}: the samples that moved between q-states {@code s} and {@code t} of {@code qt}
     * (either way; {@code state}: each row's q-state at t). A blocked move stays in its q-state, so
     * boxes on the two sides of a wall count only the moves round its end.
     */
    static int[][] moves(QTree qt, Samples smp, int[] state) {
        int q = qt.size();
        int[][] moves = new int[q][q];
        double[] x = new double[smp.t.length];
        for (int r = 0; r < state.length; r++) {
            if (smp.blocked[r]) {
                continue;
            }
            for (int v = 0; v < x.length; v++) {
                x[v] = smp.t1[v][r];
            }
            int to = qt.lookup(x);
            if (to != state[r]) {
                moves[state[r]][to]++;
                moves[to][state[r]]++;
            }
        }
        return moves;
    }

    /** Whether boxes {@code a} and {@code b} share a face of positive size (touch on one variable, overlap on the others). */
    static boolean adjacent(Box a, Box b) {
        int touch = 0;
        for (int d = 0; d < a.dimensions(); d++) {
            if (a.hi(d) == b.lo(d) || b.hi(d) == a.lo(d)) {
                touch++;
            } else if (!(Math.min(a.hi(d), b.hi(d)) > Math.max(a.lo(d), b.lo(d)))) {
                return false;
            }
        }
        return touch == 1;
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
                    && s.reward() - background > 1e-9 * Math.max(1, Math.abs(background));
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
            if (o.criteria().contains(Criterion.WALL)) {
                Candidate wall = wallSplit(s.id(), b, rows(state, s.id()), smp, o.minSamples(),
                        o.minSideSteps() * step);
                if (wall != null) {
                    out.add(wall);
                    continue;
                }
            }
            if (why == null) {
                continue;
            }
            // the longest side, if too long and both halves keep samples
            int v = longestSide(b);
            double w = b.hi(v) - b.lo(v);
            double mid = b.lo(v) + w / 2;
            if (w > limit * (1 + 1e-9) && admissible(v, mid, b, rows(state, s.id()), smp, o.minSamples(), 0)) {
                out.add(new Candidate(s.id(), v, mid, why, w));
            }
        }
        return out;
    }

    /** The rows whose q-state at t is {@code id}. */
    static int[] rows(int[] state, int id) {
        int k = 0;
        for (int x : state) {
            if (x == id) {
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

    /**
     * The wall threshold of q-state {@code s} ({@link Criterion#WALL}): the candidate threshold
     * (midpoint between consecutive distinct coordinates of its samples) with the largest
     * {@code B²/(B+C)}, where among the samples within one step of it that move towards it
     * {@code B} stayed put and {@code C} crossed it; null unless {@code B >= minSamples / 3},
     * {@code B > C} and each side keeps {@code minSamples} samples and {@code minSide} of width.
     */
    static Candidate wallSplit(int s, Box box, int[] rows, Samples smp, int minSamples, double minSide) {
        int n = rows.length;
        if (n < 2 * minSamples) {
            return null;
        }
        double step = smp.step();
        int[][] dir = smp.directions();
        double best = 0;
        int bestVar = -1;
        double bestThr = Double.NaN;
        Integer[] order = new Integer[n];
        for (int v = 0; v < smp.t.length; v++) {
            double[] col = smp.t[v];
            double[] col1 = smp.t1[v];
            for (int i = 0; i < n; i++) {
                order[i] = rows[i];
            }
            Arrays.sort(order, Comparator.comparingDouble((Integer r) -> col[r]).thenComparingInt(r -> r));
            double[] xs = new double[n];
            for (int i = 0; i < n; i++) {
                xs[i] = col[order[i]];
            }
            for (int i = minSamples - 1; i < n - minSamples; i++) {
                if (!(xs[i + 1] > xs[i])) {
                    continue;
                }
                double thr = xs[i] + (xs[i + 1] - xs[i]) / 2;
                if (!(thr > xs[i] && thr < xs[i + 1]) || thr - box.lo(v) < minSide || box.hi(v) - thr < minSide) {
                    continue;
                }
                int bl = 0;
                int cr = 0;
                int from = lowerBound(xs, thr - step);
                int to = lowerBound(xs, thr + step);
                for (int j = from; j < to; j++) {
                    int r = order[j];
                    int d = dir[v][smp.action[r]];
                    boolean below = col[r] <= thr;
                    if (d == 0 || (d > 0) != below) {
                        continue;
                    }
                    if (smp.walled[r]) {
                        bl++;
                    } else if ((col1[r] <= thr) != below) {
                        cr++;
                    }
                }
                if (bl * 3 < minSamples || bl * WALL_RATIO < cr) {
                    continue;
                }
                double score = (double) bl * bl / (bl + cr);
                if (score > best) {
                    best = score;
                    bestVar = v;
                    bestThr = thr;
                }
            }
        }
        if (bestVar < 0) {
            return wallEnd(s, box, rows, smp, minSamples, minSide);
        }
        double thr = snapToFace(bestVar, bestThr, box, rows, smp, minSamples, minSide);
        return new Candidate(s, bestVar, thr, Criterion.WALL, best / smp.action.length);
    }

    /**
     * The end of a wall in q-state {@code s} (a gap, a corner): the threshold along a variable
     * where the moves across it (actions that do not go along it) stop being blocked, the largest
     * Gini reduction of "blocked" among those moves, provided the more blocked side holds
     * {@code minSamples / 3} blocked moves and at least twice the other side's blocked fraction. It
     * may also cut the band within a step of a face where moves that slipped into the wall stay put.
     * The threshold is then moved into the blocked side ({@link #snapToEnd}). Counting only the
     * moves in the band that the blocked moves span (in front of the wall) was measured worse on
     * seed 1 with that margin: 0.937 vs 0.944 mean score.
     */
    static Candidate wallEnd(int s, Box box, int[] rows, Samples smp, int minSamples, double minSide) {
        int[][] dir = smp.directions();
        Candidate c = sweep(s, box, minSide, rows, smp, minSamples, Criterion.WALL, new SideScore() {
            private int v;
            private int nAll;
            private int bAll;
            private double parent;
            private int nl;
            private int bl;

            @Override
            public boolean reset(int var) {
                v = var;
                nAll = 0;
                bAll = 0;
                for (int r : rows) {
                    if (dir[v][smp.action[r]] == 0) {
                        nAll++;
                        bAll += smp.walled[r] ? 1 : 0;
                    }
                }
                parent = gini(bAll, nAll);
                nl = 0;
                bl = 0;
                return bAll * 3 >= minSamples;
            }

            @Override
            public void add(int r) {
                if (dir[v][smp.action[r]] == 0) {
                    nl++;
                    bl += smp.walled[r] ? 1 : 0;
                }
            }

            @Override
            public double gain(int left) {
                int nr = nAll - nl;
                int br = bAll - bl;
                if (nl == 0 || nr == 0) {
                    return 0;
                }
                double fl = (double) bl / nl;
                double fr = (double) br / nr;
                int hiB = fl >= fr ? bl : br;
                // requiring the higher fraction >= 2 x the slip rate (estimated from the data, so that
                // moves that slipped into a face are not taken for its end) was measured worse: 0.919 vs
                // 0.925 mean score
                if (hiB * 3 < minSamples || Math.max(fl, fr) < 2 * Math.min(fl, fr)) {
                    return 0;
                }
                return parent - gini(bl, nl) - gini(br, nr);
            }
        });
        if (c == null) {
            return null;
        }
        int v = c.var();
        double[] col = smp.t[v];
        int nl = 0;
        int bl = 0;
        int nr = 0;
        int br = 0;
        for (int r : rows) {
            if (dir[v][smp.action[r]] == 0) {
                if (col[r] <= c.threshold()) {
                    nl++;
                    bl += smp.walled[r] ? 1 : 0;
                } else {
                    nr++;
                    br += smp.walled[r] ? 1 : 0;
                }
            }
        }
        boolean below = (double) bl / nl >= (double) br / nr;
        double thr = snapToEnd(v, c.threshold(), below, box, rows, smp, minSamples, minSide);
        // an end that meets a wall across it (the foot of the U's arms on its base) goes into that wall
        thr = snapToFace(v, thr, box, rows, smp, minSamples, minSide);
        return new Candidate(s, v, thr, Criterion.WALL, c.gain() / smp.action.length);
    }

    /**
     * A wall end's threshold {@code thr} on variable {@code v} moved into the blocked side
     * ({@code below}: the blocked side is {@code <= thr}) by {@link #END_MARGIN} times the move noise
     * ({@link Samples#noise()}): moves from just beyond the end that the noise carries into the wall
     * make the end look earlier than it is, and a free sliver left on the blocked side lets the
     * model pass the wall there, while a blocked sliver on the free side only slows it a little.
     * {@code thr} itself when that would leave fewer than {@code minSamples} samples or
     * {@code minSide} of width on a side.
     */
    static double snapToEnd(int v, double thr, boolean below, Box box, int[] rows, Samples smp, int minSamples,
                            double minSide) {
        double t = below ? thr - END_MARGIN * smp.noise() : thr + END_MARGIN * smp.noise();
        return admissible(v, t, box, rows, smp, minSamples, minSide) ? t : thr;
    }

    /**
     * Whether splitting {@code box} at {@code t} on variable {@code v} leaves at least
     * {@code minSide} of width and {@code minSamples} of {@code rows} (its samples) on each side.
     */
    static boolean admissible(int v, double t, Box box, int[] rows, Samples smp, int minSamples, double minSide) {
        if (!(t > box.lo(v) && t < box.hi(v)) || t - box.lo(v) < minSide || box.hi(v) - t < minSide) {
            return false;
        }
        double[] col = smp.t[v];
        int le = 0;
        for (int r : rows) {
            if (col[r] <= t) {
                le++;
            }
        }
        return le >= minSamples && rows.length - le >= minSamples;
    }

    /** The variable of {@code box}'s longest side (the lowest on ties). */
    static int longestSide(Box box) {
        int v = 0;
        for (int d = 1; d < box.dimensions(); d++) {
            if (box.hi(d) - box.lo(d) > box.hi(v) - box.lo(v)) {
                v = d;
            }
        }
        return v;
    }

    /**
     * A wall face's threshold {@code thr} on variable {@code v} moved to the middle of the obstacle:
     * of the samples within a step of {@code thr} and inside the band that the blocked moves
     * towards it span along the other variables (their quartiles: moves that slipped into the
     * side of another wall widen the full span past the obstacle's end), the widest empty
     * interval of {@code v} that overlaps that step, when it is at least {@link #FACE_GAP} times
     * their mean spacing and {@link #FACE_OUTLIER} times the next widest (the robot is never inside an obstacle, so a wall leaves a gap in the
     * positions; where none shows, the wall is not in this band and {@code thr} stays). A face
     * chosen by the blocked-move score alone can sit a centimetre inside the free space and leave
     * a sliver of the far side in the box: its moves then pass the wall in the model.
     * {@code thr} itself when the move would leave fewer than {@code minSamples} samples or
     * {@code minSide} of width on a side.
     */
    static double snapToFace(int v, double thr, Box box, int[] rows, Samples smp, int minSamples, double minSide) {
        double step = smp.step();
        int[][] dir = smp.directions();
        double[] col = smp.t[v];
        int dims = smp.t.length;
        int nb = 0;
        int[] blockedRows = new int[rows.length];
        for (int r : rows) {
            int d = dir[v][smp.action[r]];
            if (smp.walled[r] && d != 0 && Math.abs(col[r] - thr) <= step && (d > 0) == (col[r] <= thr)) {
                blockedRows[nb++] = r;
            }
        }
        if (nb < 2) {
            return thr;
        }
        double[] lo = new double[dims];
        double[] hi = new double[dims];
        for (int d = 0; d < dims; d++) {
            if (d == v) {
                continue;
            }
            double[] along = new double[nb];
            for (int i = 0; i < nb; i++) {
                along[i] = smp.t[d][blockedRows[i]];
            }
            Arrays.sort(along);
            lo[d] = along[(int) Math.floor(0.25 * (nb - 1))];
            hi[d] = along[(int) Math.ceil(0.75 * (nb - 1))];
        }
        double[] xs = new double[rows.length];
        int k = 0;
        for (int r : rows) {
            if (Math.abs(col[r] - thr) > step) {
                continue;
            }
            boolean in = true;
            for (int d = 0; d < dims && in; d++) {
                in = d == v || (smp.t[d][r] >= lo[d] && smp.t[d][r] <= hi[d]);
            }
            if (in) {
                xs[k++] = col[r];
            }
        }
        if (k < minSamples) {
            return thr;
        }
        double[] sorted = Arrays.copyOf(xs, k);
        Arrays.sort(sorted);
        double gap = 0;
        double second = 0;
        double mid = thr;
        for (int i = 0; i + 1 < k; i++) {
            double g = sorted[i + 1] - sorted[i];
            if (g > gap) {
                second = gap;
                gap = g;
                mid = sorted[i] + g / 2;
            } else if (g > second) {
                second = g;
            }
        }
        double spacing = (sorted[k - 1] - sorted[0]) / (k - 1);
        boolean obstacle = gap >= FACE_GAP * spacing && gap >= FACE_OUTLIER * second;
        return obstacle && admissible(v, mid, box, rows, smp, minSamples, minSide) ? mid : thr;
    }

    /**
     * How much wider than the mean spacing of the positions a gap must be to be an obstacle, and
     * than the next widest gap ({@link #FACE_OUTLIER}): measured on u-trap (seeds 1, 7, 8) and
     * walls-with-gaps (seed 1), obstacle gaps are 18–63 times the spacing and 2.0–12 times the
     * next gap (the low end in narrow bands of under 100 positions); where a door in the band
     * fills the obstacle's gap, or there is no obstacle, the widest gap is 1.0–1.6 times the next.
     */
    static final double FACE_GAP = 10;

    /** See {@link #FACE_GAP}. */
    static final double FACE_OUTLIER = 2;

    /** How far, in units of the move noise, a wall end's threshold moves into the blocked side. */
    static final double END_MARGIN = 2;

    /** {@code n} times the Gini impurity of {@code b} positives among {@code n}. */
    private static double gini(int b, int n) {
        return n == 0 ? 0 : b * (1 - (double) b / n);
    }

    /**
     * A wall face needs {@code B * WALL_RATIO >= C}: the wall covers at least about half of the
     * box's side (measured on the 7 scenarios, seed 1: 1 gave 0.910 mean score, 4 gave 0.904,
     * no limit 0.908).
     */
    static final double WALL_RATIO = 1;

    /** The first index of sorted {@code xs} with a value >= {@code x}. */
    private static int lowerBound(double[] xs, double x) {
        int lo = 0;
        int hi = xs.length;
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (xs[mid] < x) {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        return lo;
    }

    /** The best data-driven split of every q-state under the chosen criteria (one per q-state). */
    static List<Candidate> dataCandidates(LearnedModel m, Samples smp, RefineOptions o) {
        QTree qt = m.abstraction().qtree();
        int[] state = smp.statesAtT(qt);
        int n = state.length;
        int actions = smp.actionCount;
        List<double[]> targets = new ArrayList<>();
        List<Criterion> which = new ArrayList<>();
        double[] lookahead = null;
        if (o.criteria().contains(Criterion.VALUE) || o.criteria().contains(Criterion.POLICY)) {
            double gamma = m.options().solver().gamma();
            lookahead = new double[n];
            double[] next = new double[smp.schemaSize];
            for (int r = 0; r < n; r++) {
                smp.stateT1(r, next);
                lookahead[r] = smp.reward[r] + gamma * m.solution().value(m.policy().stateOf(next));
            }
        }
        if (o.criteria().contains(Criterion.VALUE)) {
            targets.add(lookahead);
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
        if (o.criteria().contains(Criterion.POLICY)) {
            double lo = Double.POSITIVE_INFINITY;
            double hi = Double.NEGATIVE_INFINITY;
            for (double v : lookahead) {
                lo = Math.min(lo, v);
                hi = Math.max(hi, v);
            }
            double norm = n * (hi - lo);
            if (norm > 1e-12) {
                for (int s = 0; s < q; s++) {
                    Candidate cand = bestPolicySplit(s, qt.state(s).box(), o.minSideSteps() * smp.step(), rows[s],
                            lookahead, smp, o.minSamples(), actions, norm);
                    if (cand != null && cand.gain() > o.minGain()) {
                        best[s] = cand;
                    }
                }
            }
        }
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
        if (rows.length < 2 * minSamples) {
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
        double parentSse = 0;
        for (int a = 0; a < actions; a++) {
            parentSse += sse(sqAll[a], sumAll[a], nAll[a]);
        }
        double parent = parentSse;
        double[] sum = new double[actions];
        double[] sq = new double[actions];
        int[] na = new int[actions];
        return sweep(s, box, minSide, rows, smp, minSamples, criterion, new SideScore() {
            @Override
            public boolean reset(int v) {
                Arrays.fill(sum, 0);
                Arrays.fill(sq, 0);
                Arrays.fill(na, 0);
                return true;
            }

            @Override
            public void add(int r) {
                int a = smp.action[r];
                sum[a] += y[r];
                sq[a] += y[r] * y[r];
                na[a]++;
            }

            @Override
            public double gain(int left) {
                double child = 0;
                for (int b = 0; b < actions; b++) {
                    child += sse(sq[b], sum[b], na[b]) + sse(sqAll[b] - sq[b], sumAll[b] - sum[b], nAll[b] - na[b]);
                }
                return (parent - child) / total;
            }
        });
    }

    /** The running statistics of the rows below a candidate threshold, and the gain they give. */
    private interface SideScore {
        /** Starts the sweep of variable {@code v} (no row below the threshold); false skips {@code v}. */
        boolean reset(int v);

        /** Row {@code r} moves below the threshold. */
        void add(int r);

        /** The gain of the threshold with {@code left} rows below it. */
        double gain(int left);
    }

    /**
     * The best threshold over every variable of q-state {@code s}'s rows by {@code score}: the
     * midpoints between consecutive distinct sorted values (ties by row index) that leave
     * {@code minSamples} rows and {@code minSide} of width on each side; the first strictly best
     * wins (variables in order, then thresholds ascending). Null when none gains.
     */
    private static Candidate sweep(int s, Box box, double minSide, int[] rows, Samples smp, int minSamples,
                                   Criterion criterion, SideScore score) {
        int n = rows.length;
        double bestGain = 0;
        int bestVar = -1;
        double bestThr = Double.NaN;
        Integer[] order = new Integer[n];
        for (int v = 0; v < smp.t.length; v++) {
            double[] col = smp.t[v];
            if (!score.reset(v)) {
                continue;
            }
            for (int i = 0; i < n; i++) {
                order[i] = rows[i];
            }
            Arrays.sort(order, Comparator.comparingDouble((Integer r) -> col[r]).thenComparingInt(r -> r));
            for (int i = 0; i < n - 1; i++) {
                int r = order[i];
                score.add(r);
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
                double gain = score.gain(left);
                if (gain > bestGain) {
                    bestGain = gain;
                    bestVar = v;
                    bestThr = thr;
                }
            }
        }
        return bestVar < 0 ? null : new Candidate(s, bestVar, bestThr, criterion, bestGain);
    }

    /** Pseudo-samples that shrink a side's action mean towards the q-state's ({@link Criterion#POLICY}). */
    static final double POLICY_PRIOR = 10;

    /**
     * The threshold of q-state {@code s} where the two sides' greedy actions on the targets
     * {@code y} disagree most ({@link Criterion#POLICY}): the largest
     * {@code Σ_side n_side max_a m_side(a) − max_a Σ_side n_side m_side(a)} (zero unless the sides'
     * greedy actions differ), each side's action mean {@code m_side(a)} shrunk towards the
     * q-state's by {@link #POLICY_PRIOR} pseudo-samples, divided by {@code norm}; null when no
     * threshold leaves {@code minSamples} rows and {@code minSide} of width on each side or none
     * gains.
     */
    static Candidate bestPolicySplit(int s, Box box, double minSide, int[] rows, double[] y, Samples smp,
                                     int minSamples, int actions, double norm) {
        int n = rows.length;
        if (n < 2 * minSamples) {
            return null;
        }
        double[] sumAll = new double[actions];
        int[] nAll = new int[actions];
        for (int r : rows) {
            sumAll[smp.action[r]] += y[r];
            nAll[smp.action[r]]++;
        }
        double[] mean = new double[actions];
        for (int a = 0; a < actions; a++) {
            mean[a] = nAll[a] == 0 ? 0 : sumAll[a] / nAll[a];
        }
        double[] sum = new double[actions];
        int[] na = new int[actions];
        return sweep(s, box, minSide, rows, smp, minSamples, Criterion.POLICY, new SideScore() {
            @Override
            public boolean reset(int v) {
                Arrays.fill(sum, 0);
                Arrays.fill(na, 0);
                return true;
            }

            @Override
            public void add(int r) {
                sum[smp.action[r]] += y[r];
                na[smp.action[r]]++;
            }

            @Override
            public double gain(int left) {
                double bl = Double.NEGATIVE_INFINITY;
                double br = Double.NEGATIVE_INFINITY;
                double one = Double.NEGATIVE_INFINITY;
                for (int a = 0; a < actions; a++) {
                    if (nAll[a] == 0) {
                        continue;
                    }
                    double ml = (sum[a] + POLICY_PRIOR * mean[a]) / (na[a] + POLICY_PRIOR);
                    double mr = (sumAll[a] - sum[a] + POLICY_PRIOR * mean[a]) / (nAll[a] - na[a] + POLICY_PRIOR);
                    bl = Math.max(bl, ml);
                    br = Math.max(br, mr);
                    one = Math.max(one, left * ml + (n - left) * mr);
                }
                // against the best single action on the same estimates: zero unless the sides disagree
                return (left * bl + (n - left) * br - one) / norm;
            }
        });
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
        /** Blocked away from the domain's edge (where a clipped move stays put): an obstacle. */
        final boolean[] walled;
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
            walled = new boolean[n];
            Box dom = qt.domain();
            for (int r = 0; r < n; r++) {
                boolean same = true;
                for (int v = 0; v < t.length && same; v++) {
                    same = t[v][r] == t1[v][r];
                }
                blocked[r] = same;
                boolean edge = false;
                for (int v = 0; v < t.length; v++) {
                    edge |= t[v][r] <= dom.lo(v) || t[v][r] >= dom.hi(v);
                }
                walled[r] = same && !edge;
            }
        }

        private double step = Double.NaN;
        private int[][] directions;

        /**
         * {@code [variable][action]}: +1 or −1 when the action's moves that changed the position go
         * that way along the variable on average by more than half a step, else 0.
         */
        int[][] directions() {
            if (directions == null) {
                double[][] sum = new double[t.length][actionCount];
                int[] cnt = new int[actionCount];
                for (int r = 0; r < blocked.length; r++) {
                    if (!blocked[r]) {
                        cnt[action[r]]++;
                        for (int v = 0; v < t.length; v++) {
                            sum[v][action[r]] += t1[v][r] - t[v][r];
                        }
                    }
                }
                int[][] d = new int[t.length][actionCount];
                for (int v = 0; v < t.length; v++) {
                    for (int a = 0; a < actionCount; a++) {
                        double m = cnt[a] == 0 ? 0 : sum[v][a] / cnt[a];
                        d[v][a] = m > step() / 2 ? 1 : m < -step() / 2 ? -1 : 0;
                    }
                }
                directions = d;
            }
            return directions;
        }

        private double noise = Double.NaN;

        /**
         * The move noise (a standard deviation, m) estimated from the data: of the moves that
         * changed the position, the displacement across the largest one (the smaller coordinate
         * change), kept when under half a step (not a slip), median absolute value x 1.4826; 0 with
         * one variable or no such move.
         */
        double noise() {
            if (Double.isNaN(noise)) {
                int n = blocked.length;
                double[] d = new double[n];
                int k = 0;
                for (int r = 0; r < n && t.length > 1; r++) {
                    if (blocked[r]) {
                        continue;
                    }
                    double big = 0;
                    double small = Double.POSITIVE_INFINITY;
                    for (int v = 0; v < t.length; v++) {
                        double m = Math.abs(t1[v][r] - t[v][r]);
                        if (m > big) {
                            small = Math.min(small, big == 0 ? Double.POSITIVE_INFINITY : big);
                            big = m;
                        } else {
                            small = Math.min(small, m);
                        }
                    }
                    if (small < step() / 2) {
                        d[k++] = small;
                    }
                }
                if (k == 0) {
                    noise = 0;
                } else {
                    double[] s = Arrays.copyOf(d, k);
                    Arrays.sort(s);
                    noise = 1.4826 * s[k / 2];
                }
            }
            return noise;
        }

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

        /** Row {@code r}'s state at t in schema order. */
        void stateT(int r, double[] out) {
            for (int v = 0; v < out.length; v++) {
                out[v] = data.valueT(v, r);
            }
        }

        /** Row {@code r}'s state at t+1 in schema order. */
        void stateT1(int r, double[] out) {
            for (int v = 0; v < out.length; v++) {
                out[v] = data.valueT1(v, r);
            }
        }
    }
}
