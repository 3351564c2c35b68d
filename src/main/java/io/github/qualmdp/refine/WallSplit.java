package io.github.qualmdp.refine;

import io.github.qualmdp.qtree.Box;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;

/**
 * {@link Criterion#WALL}: obstacle faces and ends found from blocked moves, before any solution.
 * For every action whose moves go along a variable, the samples within one step of a candidate
 * threshold that move towards it either cross it ({@code C}) or stay put ({@code B}); the threshold
 * with the largest {@code B²/(B+C)} is a wall face, moved into the obstacle (the widest gap in the
 * positions in front of it: the robot is never inside an obstacle). Without a face, a wall's end:
 * the threshold across which moves stop being blocked, moved two noise-sigmas into the blocked
 * side. Gain: {@code B²/(B+C)} (or the end's Gini reduction) over the number of samples.
 */
final class WallSplit implements SplitCriterion {
    @Override
    public Criterion kind() {
        return Criterion.WALL;
    }

    @Override
    public List<Candidate> propose(Round round) {
        List<Candidate> out = new ArrayList<>();
        for (int s = 0; s < round.qtree().size(); s++) {
            Candidate c = wallSplit(s, round.box(s), round.rows(s), round.samples(), round.minSamples(),
                    round.minSide());
            if (c != null) {
                out.add(c);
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
                int from = Thresholds.lowerBound(xs, thr - step);
                int to = Thresholds.lowerBound(xs, thr + step);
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
        Candidate c = Thresholds.sweep(s, box, minSide, rows, smp, minSamples, Criterion.WALL,
                new EndScore(rows, smp, dir, minSamples));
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
        if (Thresholds.gStatistic(bl, nl - bl, br, nr - br) < END_SIGNIFICANCE) {
            return null; // the blocked fractions differ no more than chance would make them
        }
        boolean below = (double) bl / nl >= (double) br / nr;
        double thr = snapToEnd(v, c.threshold(), below, box, rows, smp, minSamples, minSide);
        // an end that meets a wall across it (the foot of the U's arms on its base) goes into that wall
        thr = snapToFace(v, thr, box, rows, smp, minSamples, minSide);
        return new Candidate(s, v, thr, Criterion.WALL, c.gain() / smp.action.length);
    }

    /**
     * The score of a wall end's threshold: among the moves along the other variables (those that
     * do not move along {@code v}), the Gini impurity of blocked moves that the split removes, where
     * the higher blocked fraction holds a third of {@code minSamples} and is at least twice the lower.
     */
    private static final class EndScore implements Thresholds.SideScore {
        private final int[] rows;
        private final Samples smp;
        private final int[][] dir;
        private final int minSamples;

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
            parent = Thresholds.gini(bAll, nAll);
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
            return parent - Thresholds.gini(bl, nl) - Thresholds.gini(br, nr);
        }

        EndScore(int[] rows, Samples smp, int[][] dir, int minSamples) {
            this.rows = rows;
            this.smp = smp;
            this.dir = dir;
            this.minSamples = minSamples;
        }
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
        return Thresholds.admissible(v, t, box, rows, smp, minSamples, minSide) ? t : thr;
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
        return obstacle && Thresholds.admissible(v, mid, box, rows, smp, minSamples, minSide) ? mid : thr;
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

    /**
     * The least G statistic (likelihood ratio of the side-by-blocked table of the moves across) of a
     * wall end: 20 is p of about 1e-5 for one degree of freedom, which the search over a few hundred
     * thresholds still leaves rare; a spurious end (moves that slipped into a face, counted on two
     * sides of an arbitrary threshold) scored under 10 on a tiny wall world (CriteriaTest).
     */
    static final double END_SIGNIFICANCE = 20;

    /** How far, in units of the move noise, a wall end's threshold moves into the blocked side. */
    static final double END_MARGIN = 2;

    /**
     * A wall face needs {@code B * WALL_RATIO >= C}: the wall covers at least about half of the
     * box's side (measured on the 7 scenarios, seed 1: 1 gave 0.910 mean score, 4 gave 0.904,
     * no limit 0.908).
     */
    static final double WALL_RATIO = 1;
}
