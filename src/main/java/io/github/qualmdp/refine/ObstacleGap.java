package io.github.qualmdp.refine;

import io.github.qualmdp.qtree.Box;

import java.util.Arrays;

/**
 * {@link Criterion#GAP}: q-states that hold both sides of an obstacle. The robot is never inside an
 * obstacle, so a box that an obstacle crosses from side to side leaves an empty band in its
 * samples' coordinates along the axis across it; such a box joins positions that no move connects
 * and its moves leak through the wall in the model. The widest interior gap between consecutive
 * coordinates of a box's samples along a variable is an obstacle when it is at least
 * {@code minGap} wide and improbable for positions spread evenly over their range: {@code n}
 * positions leave a given one of their {@code n - 1} spacings at least a fraction {@code f} of the
 * range with probability {@code (1 − f)^(n − 2)}, so the gap is kept when
 * {@code (n − 1)(1 − f)^(n − 2) <} {@value #SIGNIFICANCE} and no move of the box's samples crosses it
 * (positions are not spread evenly: moves of one step from the area's edge leave sparse bands
 * between the edge and a step from it, which moves cross). The split is at the gap's middle, with
 * at least {@value #MIN_SIDE_SAMPLES} samples a side and no minimum width (the obstacle takes the
 * width). Gain: {@code −log10} of that probability (the largest double when it is 0).
 *
 * <p>A box whose free space is L-shaped around an obstacle (a strip below a U's bottom wall and a
 * column beside its arm, with a strip inside the U) leaves no band on any axis: the column fills
 * the band of the wall, the strip that of the arm. For such a box the criterion looks for a cut on
 * one variable (between two consecutive sample coordinates, at most {@value #MAX_CUTS} cuts evenly
 * over the samples' order) after which one side's samples leave such a gap on another variable,
 * its probability multiplied by the number of cuts and sides tried; the split is at the cut (the
 * gap itself is split when the criterion next sees the side). Results are kept per box, so a
 * refinement computes each box's split once.
 */
final class ObstacleGap extends PerBoxCriterion {
    /** The largest probability of a gap under evenly spread positions that is still taken for an obstacle. */
    static final double SIGNIFICANCE = 1e-3;

    /** The fewest samples on each side of a gap split. */
    static final int MIN_SIDE_SAMPLES = 3;

    /**
     * About the most cuts tried per variable for a gap on one side of a cut: a box of a few dozen
     * samples (where the L-shapes are found) is cut between every two, one of thousands within
     * 1/64 of its samples, which bounds the search's time.
     */
    static final int MAX_CUTS = 64;

    private final double minGap;

    /** The criterion for obstacles at least {@code minGap} thick (m). */
    ObstacleGap(double minGap) {
        super(Criterion.GAP);
        this.minGap = minGap;
    }

    @Override
    Candidate split(Box box, int[] rows, Samples smp) {
        Candidate c = gap(-1, box, rows, smp, minGap);
        return c != null ? c : cutThenGap(-1, box, rows, smp, minGap);
    }

    /** Whether a move of one of {@code rows} went from one side of {@code thr} on {@code v} to the other. */
    private static boolean crossed(int v, double thr, int[] rows, Samples smp) {
        for (int r : rows) {
            if ((smp.t[v][r] - thr) * (smp.t1[v][r] - thr) < 0) {
                return true;
            }
        }
        return false;
    }

    /** An empty band in the samples' coordinates: the natural log of its probability, and its middle. */
    private record Band(double logP, double middle) {
    }

