package io.github.qualmdp.qtree;

import java.util.Arrays;

/**
 * An axis-aligned box over the Q-tree's variables: per variable an interval from {@code lo(v)} to
 * {@code hi(v)}. It describes a q-state's region clipped to the domain, or the domain itself.
 *
 * <p>Semantics (as the Q-tree's splits, {@code value <= threshold} goes left): inside the domain
 * a q-state's interval is {@code (lo, hi]}, open below and closed above; where {@code lo} is the
 * domain's own lower bound it is closed, {@code [lo, hi]}. The domain itself is closed on both
 * sides. So the boxes of a Q-tree tile the domain exactly: every point of the domain lies in one
 * box ({@link #contains(double[], Box)}). A box is empty ({@code lo > hi} on some variable) only
 * when a split threshold lies outside a domain given by the caller.
 */
public final class Box {
    private final double[] lo;
    private final double[] hi;

    /** A box with bounds {@code lo[v] .. hi[v]}; the arrays are copied; bounds must not be NaN. */
    public Box(double[] lo, double[] hi) {
        if (lo.length != hi.length) {
            throw new IllegalArgumentException("lo has " + lo.length + " bounds, hi has " + hi.length);
        }
        for (int v = 0; v < lo.length; v++) {
            if (Double.isNaN(lo[v]) || Double.isNaN(hi[v])) {
                throw new IllegalArgumentException("box bound of variable " + v + " is NaN");
            }
        }
        this.lo = lo.clone();
        this.hi = hi.clone();
    }

    /** A domain: finite bounds with {@code lo[v] <= hi[v]}. */
    public static Box domain(double[] lo, double[] hi) {
        Box b = new Box(lo, hi);
        for (int v = 0; v < lo.length; v++) {
            if (!Double.isFinite(lo[v]) || !Double.isFinite(hi[v]) || lo[v] > hi[v]) {
                throw new IllegalArgumentException("domain of variable " + v + " is [" + lo[v] + ", " + hi[v]
                        + "], expected finite bounds with lo <= hi");
            }
        }
        return b;
    }

    /** Number of variables. */
    public int dimensions() {
        return lo.length;
    }

    public double lo(int v) {
        return lo[v];
    }

    public double hi(int v) {
        return hi[v];
    }

    /** A copy of the lower bounds. */
    public double[] lo() {
        return lo.clone();
    }

    /** A copy of the upper bounds. */
    public double[] hi() {
        return hi.clone();
    }

    /** True when some variable has {@code lo > hi}. */
    public boolean isEmpty() {
        for (int v = 0; v < lo.length; v++) {
            if (lo[v] > hi[v]) {
                return true;
            }
        }
        return false;
    }

    /** Product of the widths {@code hi - lo} (0 for an empty box). */
    public double volume() {
        if (isEmpty()) {
            return 0;
        }
        double p = 1;
        for (int v = 0; v < lo.length; v++) {
            p *= hi[v] - lo[v];
        }
        return p;
    }

    /**
     * Whether {@code point} lies in this q-state box of {@code domain}: for every variable
     * {@code lo < x <= hi}, or {@code x == lo} where {@code lo} is the domain's lower bound.
     */
    public boolean contains(double[] point, Box domain) {
        for (int v = 0; v < lo.length; v++) {
            double x = point[v];
            if (!(x <= hi[v] && (x > lo[v] || (x == lo[v] && lo[v] == domain.lo[v])))) {
                return false;
            }
        }
        return true;
    }

    /** The box with variable {@code v}'s bounds replaced. */
    Box with(int v, double newLo, double newHi) {
        double[] l = lo.clone();
        double[] h = hi.clone();
        l[v] = newLo;
        h[v] = newHi;
        return new Box(l, h);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Box b && Arrays.equals(lo, b.lo) && Arrays.equals(hi, b.hi);
    }

    @Override
    public int hashCode() {
        return 31 * Arrays.hashCode(lo) + Arrays.hashCode(hi);
    }

    @Override
    public String toString() {
        StringBuilder s = new StringBuilder("Box[");
        for (int v = 0; v < lo.length; v++) {
            s.append(v == 0 ? "" : ", ").append(lo[v]).append("..").append(hi[v]);
        }
        return s.append(']').toString();
    }
}
