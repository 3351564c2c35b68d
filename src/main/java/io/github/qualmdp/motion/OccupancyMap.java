package io.github.qualmdp.motion;

import io.github.qualmdp.qtree.Box;

import java.util.BitSet;

/**
 * The free space a log shows: a uniform grid over a box whose cells are free when some position of
 * the log (at t or at t+1) falls in them. The robot is never inside an obstacle, so a cell that no
 * position reaches is taken for one; a move whose straight path meets such a cell is blocked. The
 * cell side is chosen from the density of positions, so that a free cell holds
 * {@code positionsPerCell} positions on average (a cell left empty by chance then has probability
 * about {@code exp(-positionsPerCell)}). Immutable.
 */
public final class OccupancyMap {
    /** Most cells a map may have; beyond it, cells are made larger. */
    static final long MAX_CELLS = 1L << 24;

    private final Box domain;
    private final double cell;
    private final int[] count;
    private final BitSet free;

    private OccupancyMap(Box domain, double cell, int[] count, BitSet free) {
        this.domain = domain;
        this.cell = cell;
        this.count = count;
        this.free = free;
    }

    /**
     * The map of the positions {@code t[v][r]} and {@code t1[v][r]} (one column per dimension of
     * {@code domain}), with cells that hold {@code positionsPerCell} positions on average.
     */
    public static OccupancyMap of(Box domain, double[][] t, double[][] t1, double positionsPerCell) {
        int k = domain.dimensions();
        if (t.length != k || t1.length != k) {
            throw new IllegalArgumentException("positions have " + t.length + " columns for a " + k + "-d domain");
        }
        if (!(positionsPerCell > 0) || !Double.isFinite(positionsPerCell)) {
            throw new IllegalArgumentException("positionsPerCell must be finite and > 0, got " + positionsPerCell);
        }
        int n = t.length == 0 ? 0 : t[0].length;
        double volume = 1;
        for (int v = 0; v < k; v++) {
            volume *= Math.max(domain.hi(v) - domain.lo(v), 1e-12);
        }
        double h = Math.pow(positionsPerCell * volume / Math.max(1, 2.0 * n), 1.0 / k);
        int[] cnt = counts(domain, h);
        while (cells(cnt) > MAX_CELLS) {
            h *= 1.25;
            cnt = counts(domain, h);
        }
        BitSet free = new BitSet();
        for (double[][] c : new double[][][] {t, t1}) {
            double[] p = new double[k];
            for (int r = 0; r < n; r++) {
                for (int v = 0; v < k; v++) {
                    p[v] = c[v][r];
                }
                free.set(index(domain, h, cnt, p));
            }
        }
        return new OccupancyMap(domain, h, cnt, free);
    }

    private static int[] counts(Box domain, double h) {
        int[] cnt = new int[domain.dimensions()];
        for (int v = 0; v < cnt.length; v++) {
            cnt[v] = Math.max(1, (int) Math.ceil((domain.hi(v) - domain.lo(v)) / h - 1e-9));
        }
        return cnt;
    }

    private static long cells(int[] cnt) {
        long c = 1;
        for (int x : cnt) {
            c *= x;
        }
        return c;
    }

    private static int index(Box domain, double h, int[] cnt, double[] p) {
        int idx = 0;
        for (int v = 0; v < cnt.length; v++) {
            int i = (int) Math.floor((p[v] - domain.lo(v)) / h);
            i = Math.min(cnt[v] - 1, Math.max(0, i));
            idx = idx * cnt[v] + i;
        }
        return idx;
    }

    /** The side of a cell. */
    public double cell() {
        return cell;
    }

    /** Whether the cell holding {@code p} (clipped to the domain) was visited. */
    public boolean isFree(double[] p) {
        return free.get(index(domain, cell, count, p));
    }

    /**
     * Whether the straight segment from {@code a} to {@code b} meets only visited cells (checked at
     * points half a cell apart, {@code b} included, {@code a} not).
     */
    public boolean pathFree(double[] a, double[] b) {
        double len = 0;
        for (int v = 0; v < a.length; v++) {
            len += (b[v] - a[v]) * (b[v] - a[v]);
        }
        len = Math.sqrt(len);
        int steps = Math.max(1, (int) Math.ceil(len / (cell / 2)));
        double[] p = new double[a.length];
        for (int i = 1; i <= steps; i++) {
            double f = (double) i / steps;
            for (int v = 0; v < a.length; v++) {
                p[v] = a[v] + f * (b[v] - a[v]);
            }
            if (!free.get(index(domain, cell, count, p))) {
                return false;
            }
        }
        return true;
    }

    /** The fraction of cells that were visited. */
    public double freeFraction() {
        return (double) free.cardinality() / cells(count);
    }
}
