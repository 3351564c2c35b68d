package io.github.qualmdp.bn;

import java.util.Arrays;

/**
 * The conditional probability table of one node given its parents. {@code parents} are node
 * indices of the network, in the order that defines the row index: the row of a parent
 * configuration is its mixed-radix number with the <em>last</em> parent varying fastest
 * ({@code row = ((p0 * c1 + p1) * c2 + p2) …}). {@code table[row * cardinality + value]} is
 * P(node = value | parents = row); each row sums to 1.
 */
public record Cpt(int node, int[] parents, int[] parentCardinalities, int cardinality, double[] table) {
    public Cpt {
        parents = parents.clone();
        parentCardinalities = parentCardinalities.clone();
        table = table.clone();
        if (parents.length != parentCardinalities.length) {
            throw new IllegalArgumentException("parents and parent cardinalities differ in length");
        }
        if (cardinality < 1) {
            throw new IllegalArgumentException("cardinality " + cardinality);
        }
        long rows = 1;
        for (int c : parentCardinalities) {
            if (c < 1) {
                throw new IllegalArgumentException("parent cardinality " + c);
            }
            rows *= c;
        }
        if (rows * cardinality != table.length) {
            throw new IllegalArgumentException("table has " + table.length + " entries, expected "
                    + rows * cardinality);
        }
    }

    /** Number of parent configurations (rows). */
    public int rows() {
        return table.length / cardinality;
    }

    /** P(node = value | the parent configuration {@code row}). */
    public double p(int row, int value) {
        return table[row * cardinality + value];
    }

    /** The row of the parent values found in {@code assignment}, indexed by node. */
    public int rowOf(int[] assignment) {
        int row = 0;
        for (int i = 0; i < parents.length; i++) {
            row = row * parentCardinalities[i] + assignment[parents[i]];
        }
        return row;
    }

    /** A copy of one row's distribution. */
    public double[] distribution(int row) {
        return Arrays.copyOfRange(table, row * cardinality, (row + 1) * cardinality);
    }

    /** The table itself (read-only view for speed: callers must not modify it). */
    public double[] tableView() {
        return table;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Cpt c && c.node == node && c.cardinality == cardinality
                && Arrays.equals(c.parents, parents) && Arrays.equals(c.parentCardinalities, parentCardinalities)
                && Arrays.equals(c.table, table);
    }

    @Override
    public int hashCode() {
        return 31 * (31 * node + Arrays.hashCode(parents)) + Arrays.hashCode(table);
    }

    @Override
    public String toString() {
        return "Cpt[node=" + node + ", parents=" + Arrays.toString(parents) + ", rows=" + rows() + "]";
    }
}
