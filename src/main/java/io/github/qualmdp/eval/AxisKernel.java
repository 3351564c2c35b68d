package io.github.qualmdp.eval;

import java.util.Arrays;

import org.apache.commons.math3.special.Erf;

/**
 * One axis's end-cell distribution of the oracle's grid ({@link OracleGrid}): the start uniform over
 * a cell's extent plus the step's component plus N(0, σ²), computed exactly (a uniform convolved with
 * a Gaussian, truncated at ±{@value #TRUNCATION} σ and renormalised), for a move with a fixed shift, per start position {@code j}:
 * P(end index = clamp(j + lo + k, 0, n−1) | start in cell j) = {@code w[k · n + j]}, for k in
 * [0, band). Clamping the index is exact: the area clips the end coordinate into the edge cell.
 */
final class AxisKernel {
    final int n;
    final int lo;
    final int band;
    final double[] w;

AxisKernel(int n, int lo, int band, double[] w) {
        this.n = n;
        this.lo = lo;
        this.band = band;
        this.w = w;
    }

    /** This one-position kernel at every position of an axis of {@code cells}, offsets moved by {@code shift}. */
    AxisKernel replicated(int cells, int shift) {
        double[] r = new double[band * cells];
        for (int k = 0; k < band; k++) {
            Arrays.fill(r, k * cells, (k + 1) * cells, w[k * n]);
        }
        return new AxisKernel(cells, lo + shift, band, r);
    }

    /** The weight of offset {@code k} at position {@code j}. */
    double weight(int k, int j) {
        return w[k * n + j];
    }

    /** Half-width, in standard deviations, of the Gaussian noise the kernels integrate over. */
    static final double TRUNCATION = 6;

    /**
     * The kernel of one axis with {@code n} cells from {@code origin} (the last one ending at
     * {@code max}), for a move of {@code shift} plus N(0, σ²).
     */
    static AxisKernel of(int n, double origin, double max, double cell, double shift, double sigma) {
        int[] first = new int[n];
        double[][] probs = new double[n][];
        int lo = Integer.MAX_VALUE;
        int hi = Integer.MIN_VALUE;
        for (int j = 0; j < n; j++) {
            double l = origin + j * cell;
            double w = Math.min(max, l + cell) - l;
            double from = l + shift - TRUNCATION * sigma;
            double to = l + w + shift + TRUNCATION * sigma;
            int kMin = (int) Math.floor((from - origin) / cell);
            int kMax = (int) Math.floor((to - origin) / cell);
            double[] p = new double[kMax - kMin + 1];
            double sum = 0;
            double below = endCdf(origin + kMin * (double) cell, l, w, shift, sigma);
            for (int k = kMin; k <= kMax; k++) {
                double above = endCdf(origin + (k + 1) * (double) cell, l, w, shift, sigma);
                double q = Math.max(0, above - below);
                p[k - kMin] = q;
                sum += q;
                below = above;
            }
            for (int k = 0; k < p.length; k++) {
                p[k] /= sum;
            }
            first[j] = kMin;
            probs[j] = p;
            lo = Math.min(lo, kMin - j);
            hi = Math.max(hi, kMax - j);
        }
        int band = hi - lo + 1;
        double[] wts = new double[band * n];
        for (int j = 0; j < n; j++) {
            int k0 = first[j] - j - lo;
            for (int k = 0; k < probs[j].length; k++) {
                wts[(k0 + k) * n + j] = probs[j][k];
            }
        }
        return new AxisKernel(n, lo, band, wts);
    }

    /**
     * P(l + w·U + shift + σZ &lt; t) for U uniform on [0, 1) and Z standard normal:
     * (σ/w)·[G((t−l−shift)/σ) − G((t−l−shift−w)/σ)] with G(z) = zΦ(z) + φ(z) the antiderivative of Φ.
     */
    static double endCdf(double t, double l, double w, double shift, double sigma) {
        double a = t - l - shift;
        if (sigma == 0) {
            return Math.min(1, Math.max(0, a / w));
        }
        return Math.min(1, Math.max(0, sigma / w * (g(a / sigma) - g((a - w) / sigma))));
    }

    private static double g(double z) {
        double cdf = 0.5 * Erf.erfc(-z / Math.sqrt(2));
        double pdf = Math.exp(-0.5 * z * z) / Math.sqrt(2 * Math.PI);
        return z * cdf + pdf;
    }
}
