package io.github.qualmdp.refine;

import io.github.qualmdp.qtree.Box;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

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
 */
final class ObstacleGap implements SplitCriterion {
    /** The largest probability of a gap under evenly spread positions that is still taken for an obstacle. */
    static final double SIGNIFICANCE = 1e-3;

    /** The fewest samples on each side of a gap split. */
    static final int MIN_SIDE_SAMPLES = 3;

    private final double minGap;

    /** The criterion for obstacles at least {@code minGap} thick (m). */
    ObstacleGap(double minGap) {
        this.minGap = minGap;
    }

    @Override
    public Criterion kind() {
        return Criterion.GAP;
    }

    @Override
    public List<Candidate> propose(Round round) {
        List<Candidate> out = new ArrayList<>();
        for (int s = 0; s < round.qtree().size(); s++) {
            Candidate c = gap(s, round.box(s), round.rows(s), round.samples(), minGap);
            if (c != null) {
                out.add(c);
            }
        }
        return out;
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
            double[] col = smp.t[v];
            for (int i = 0; i < n; i++) {
                xs[i] = col[rows[i]];
            }
            Arrays.sort(xs);
            double range = xs[n - 1] - xs[0];
            if (!(range > 0)) {
                continue;
            }
            for (int i = MIN_SIDE_SAMPLES - 1; i < n - MIN_SIDE_SAMPLES; i++) {
                double g = xs[i + 1] - xs[i];
                if (g < minGap || !(g > 0)) {
                    continue;
                }
                double f = g / range;
                double logP = Math.log(n - 1) + (n - 2) * Math.log1p(-f);
                double thr = xs[i] + g / 2;
                if (logP < best && thr > box.lo(v) && thr < box.hi(v) && !crossed(v, thr, rows, smp)) {
                    best = logP;
                    bestVar = v;
                    bestThr = thr;
                }
            }
        }
        if (bestVar < 0) {
            return null;
        }
        // a gap as wide as the range (every sample on a side at one position) has probability 0
        double gain = Double.isInfinite(best) ? Double.MAX_VALUE : -best / Math.log(10);
        return new Candidate(s, bestVar, bestThr, Criterion.GAP, gain);
    }
}
