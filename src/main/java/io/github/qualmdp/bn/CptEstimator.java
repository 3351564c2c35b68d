package io.github.qualmdp.bn;

import io.github.qualmdp.data.DiscreteDataset;

/**
 * Estimates a {@link Cpt} from data by a {@link CptPrior}. Stateless.
 */
public final class CptEstimator {
    private CptEstimator() {
    }

    /**
     * The CPT of {@code node} given {@code parents} (in that order, which numbers the rows).
     * {@code selfPrevious} is the node index of the node's t copy (used by {@link CptPrior.Unseen#STAY}
     * when it is among the parents), or -1.
     */
    public static Cpt estimate(DiscreteDataset data, int node, int[] parents, CptPrior prior, int selfPrevious) {
        CountTable counts = CountTable.count(data, node, parents);
        int r = counts.cardinality();
        int q = counts.rows();
        int[] c = counts.countsView();
        double[] marginal = smoothed(marginalCounts(data, node, r), 0, r, prior);
        int stayDigit = -1;
        if (prior.unseen() == CptPrior.Unseen.STAY && selfPrevious >= 0
                && data.variable(selfPrevious).cardinality() == r) {
            for (int i = 0; i < parents.length; i++) {
                if (parents[i] == selfPrevious) {
                    stayDigit = i;
                }
            }
        }
        int[] pc = counts.parentCardinalities();
        Cpt.Builder table = Cpt.builder(node, parents, pc, r);
        double[] stay = new double[r];
        int[] digits = new int[parents.length];
        for (int j = 0; j < q; j++) {
            int nij = 0;
            for (int k = 0; k < r; k++) {
                nij += c[j * r + k];
            }
            if (nij > 0) {
                table.addRow(smoothed(c, j * r, r, prior));
            } else if (stayDigit >= 0) {
                stay[digits[stayDigit]] = 1.0;
                table.addRow(stay);
                stay[digits[stayDigit]] = 0.0;
            } else {
                table.addRow(marginal);
            }
            // next configuration: last parent fastest
            for (int i = parents.length - 1; i >= 0; i--) {
                if (++digits[i] < pc[i]) {
                    break;
                }
                digits[i] = 0;
            }
        }
        return table.build();
    }

    private static int[] marginalCounts(DiscreteDataset data, int node, int r) {
        int[] m = new int[r];
        for (int x : data.column(node)) {
            m[x]++;
        }
        return m;
    }

    /** The smoothed distribution of {@code counts[from, from + r)}; uniform when it is empty. */
    static double[] smoothed(int[] counts, int from, int r, CptPrior prior) {
        double[] p = new double[r];
        long n = 0;
        int seen = 0;
        for (int k = 0; k < r; k++) {
            n += counts[from + k];
            if (counts[from + k] > 0) {
                seen++;
            }
        }
        if (n == 0) {
            java.util.Arrays.fill(p, 1.0 / r);
            return p;
        }
        double a = prior.alpha();
        boolean all = prior.support() == CptPrior.Support.ALL;
        double denom = n + a * (all ? r : seen);
        for (int k = 0; k < r; k++) {
            int nk = counts[from + k];
            p[k] = (all || nk > 0) ? (nk + a) / denom : 0.0;
        }
        return p;
    }
}
