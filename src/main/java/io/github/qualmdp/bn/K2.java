package io.github.qualmdp.bn;

import io.github.qualmdp.data.DiscreteDataset;

import java.util.Arrays;
import java.util.Objects;

/**
 * The K2 structure search of Cooper and Herskovits (1992): nodes are visited in the ordering;
 * each starts with no parents and greedily takes, among its predecessors in the ordering that are
 * not yet parents (and that the {@link ParentFilter} allows), the one whose addition gives the
 * highest score, as long as that score is strictly higher than the current one and the node has
 * fewer than u parents.
 *
 * <p>A search may name required parents ({@link #search(DiscreteDataset, K2Options, ParentFilter,
 * ParentFilter)}): a node takes them first, in ordering order and whatever they score, then
 * continues greedily from their score. Weka's {@code K2} does the same for the class node when it
 * starts from a naive Bayes network (without {@code -N}).
 *
 * <p>Ties: candidates are tried in ordering order and a candidate replaces the best so far only
 * when its score is strictly greater, so on an exact tie the candidate that comes earliest in the
 * ordering wins; a candidate that only ties with the current score is not added. This is what
 * Weka's {@code K2} does ({@code if (fScore > fBestScore)} over {@code nOrder[0..iOrder-1]}).
 *
 * <p>Counting: one pass over the rows per (node, candidate parent set) into a reused int array,
 * the configuration index kept per row in a reused int array and updated in one pass when a parent
 * is added; no boxing, no maps. A table of many more cells than rows (a grid's {@code Q_t1} given
 * {@code Q_t}: millions of cells, a few thousand rows) is scored from the rows' sorted cell numbers
 * instead, to the same double. Stateless and thread-safe; each call allocates its own buffers.
 */
public final class K2 {
    /** Largest count table (cells) a candidate may need; beyond it the search refuses the data set. */
    static final long MAX_CELLS = 1L << 28;

    /** Most cells per row (plus {@link #DENSE_SLACK}) that are counted in an array of counts. */
    static final int DENSE_CELLS_PER_ROW = 16;
    static final int DENSE_SLACK = 1 << 12;

    private static final ParentFilter NONE_REQUIRED = (child, parent) -> false;

    private K2() {
    }

    /** K2 over all predecessors. */
    public static Structure search(DiscreteDataset data, K2Options options) {
        return search(data, options, ParentFilter.ANY);
    }

    /** K2 over the predecessors that {@code filter} allows. */
    public static Structure search(DiscreteDataset data, K2Options options, ParentFilter filter) {
        return search(data, options, filter, NONE_REQUIRED);
    }

    /**
     * K2 over the predecessors that {@code filter} allows, each node first taking (up to u) the
     * allowed predecessors that {@code required} names, whatever they score.
     */
    public static Structure search(DiscreteDataset data, K2Options options, ParentFilter filter,
                                   ParentFilter required) {
        Objects.requireNonNull(data, "data");
        Objects.requireNonNull(options, "options");
        Objects.requireNonNull(filter, "filter");
        Objects.requireNonNull(required, "required");
        int width = data.width();
        int rows = data.rows();
        int[] order = options.orderingFor(width);
        int u = options.maxParents();
        LocalScorer scorer = new LocalScorer(options.score(), rows);
        int[] card = new int[width];
        for (int v = 0; v < width; v++) {
            card[v] = data.variable(v).cardinality();
        }
        int[] cell = new int[rows];
        Counter counter = new Counter(rows);
        int[][] parents = new int[width][];
        double[] scores = new double[width];
        boolean[] isParent = new boolean[width];

        for (int pos = 0; pos < width; pos++) {
            int node = order[pos];
            int r = card[node];
            int[] x = data.column(node);
            System.arraycopy(x, 0, cell, 0, rows); // cell = config * r + value, config 0
            int q = 1;
            double best = counter.score(scorer, cell, 1, r);
            int[] chosen = new int[Math.min(u, pos)];
            int nChosen = 0;
            Arrays.fill(isParent, false);
            for (int pos2 = 0; pos2 < pos && nChosen < u; pos2++) {
                int cand = order[pos2];
                if (!filter.allows(node, cand) || !required.allows(node, cand)) {
                    continue;
                }
                long cells = (long) q * card[cand] * r;
                if (cells > MAX_CELLS) {
                    throw new IllegalArgumentException("K2: node " + data.variable(node).name() + " with "
                            + (nChosen + 1) + " required parents would need " + cells + " counts");
                }
                q = addParent(data.column(cand), cell, q, r, rows, card[cand]);
                isParent[cand] = true;
                chosen[nChosen++] = cand;
                best = counter.score(scorer, cell, q, r);
            }
            while (nChosen < u) {
                Pick p = bestCandidate(data, order, pos, node, filter, isParent, card, cell, q, r, counter, scorer,
                        best, nChosen);
                int bestCand = p.candidate();
                best = p.score();
                if (bestCand < 0) {
                    break;
                }
                q = addParent(data.column(bestCand), cell, q, r, rows, card[bestCand]);
                isParent[bestCand] = true;
                chosen[nChosen++] = bestCand;
            }
            parents[node] = Arrays.copyOf(chosen, nChosen);
            scores[node] = best;
        }
        return new Structure(order, parents, scores);
    }

