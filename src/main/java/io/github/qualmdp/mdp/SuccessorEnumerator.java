package io.github.qualmdp.mdp;

import io.github.qualmdp.bn.Cpt;
import io.github.qualmdp.bn.Dbn;

import java.util.Arrays;

/**
 * Enumerates the successor distribution of (state, action) of a factored MDP: the product of the
 * t+1 CPTs, taken by the chain rule in the t+1 node order, depth first, skipping every branch of
 * probability zero (so no zero entry is ever produced). Successors come out in increasing flat
 * index (the first factor is the outermost loop, values ascending). The positive entries of every
 * CPT row are listed once, at construction, so a row with a few successors among many values
 * costs its successors, not its values. Reuses its buffers: one instance per thread.
 */
final class SuccessorEnumerator {
    private final int n;
    private final int[] card;
    private final int[][][] parents;
    private final int[][][] parentCards;
    /**
     * [action][var]: row r's positive values are nonZero[rowStart[r] … rowStart[r+1]), ascending,
     * with their probabilities at the same indices of positive.
     */
    private final int[][][] rowStart;
    private final int[][][] nonZero;
    private final double[][][] positive;
    private final int[] assignment;
    private int[] outStates = new int[16];
    private double[] outProbs = new double[16];
    private int count;

    SuccessorEnumerator(FactoredMdp mdp) {
        n = mdp.factorCount();
        card = mdp.cardinalities();
        int actions = mdp.actions().size();
        positive = new double[actions][n][];
        parents = new int[actions][n][];
        parentCards = new int[actions][n][];
        rowStart = new int[actions][n][];
        nonZero = new int[actions][n][];
        for (int a = 0; a < actions; a++) {
            Dbn d = mdp.dbn(a);
            for (int i = 0; i < n; i++) {
                Cpt c = d.cptOf(i);
                parents[a][i] = c.parents();
                parentCards[a][i] = c.parentCardinalities();
                int rows = c.rows();
                int[] start = new int[rows + 1];
                int kept = 0;
                for (int e = 0; e < c.entries(); e++) {
                    if (c.probability(e) > 0) {
                        kept++;
                    }
                }
                int[] nz = new int[kept];
                double[] pos = new double[kept];
                int k = 0;
                for (int r = 0; r < rows; r++) {
                    for (int e = c.start(r); e < c.end(r); e++) {
                        if (c.probability(e) > 0) {
                            nz[k] = c.value(e);
                            pos[k++] = c.probability(e);
                        }
                    }
                    start[r + 1] = k;
                }
                rowStart[a][i] = start;
                nonZero[a][i] = nz;
                positive[a][i] = pos;
            }
        }
        assignment = new int[2 * n];
    }

    /** Enumerates the successors of {@code state} under {@code action}; returns their number. */
    int enumerate(int state, int action) {
        int rest = state;
        for (int i = n - 1; i >= 0; i--) {
            assignment[i] = rest % card[i];
            rest /= card[i];
        }
        count = 0;
        dfs(action, 0, 1.0, 0);
        return count;
    }

    /** Successor {@code k} of the last enumeration. */
    int state(int k) {
        return outStates[k];
    }

    /** Probability of successor {@code k} of the last enumeration. */
    double probability(int k) {
        return outProbs[k];
    }

    int[] statesView() {
        return outStates;
    }

    double[] probabilitiesView() {
        return outProbs;
    }

    private void dfs(int action, int i, double p, int index) {
        if (i == n) {
            if (count == outStates.length) {
                outStates = Arrays.copyOf(outStates, 2 * count);
                outProbs = Arrays.copyOf(outProbs, 2 * count);
            }
            outStates[count] = index;
            outProbs[count] = p;
            count++;
            return;
        }
        int[] par = parents[action][i];
        int[] pc = parentCards[action][i];
        int row = 0;
        for (int j = 0; j < par.length; j++) {
            row = row * pc[j] + assignment[par[j]];
        }
        int c = card[i];
        double[] prob = positive[action][i];
        int[] nz = nonZero[action][i];
        int start = rowStart[action][i][row];
        int end = rowStart[action][i][row + 1];
        if (i == n - 1) {
            // the last factor: its successors directly, without a call per successor
            if (count + end - start > outStates.length) {
                int cap = Math.max(2 * outStates.length, count + end - start);
                outStates = Arrays.copyOf(outStates, cap);
                outProbs = Arrays.copyOf(outProbs, cap);
            }
            int m = count;
            int head = index * c;
            for (int k = start; k < end; k++) {
                int v = nz[k];
                double pq = p * prob[k];
                if (pq > 0) {
                    outStates[m] = head + v;
                    outProbs[m] = pq;
                    m++;
                }
            }
            count = m;
            return;
        }
        for (int k = start; k < end; k++) {
            int v = nz[k];
            double pq = p * prob[k];
            if (pq > 0) {
                assignment[n + i] = v;
                dfs(action, i + 1, pq, index * c + v);
            }
        }
    }
}
