package io.github.qualmdp.bn;

import org.apache.commons.math3.special.Gamma;

/**
 * Evaluates a {@link Score} on count arrays, reading lnΓ(n + a) from cached tables for integer
 * n up to a cap (and from {@code Gamma.logGamma} above it, which is what the tables hold). One per
 * search; not thread-safe.
 */
final class LocalScorer {
    /** Largest n kept in a table: 2^12 + 1 doubles (32 KiB) per offset; larger counts are rare cells. */
    static final int TABLE_CAP = 1 << 12;

    private final Score score;
    private final int tableSize;
    private double[] offsets = new double[8];
    private double[][] tables = new double[8][];
    private int tableCount;

    /** A scorer whose tables cover counts up to {@code maxCount} (0: no tables, direct evaluation). */
    LocalScorer(Score score, long maxCount) {
        this.score = score;
        this.tableSize = maxCount <= 0 ? 0 : (int) Math.min(maxCount, TABLE_CAP) + 1;
    }

    /** The score of {@code counts[j * r + k]} for {@code q} configurations of a node with {@code r} values. */
    double logScore(int[] counts, int q, int r) {
        Terms t = new Terms(q, r);
        double s = 0;
        for (int j = 0, base = 0; j < q; j++, base += r) {
            int nij = 0;
            for (int k = 0; k < r; k++) {
                nij += counts[base + k];
            }
            if (nij == 0) {
                continue; // contributes exactly 0
            }
            double term = t.configuration(nij);
            for (int k = 0; k < r; k++) {
                int n = counts[base + k];
                if (n != 0) {
                    term += t.cell(n);
                }
            }
            s += term;
        }
        return s;
    }

    /**
     * The score {@link #logScore(int[], int, int)} gives the counts of {@code cells[0, n)}: one cell
     * number ({@code j * r + k}) per data row, sorted ascending, so that the non-zero counts come in
     * the same order and add up to the same double, without an array of {@code q * r} counts.
     */
    double logScoreOfSorted(int[] cells, int n, int q, int r) {
        Terms t = new Terms(q, r);
        double s = 0;
        for (int i = 0; i < n; ) {
            int j = cells[i] / r;
            int end = i;
            while (end < n && cells[end] / r == j) {
                end++;
            }
            double term = t.configuration(end - i);
            for (int a = i; a < end; ) {
                int b = a;
                while (b < end && cells[b] == cells[a]) {
                    b++;
                }
                term += t.cell(b - a);
                a = b;
            }
            s += term;
            i = end;
        }
        return s;
    }

    /** The terms of one score evaluation: a configuration's and a cell's, by their counts. */
    private final class Terms {
        private final double alpha;
        private final double rAlpha;
        private final double[] ta;
        private final double[] tr;
        private final double lgAlpha;
        private final double lgRAlpha;

        Terms(int q, int r) {
            alpha = score.cellAlpha(q, r);
            rAlpha = r * alpha;
            ta = table(alpha);
            tr = table(rAlpha);
            lgAlpha = Gamma.logGamma(alpha);
            lgRAlpha = Gamma.logGamma(rAlpha);
        }

        /** lnΓ(rα) − lnΓ(N_ij + rα). */
        double configuration(int nij) {
            return lgRAlpha - lg(tr, nij, rAlpha);
        }

        /** lnΓ(N_ijk + α) − lnΓ(α). */
        double cell(int n) {
            return lg(ta, n, alpha) - lgAlpha;
        }
    }

    private static double lg(double[] table, int n, double offset) {
        return table != null && n < table.length ? table[n] : Gamma.logGamma(n + offset);
    }

    private double[] table(double offset) {
        if (tableSize == 0) {
            return null;
        }
        for (int i = 0; i < tableCount; i++) {
            if (offsets[i] == offset) {
                return tables[i];
            }
        }
        if (tableCount == 16) {
            return null; // many distinct offsets (BDeu with many q): evaluate directly
        }
        double[] t = new double[tableSize];
        for (int n = 0; n < tableSize; n++) {
            t[n] = Gamma.logGamma(n + offset);
        }
        if (tableCount == offsets.length) {
            offsets = java.util.Arrays.copyOf(offsets, 2 * tableCount);
            tables = java.util.Arrays.copyOf(tables, 2 * tableCount);
        }
        offsets[tableCount] = offset;
        tables[tableCount++] = t;
        return t;
    }
}
