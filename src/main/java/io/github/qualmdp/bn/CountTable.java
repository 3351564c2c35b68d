package io.github.qualmdp.bn;

import io.github.qualmdp.data.DiscreteDataset;
import io.github.qualmdp.data.DiscreteVariable;

import java.util.Arrays;
import java.util.List;

/**
 * The sufficient statistics N_ijk of one node given one parent set: how many rows have the parent
 * configuration j and the node value k. Immutable (the frozen form of a {@link Builder}).
 * Configurations are numbered as in {@link Cpt}: mixed radix with the <em>last</em> parent varying
 * fastest; {@code count(j, k)} sits at {@code j * cardinality + k} of the underlying array.
 * Counting two disjoint sets of rows and merging the tables equals counting their union.
 */
public final class CountTable {
    private final int node;
    private final int cardinality;
    private final int[] parents;
    private final int[] parentCardinalities;
    private final int[] counts;
    private final long total;

    private CountTable(int node, int cardinality, int[] parents, int[] parentCardinalities, int[] counts) {
        this.node = node;
        this.cardinality = cardinality;
        this.parents = parents;
        this.parentCardinalities = parentCardinalities;
        this.counts = counts;
        long t = 0;
        for (int c : counts) {
            t += c;
        }
        this.total = t;
    }

    /** Counts every row of {@code data} for {@code node} given {@code parents} (node indices of data). */
    public static CountTable count(DiscreteDataset data, int node, int... parents) {
        Builder b = builder(data.variables(), node, parents).addRows(data, 0, data.rows());
        return new CountTable(node, b.cardinality, b.parents, b.parentCardinalities, b.counts); // b is dropped: no copy
    }

    /** An empty builder for {@code node} given {@code parents}; indices refer to {@code variables}. */
    public static Builder builder(List<DiscreteVariable> variables, int node, int... parents) {
        return new Builder(variables, node, parents);
    }

    public int node() {
        return node;
    }

    /** Number of values of the node (r). */
    public int cardinality() {
        return cardinality;
    }

    /** The parents, in the order that numbers the configurations (copy). */
    public int[] parents() {
        return parents.clone();
    }

    /** The parents' cardinalities, aligned with {@link #parents()} (copy). */
    public int[] parentCardinalities() {
        return parentCardinalities.clone();
    }

    /** Number of parent configurations (q); 1 without parents. */
    public int rows() {
        return counts.length / cardinality;
    }

    /** N_ijk: rows with parent configuration {@code row} and node value {@code value}. */
    public int count(int row, int value) {
        return counts[row * cardinality + value];
    }

    /** N_ij: rows with parent configuration {@code row}. */
    public int rowTotal(int row) {
        int s = 0;
        for (int k = row * cardinality, end = k + cardinality; k < end; k++) {
            s += counts[k];
        }
        return s;
    }

    /** Number of rows counted. */
    public long total() {
        return total;
    }

    /** A copy of the counts, {@code [row * cardinality + value]}. */
    public int[] counts() {
        return counts.clone();
    }

    int[] countsView() {
        return counts;
    }

    /** The configuration number of the parent values in {@code assignment} (indexed by node). */
    public int rowOf(int[] assignment) {
        int row = 0;
        for (int i = 0; i < parents.length; i++) {
            row = row * parentCardinalities[i] + assignment[parents[i]];
        }
        return row;
    }

    /** The sum of this table and {@code other}, which must be for the same node and parents. */
    public CountTable merge(CountTable other) {
        checkSameShape(other.node, other.cardinality, other.parents, other.parentCardinalities);
        int[] sum = counts.clone();
        for (int i = 0; i < sum.length; i++) {
            sum[i] = Math.addExact(sum[i], other.counts[i]);
        }
        return new CountTable(node, cardinality, parents, parentCardinalities, sum);
    }

    private void checkSameShape(int n, int card, int[] ps, int[] pcs) {
        if (n != node || card != cardinality || !Arrays.equals(ps, parents) || !Arrays.equals(pcs, parentCardinalities)) {
            throw new IllegalArgumentException("cannot merge counts of node " + n + " given " + Arrays.toString(ps)
                    + " into counts of node " + node + " given " + Arrays.toString(parents));
        }
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof CountTable t && t.node == node && t.cardinality == cardinality
                && Arrays.equals(t.parents, parents) && Arrays.equals(t.parentCardinalities, parentCardinalities)
                && Arrays.equals(t.counts, counts);
    }

    @Override
    public int hashCode() {
        return 31 * (31 * node + Arrays.hashCode(parents)) + Arrays.hashCode(counts);
    }

