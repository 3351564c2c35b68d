package io.github.qualmdp.data;

/**
 * The domain a user declares for a numeric state variable ({@code learn --bounds VAR=LO:HI} or
 * {@code --periodic VAR=LO:HI}): its bounds, and whether it lives on a circle whose period is
 * {@code hi - lo} (an angle: {@code lo} and {@code hi} are then the same state). A declared range is
 * the model's domain instead of the observed minimum and maximum; a periodic variable's values are
 * wrapped into {@code [lo, hi)} and its displacements go the short way round.
 *
 * @param lo       the lower bound, finite
 * @param hi       the upper bound, finite and above {@code lo}
 * @param periodic whether the variable wraps from {@code hi} back to {@code lo}
 */
public record VariableRange(double lo, double hi, boolean periodic) {
    public VariableRange {
        if (!Double.isFinite(lo) || !Double.isFinite(hi) || !(hi > lo)) {
            throw new IllegalArgumentException("expected finite LO < HI, got " + lo + ":" + hi);
        }
    }

    /** The period {@code hi - lo} of a periodic range; 0 for bounds. */
    public double period() {
        return periodic ? hi - lo : 0;
    }

    /**
     * {@code x} in this range: wrapped into {@code [lo, hi)} when periodic (so {@code hi} itself is
     * {@code lo}), else clipped to {@code [lo, hi]}.
     */
    public double fold(double x) {
        if (!periodic) {
            return Math.max(lo, Math.min(hi, x));
        }
        if (x >= lo && x < hi) {
            return x;
        }
        double p = hi - lo;
        double w = lo + ((x - lo) % p + p) % p;
        return w >= hi ? lo : w;
    }

    /** Whether {@code x} is already in the range ({@code [lo, hi)} when periodic, else {@code [lo, hi]}). */
    public boolean contains(double x) {
        return x >= lo && (periodic ? x < hi : x <= hi);
    }

    /**
     * The displacement from {@code from} to {@code to}: {@code to - from}, or for a periodic range the
     * short way round, in {@code [-period/2, period/2)}.
     */
    public double displacement(double from, double to) {
        double d = to - from;
        if (!periodic) {
            return d;
        }
        double p = hi - lo;
        double w = ((d + p / 2) % p + p) % p - p / 2;
        return w >= p / 2 ? w - p : w;
    }

    /** {@code LO:HI} as a flag takes it. */
    @Override
    public String toString() {
        return lo + ":" + hi;
    }
}