    /** A candidate parent (-1: none) and the node's score with it. */
    private record Pick(int candidate, double score) {
    }

    /**
     * The allowed predecessor of {@code node} (not yet a parent) that raises its score the most above
     * {@code best}, the node's cells with {@code q} parent configurations so far being {@code cell};
     * -1 and {@code best} when none does.
     */
    private static Pick bestCandidate(DiscreteDataset data, int[] order, int pos, int node, ParentFilter filter,
                                      boolean[] isParent, int[] card, int[] cell, int q, int r, Counter counter,
                                      LocalScorer scorer, double best, int nChosen) {
        int rows = data.rows();
        int bestCand = -1;
        for (int pos2 = 0; pos2 < pos; pos2++) {
            int cand = order[pos2];
            if (isParent[cand] || !filter.allows(node, cand)) {
                continue;
            }
            int cc = card[cand];
            long cells = (long) q * cc * r;
            if (cells > MAX_CELLS) {
                throw new IllegalArgumentException("K2: node " + data.variable(node).name() + " with "
                        + (nChosen + 1) + " parents would need " + cells + " counts; lower maxParents");
            }
            int stride = q * r;
            int[] xc = data.column(cand);
            int[] with = counter.keys;
            // the candidate is the slowest digit of the configuration
            for (int k = 0; k < rows; k++) {
                with[k] = xc[k] * stride + cell[k];
            }
            double s = counter.score(scorer, with, q * cc, r);
            if (s > best) {
                best = s;
                bestCand = cand;
            }
        }
        return new Pick(bestCand, best);
    }

    /**
     * Makes the parent whose column is {@code xc} the slowest digit of every row's cell
     * ({@code config * r + value}, {@code q} configurations so far); the new number of
     * configurations.
     */
    private static int addParent(int[] xc, int[] cell, int q, int r, int rows, int card) {
        int stride = q * r;
        for (int k = 0; k < rows; k++) {
            cell[k] += xc[k] * stride;
        }
        return q * card;
    }

    /** Scores the counts of the rows' cells, in an array of counts or from the sorted cells. */
    private static final class Counter {
        final int[] keys;
        private final int[] sorted;
        private int[] counts = new int[64];

        Counter(int rows) {
            keys = new int[rows];
            sorted = new int[rows];
        }

        /** The score of the counts of {@code cells} (one {@code config * r + value} per row) over q configurations. */
        double score(LocalScorer scorer, int[] cells, int q, int r) {
            int rows = sorted.length;
            int size = q * r;
            if (size <= (long) DENSE_CELLS_PER_ROW * rows + DENSE_SLACK) {
                if (counts.length < size) {
                    counts = new int[Math.max(size, 2 * counts.length)];
                }
                Arrays.fill(counts, 0, size, 0);
                for (int k = 0; k < rows; k++) {
                    counts[cells[k]]++;
                }
                return scorer.logScore(counts, q, r);
            }
            System.arraycopy(cells, 0, sorted, 0, rows);
            Arrays.sort(sorted);
            return scorer.logScoreOfSorted(sorted, rows, q, r);
        }
    }
}
