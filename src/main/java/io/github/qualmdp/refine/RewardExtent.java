package io.github.qualmdp.refine;

import io.github.qualmdp.qtree.Box;


/**
 * {@link Criterion#EXTENT}: a rewarded q-state that reaches far past its samples. J48 places a
 * split midway between samples of different classes, so a goal or pit that few samples show
 * becomes a leaf whose box stretches wherever no sample contradicts it: on a generated world at
 * 5,000 transitions three samples of a goal inside a U made a strip 7 cm high and 4.2 m long, out
 * of the U and across the area, and the policy waited on the strip outside the U. The extent of
 * the q-state's own samples is what the data show of the reward; past it the box is a guess.
 *
 * <p>A box is rewarded when most of its samples' rewards differ from the background. Along each
 * variable and side, the band between the samples' extreme coordinate and the box's face, less a
 * margin of the mean spacing of the log's positions ({@code density^(−1/k)} in {@code k} variables),
 * is split off when positions at the log's mean density would put at least {@value #EXPECTED}
 * samples in it (none lie there) and the samples around the band (outside the box, within the
 * margin of it; at least {@value #EXPECTED}) have a mean reward nearer the background than the
 * box's: J48 drew the box past its samples, and the band's neighbours say that it is background (a
 * thin leaf inside a large pit, whose neighbours are pit too, stays whole). The band then holds no
 * sample and takes no reward of its own. Gain: the band's volume times the difference between the
 * box's reward and its neighbours' (reward misplaced). Results are kept per box.
 */
final class RewardExtent extends PerBoxCriterion {
    /** Samples the empty band would hold at the mean density: e^−3 ≈ 5% chance of none. */
    static final double EXPECTED = 3;

    private final double background;
    private final double density;

    /**
     * The criterion for a background reward {@code background} and a log of {@code density} samples
     * per unit volume of the domain.
     */
    RewardExtent(double background, double density) {
        super(Criterion.EXTENT);
        this.background = background;
        this.density = density;
    }

    /** The split of {@code box} (as a candidate of state −1), or null. */
    @Override
    Candidate split(Box box, int[] rows, Samples smp) {
        if (rows.length == 0) {
            return null;
        }
        int rewarded = 0;
        double sum = 0;
        for (int r : rows) {
            sum += smp.reward[r];
            if (Math.abs(smp.reward[r] - background) > 1e-12) {
                rewarded++;
            }
        }
        double reward = sum / rows.length;
        if (2 * rewarded <= rows.length || !(Math.abs(reward - background) > 0)) {
            return null;
        }
        int k = box.dimensions();
        double margin = Math.pow(density, -1.0 / k);
        Candidate best = null;
        for (int v = 0; v < k; v++) {
            double lo = Double.POSITIVE_INFINITY;
            double hi = Double.NEGATIVE_INFINITY;
            for (int r : rows) {
                lo = Math.min(lo, smp.t[v][r]);
                hi = Math.max(hi, smp.t[v][r]);
            }
            double up = hi + margin;
            double down = lo - margin;
            if (up < box.hi(v)) {
                best = better(best, box, v, up, box.hi(v), reward, margin, smp);
            }
            if (down > box.lo(v)) {
                best = better(best, box, v, box.lo(v), down, reward, margin, smp);
            }
        }
        return best;
    }

    /**
     * {@code best} or the split that cuts the band {@code [from, to]} on {@code v} off {@code box}
     * (at {@code from} or {@code to}, whichever is inside the box), when the band qualifies and its
     * gain is higher.
     */
    private Candidate better(Candidate best, Box box, int v, double from, double to, double reward, double margin,
                             Samples smp) {
        double band = (to - from) * box.volume() / (box.hi(v) - box.lo(v));
        if (!(band * density >= EXPECTED)) { // NaN too: a box of no width across
            return best;
        }
        // the samples outside the box within a margin of the band: what the data say of its reward
        int k = box.dimensions();
        int n = 0;
        double sum = 0;
        for (int r = 0; r < smp.reward.length; r++) {
            boolean near = true;
            boolean inside = true;
            for (int w = 0; w < k && near; w++) {
                double x = smp.t[w][r];
                double lo = w == v ? from : box.lo(w);
                double hi = w == v ? to : box.hi(w);
                near = x > lo - margin && x <= hi + margin;
                inside &= x > box.lo(w) && x <= box.hi(w);
            }
            if (near && !inside) {
                n++;
                sum += smp.reward[r];
            }
        }
        if (n < EXPECTED) {
            return best;
        }
        double around = sum / n;
        if (!(Math.abs(around - background) < Math.abs(around - reward))) {
            return best;
        }
        double gain = band * Math.abs(reward - around);
        if (!Double.isFinite(gain)) {
            return best;
        }
        double thr = from > box.lo(v) ? from : to;
        return best == null || gain > best.gain() ? new Candidate(-1, v, thr, Criterion.EXTENT, gain) : best;
    }
}