    /**
     * The most significant band of {@code rows} on {@code v} that no move of theirs crosses, inside
     * {@code box}; null when none is at least {@code minGap} wide with {@value #MIN_SIDE_SAMPLES}
     * samples a side.
     */
    private static Band widestGap(int v, int[] rows, Samples smp, double minGap, Box box, double[] xs) {
        int n = rows.length;
        double[] col = smp.t[v];
        for (int i = 0; i < n; i++) {
            xs[i] = col[rows[i]];
        }
        Arrays.sort(xs, 0, n);
        double range = xs[n - 1] - xs[0];
        if (!(range > 0)) {
            return null;
        }
        Band best = null;
        for (int i = MIN_SIDE_SAMPLES - 1; i < n - MIN_SIDE_SAMPLES; i++) {
            double g = xs[i + 1] - xs[i];
            if (g < minGap || !(g > 0)) {
                continue;
            }
            double logP = Math.log(n - 1) + (n - 2) * Math.log1p(-g / range);
            double thr = xs[i] + g / 2;
            if ((best == null || logP < best.logP()) && thr > box.lo(v) && thr < box.hi(v)
                    && !crossed(v, thr, rows, smp)) {
                best = new Band(logP, thr);
            }
        }
        return best;
    }

    /** The obstacle gap of q-state {@code s}, or null when its samples leave none. */
    static Candidate gap(int s, Box box, int[] rows, Samples smp, double minGap) {
        int n = rows.length;
        if (n < 2 * MIN_SIDE_SAMPLES) {
            return null;
        }
        double best = Math.log(SIGNIFICANCE);
        int bestVar = -1;
        double bestThr = Double.NaN;
        double[] xs = new double[n];
        for (int v = 0; v < smp.t.length; v++) {
            Band g = widestGap(v, rows, smp, minGap, box, xs);
            if (g != null && g.logP() < best) {
                best = g.logP();
                bestVar = v;
                bestThr = g.middle();
            }
        }
        return bestVar < 0 ? null : candidate(s, bestVar, bestThr, best);
    }

    /**
     * The cut of q-state {@code s} on one variable after which one side's samples leave an obstacle
     * gap on another, or null when no cut does (see the class comment).
     */
    static Candidate cutThenGap(int s, Box box, int[] rows, Samples smp, double minGap) {
        int n = rows.length;
        if (n < 3 * MIN_SIDE_SAMPLES) {
            return null;
        }
        double best = Math.log(SIGNIFICANCE);
        int bestVar = -1;
        double bestThr = Double.NaN;
        double[] xs = new double[n];
        for (int u = 0; u < smp.t.length; u++) {
            double[] cu = smp.t[u];
            int[] sorted = Arrays.stream(rows).boxed().sorted((a, b) -> Double.compare(cu[a], cu[b]))
                    .mapToInt(Integer::intValue).toArray();
            int stride = Math.max(1, (n - 2 * MIN_SIDE_SAMPLES) / MAX_CUTS);
            int tried = 0;
            double sideBest = Double.POSITIVE_INFINITY;
            double sideCut = Double.NaN;
            for (int i = MIN_SIDE_SAMPLES - 1; i < n - MIN_SIDE_SAMPLES; i += stride) {
                double a = cu[sorted[i]];
                double b = cu[sorted[i + 1]];
                double cut = a + (b - a) / 2;
                if (!(b > a) || !(cut > box.lo(u) && cut < box.hi(u))) {
                    continue;
                }
                tried++;
                int[][] sides = {Arrays.copyOfRange(sorted, 0, i + 1), Arrays.copyOfRange(sorted, i + 1, n)};
                for (int[] side : sides) {
                    if (side.length < 2 * MIN_SIDE_SAMPLES) {
                        continue;
                    }
                    for (int v = 0; v < smp.t.length; v++) {
                        Band g = v == u ? null : widestGap(v, side, smp, minGap, box, xs);
                        if (g != null && g.logP() < sideBest) {
                            sideBest = g.logP();
                            sideCut = cut;
                        }
                    }
                }
            }
            // the same correction for every cut on u: the most significant band decides
            double corrected = sideBest + Math.log(Math.max(1, 2 * tried));
            if (corrected < best) {
                best = corrected;
                bestVar = u;
                bestThr = sideCut;
            }
        }
        return bestVar < 0 ? null : candidate(s, bestVar, bestThr, best);
    }

    /** A gap split with gain {@code −log10} of probability {@code exp(logP)} (the largest double when it is 0). */
    private static Candidate candidate(int s, int var, double thr, double logP) {
        double gain = Double.isInfinite(logP) ? Double.MAX_VALUE : -logP / Math.log(10);
        return new Candidate(s, var, thr, Criterion.GAP, gain);
    }
}
