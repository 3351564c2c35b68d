package io.github.qualmdp.refine;

import io.github.qualmdp.qtree.Box;

import java.util.Arrays;
import java.util.Comparator;

/**
 * The threshold search that the criteria share: candidate thresholds are the midpoints between
 * consecutive distinct coordinates of a q-state's samples, swept in ascending order on every
 * variable, and a split is admissible when it leaves a minimum of samples and of width on each
 * side. Also the small geometric helpers (longest side, lower bound) that criteria use.
 */
final class Thresholds {
    private Thresholds() {
    }

    /** The running statistics of the samples below a candidate threshold, and the gain they give. */
    interface SideScore {
        /** Starts the sweep of variable {@code v} (no sample below the threshold); false skips {@code v}. */
        boolean reset(int v);

        /** Sample {@code r} moves below the threshold. */
        void add(int r);

        /** The gain of the threshold with {@code left} samples below it. */
        double gain(int left);
    }

    /**
     * The best threshold over every variable of q-state {@code s}'s samples {@code rows} by
     * {@code score}: the midpoints between consecutive distinct sorted values (ties by row index)
     * that leave {@code minSamples} samples and {@code minSide} of width on each side; the first
     * strictly best wins (variables in order, then thresholds ascending). Null when none gains.
     */
    static Candidate sweep(int s, Box box, double minSide, int[] rows, Samples smp, int minSamples,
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
     * The halving of q-state {@code s} at the midpoint of its longest side, or null when that side
     * is at most {@code limit} wide or the halves would not keep {@code minSamples} samples each.
     */
    static Candidate halving(Round round, int s, double limit, Criterion criterion) {
        Box b = round.box(s);
        int v = longestSide(b);
        double w = b.hi(v) - b.lo(v);
        double mid = b.lo(v) + w / 2;
        if (w > limit * (1 + 1e-9) && round.admissible(s, v, mid, false)) {
            return new Candidate(s, v, mid, criterion, w);
        }
        return null;
    }

    /** The first index of sorted {@code xs} with a value >= {@code x}. */
    static int lowerBound(double[] xs, double x) {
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

    /**
     * The G statistic (twice the log-likelihood ratio) of the 2x2 table {@code [[a, b], [c, d]]}
     * against independence of rows and columns; 0 for an empty table.
     */
    static double gStatistic(int a, int b, int c, int d) {
        double n = (double) a + b + c + d;
        if (n == 0) {
            return 0;
        }
        double r1 = a + b;
        double r2 = c + d;
        double c1 = a + c;
        double c2 = b + d;
        return 2 * (xlog(a, r1 * c1 / n) + xlog(b, r1 * c2 / n) + xlog(c, r2 * c1 / n) + xlog(d, r2 * c2 / n));
    }

    private static double xlog(double observed, double expected) {
        return observed > 0 ? observed * Math.log(observed / expected) : 0;
    }

    /** {@code n} times the Gini impurity of {@code b} positives among {@code n}. */
    static double gini(int b, int n) {
        return n == 0 ? 0 : b * (1 - (double) b / n);
    }

    /** The squared error about the mean of {@code n} values with sum {@code sum} and sum of squares {@code sq}. */
    static double sse(double sq, double sum, int n) {
        return n == 0 ? 0 : Math.max(0, sq - sum * sum / n);
    }
}