    @Override
    public String toString() {
        return "CountTable[node=" + node + ", parents=" + Arrays.toString(parents) + ", rows=" + rows()
                + ", total=" + total + "]";
    }

    /**
     * The mutable counting form: add rows (one by one, or a range of a data set in one pass per
     * column), merge other counts in, then {@link #freeze()}. Not thread-safe; one builder per thread
     * and merge the frozen tables.
     */
    public static final class Builder {
        private final int node;
        private final int cardinality;
        private final int[] parents;
        private final int[] parentCardinalities;
        private int[] counts;
        private int[] rowBuffer = new int[0];

        private Builder(List<DiscreteVariable> variables, int node, int[] parents) {
            if (node < 0 || node >= variables.size()) {
                throw new IllegalArgumentException("node " + node + " outside [0, " + variables.size() + ")");
            }
            this.node = node;
            this.cardinality = variables.get(node).cardinality();
            this.parents = parents.clone();
            this.parentCardinalities = new int[parents.length];
            long size = cardinality;
            for (int i = 0; i < parents.length; i++) {
                int p = parents[i];
                if (p < 0 || p >= variables.size()) {
                    throw new IllegalArgumentException("parent " + p + " outside [0, " + variables.size() + ")");
                }
                if (p == node) {
                    throw new IllegalArgumentException("node " + node + " cannot be its own parent");
                }
                for (int j = 0; j < i; j++) {
                    if (parents[j] == p) {
                        throw new IllegalArgumentException("parent " + p + " listed twice");
                    }
                }
                parentCardinalities[i] = variables.get(p).cardinality();
                size *= parentCardinalities[i];
            }
            if (size > Integer.MAX_VALUE - 8) {
                throw new IllegalArgumentException("count table of node " + node + " given " + Arrays.toString(parents)
                        + " would need " + size + " cells");
            }
            this.counts = new int[(int) size];
        }

        /** Counts one row; {@code assignment} holds a value for every variable (indexed by node). */
        public Builder add(int[] assignment) {
            int row = 0;
            for (int i = 0; i < parents.length; i++) {
                int v = assignment[parents[i]];
                if (v < 0 || v >= parentCardinalities[i]) {
                    throw new IllegalArgumentException("value " + v + " of parent " + parents[i] + " out of range");
                }
                row = row * parentCardinalities[i] + v;
            }
            int x = assignment[node];
            if (x < 0 || x >= cardinality) {
                throw new IllegalArgumentException("value " + x + " of node " + node + " out of range");
            }
            counts[row * cardinality + x]++;
            return this;
        }

        /** Counts rows {@code [from, to)} of {@code data} (whose variables match the builder's). */
        public Builder addRows(DiscreteDataset data, int from, int to) {
            if (from < 0 || to > data.rows() || from > to) {
                throw new IllegalArgumentException("row range [" + from + ", " + to + ") of " + data.rows() + " rows");
            }
            if (node >= data.width() || data.variable(node).cardinality() != cardinality) {
                throw new IllegalArgumentException("data set does not match the counted variables");
            }
            int n = to - from;
            if (rowBuffer.length < n) {
                rowBuffer = new int[n];
            }
            int[] cell = rowBuffer;
            Arrays.fill(cell, 0, n, 0);
            for (int i = 0; i < parents.length; i++) {
                if (parents[i] >= data.width() || data.variable(parents[i]).cardinality() != parentCardinalities[i]) {
                    throw new IllegalArgumentException("data set does not match the counted variables");
                }
                int[] col = data.column(parents[i]);
                int c = parentCardinalities[i];
                for (int k = 0; k < n; k++) {
                    cell[k] = cell[k] * c + col[from + k];
                }
            }
            int[] x = data.column(node);
            int r = cardinality;
            int[] cs = counts;
            for (int k = 0; k < n; k++) {
                cs[cell[k] * r + x[from + k]]++;
            }
            return this;
        }

        /** Adds the counts of {@code other} (same node and parents). */
        public Builder merge(CountTable other) {
            if (other.node != node || other.cardinality != cardinality || !Arrays.equals(other.parents, parents)
                    || !Arrays.equals(other.parentCardinalities, parentCardinalities)) {
                throw new IllegalArgumentException("cannot merge counts of node " + other.node + " given "
                        + Arrays.toString(other.parents) + " into counts of node " + node + " given "
                        + Arrays.toString(parents));
            }
            for (int i = 0; i < counts.length; i++) {
                counts[i] = Math.addExact(counts[i], other.counts[i]);
            }
            return this;
        }

        /** The immutable table of what was counted so far; the builder may go on counting. */
        public CountTable freeze() {
            return new CountTable(node, cardinality, parents.clone(), parentCardinalities.clone(), counts.clone());
        }
    }
}
