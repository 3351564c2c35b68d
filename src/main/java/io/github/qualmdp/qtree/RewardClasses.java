package io.github.qualmdp.qtree;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * The reward as a nominal class for J48: one class per distinct reward value of a log, or, when a
 * log holds more distinct values than a limit, contiguous bins of them.
 *
 * <p>Binning rule: one-dimensional k-means (Lloyd's algorithm) over the sorted distinct values,
 * each weighted by how many rows hold it, with k = the limit, started from equal-frequency
 * groups (cut at the k-quantiles of the cumulative row weight) and iterated until no value changes
 * class (at most 200 rounds); empty groups are dropped. In one dimension every k-means cluster is
 * an interval of the sorted values, so a class is a range {@code [min, max]} of reward values;
 * close rewards share a class, distant ones do not. Deterministic, no random start.
 *
 * <p>Each class keeps its mean reward (over rows) and row count. Class names are the reward value
 * ({@code Double.toString}) for single-valued classes and {@code min..max} for bins.
 */
public final class RewardClasses {
    private final double[] min;
    private final double[] max;
    private final double[] mean;
    private final long[] count;
    private final List<String> names;

    private RewardClasses(double[] min, double[] max, double[] mean, long[] count) {
        this.min = min;
        this.max = max;
        this.mean = mean;
        this.count = count;
        List<String> n = new ArrayList<>();
        for (int c = 0; c < min.length; c++) {
            n.add(min[c] == max[c] ? Double.toString(min[c]) : min[c] + ".." + max[c]);
        }
        this.names = List.copyOf(n);
    }

    /**
     * The classes of {@code rewards}.
     *
     * @param rewards    the reward column, finite values, at least one
     * @param maxClasses the largest number of classes, at least 1
     */
    public static RewardClasses of(double[] rewards, int maxClasses) {
        if (maxClasses < 1) {
            throw new IllegalArgumentException("maxClasses must be at least 1, got " + maxClasses);
        }
        if (rewards.length == 0) {
            throw new IllegalArgumentException("no rewards");
        }
        double[] sorted = rewards.clone();
        Arrays.sort(sorted);
        if (!Double.isFinite(sorted[0]) || !Double.isFinite(sorted[sorted.length - 1])) {
            throw new IllegalArgumentException("rewards must be finite, found " + sorted[0] + " .. "
                    + sorted[sorted.length - 1]);
        }
        int m = 0;
        double[] v = new double[sorted.length];
        long[] w = new long[sorted.length];
        for (double r : sorted) {
            if (m > 0 && v[m - 1] == r) {
                w[m - 1]++;
            } else {
                v[m] = r;
                w[m] = 1;
                m++;
            }
        }
        v = Arrays.copyOf(v, m);
        w = Arrays.copyOf(w, m);
        int[] cls = new int[m];
        if (m <= maxClasses) {
            for (int i = 0; i < m; i++) {
                cls[i] = i;
            }
        } else {
            kMeans(v, w, maxClasses, cls);
        }
        int k = cls[m - 1] + 1;
        double[] lo = new double[k];
        double[] hi = new double[k];
        double[] sum = new double[k];
        long[] cnt = new long[k];
        Arrays.fill(lo, Double.POSITIVE_INFINITY);
        Arrays.fill(hi, Double.NEGATIVE_INFINITY);
        for (int i = 0; i < m; i++) {
            int c = cls[i];
            lo[c] = Math.min(lo[c], v[i]);
            hi[c] = Math.max(hi[c], v[i]);
            sum[c] += v[i] * w[i];
            cnt[c] += w[i];
        }
        double[] mean = new double[k];
        for (int c = 0; c < k; c++) {
            mean[c] = lo[c] == hi[c] ? lo[c] : Math.min(hi[c], Math.max(lo[c], sum[c] / cnt[c]));
        }
        return new RewardClasses(lo, hi, mean, cnt);
    }

    /** Weighted 1-D k-means on sorted distinct values; writes contiguous, renumbered classes to cls. */
    private static void kMeans(double[] v, long[] w, int k, int[] cls) {
        int m = v.length;
        long total = 0;
        for (long x : w) {
            total += x;
        }
        long before = 0;
        for (int i = 0; i < m; i++) {
            double mid = before + w[i] / 2.0;
            cls[i] = (int) Math.min(k - 1, Math.floor(k * mid / total));
            before += w[i];
        }
        renumber(cls);
        for (int round = 0; round < 200; round++) {
            int kk = cls[m - 1] + 1;
            double[] sum = new double[kk];
            long[] cnt = new long[kk];
            for (int i = 0; i < m; i++) {
                sum[cls[i]] += v[i] * w[i];
                cnt[cls[i]] += w[i];
            }
            double[] centre = new double[kk];
            for (int c = 0; c < kk; c++) {
                centre[c] = sum[c] / cnt[c];
            }
            boolean changed = false;
            int c = 0;
            for (int i = 0; i < m; i++) {
                while (c + 1 < kk && Math.abs(v[i] - centre[c + 1]) < Math.abs(v[i] - centre[c])) {
                    c++;
                }
                if (cls[i] != c) {
                    cls[i] = c;
                    changed = true;
                }
            }
            renumber(cls);
            if (!changed) {
                break;
            }
        }
    }

    /** Makes the non-decreasing class labels consecutive from 0. */
    private static void renumber(int[] cls) {
        int next = -1;
        int last = Integer.MIN_VALUE;
        for (int i = 0; i < cls.length; i++) {
            if (cls[i] != last) {
                last = cls[i];
                next++;
            }
            cls[i] = next;
        }
    }

    /** Number of classes. */
    public int size() {
        return min.length;
    }

    /** Class names, in class order (the nominal values of the reward class attribute). */
    public List<String> names() {
        return names;
    }

    /** Mean reward of the rows in class {@code c}. */
    public double mean(int c) {
        return mean[c];
    }

    /** Smallest reward value in class {@code c}. */
    public double min(int c) {
        return min[c];
    }

    /** Largest reward value in class {@code c}. */
    public double max(int c) {
        return max[c];
    }

    /** Number of rows in class {@code c}. */
    public long count(int c) {
        return count[c];
    }

    /** The class of reward {@code r}: the class whose range holds it, else the nearer neighbour. */
    public int classOf(double r) {
        int i = Arrays.binarySearch(min, r);
        if (i >= 0) {
            return i;
        }
        int c = -i - 2;
        if (c < 0) {
            return 0;
        }
        if (r > max[c] && c + 1 < min.length && min[c + 1] - r < r - max[c]) {
            return c + 1;
        }
        return c;
    }
}
