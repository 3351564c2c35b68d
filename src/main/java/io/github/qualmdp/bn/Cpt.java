package io.github.qualmdp.bn;

import java.util.Arrays;

/**
 * The conditional probability table of one node given its parents; immutable. {@code parents} are
 * node indices of the network, in the order that defines the row index: the row of a parent
 * configuration is its mixed-radix number with the <em>last</em> parent varying fastest
 * ({@code row = ((p0 * c1 + p1) * c2 + p2) …}). {@link #p(int, int)} is
 * P(node = value | parents = row); each row sums to 1.
 *
 * <p>Rows are stored sparsely: a row keeps its entries other than {@code +0.0}, in ascending value
 * order ({@link #start(int)} … {@link #end(int)}, read with {@link #value(int)} and
 * {@link #probability(int)}); every other entry is {@code +0.0}. The table equals, bit for bit, the
 * dense table it was made from ({@code -0.0} and NaN are kept as entries), so {@link #equals} and
 * {@link #hashCode} are those of the dense table. A row of a grid's {@code Q_t1} given {@code Q_t}
 * has a few successors among thousands of values.
 */
public final class Cpt {
    private final int node;
    private final int[] parents;
    private final int[] parentCardinalities;
    private final int cardinality;
    private final int rows;
    /** Row r's entries are {@code values/probabilities[rowStart[r] … rowStart[r + 1])}. */
    private final int[] rowStart;
    private final int[] values;
    private final double[] probabilities;

    /**
     * The CPT of the dense {@code table}: {@code table[row * cardinality + value]} is
     * P(node = value | parents = row). The table is not kept.
     */
    public Cpt(int node, int[] parents, int[] parentCardinalities, int cardinality, double[] table) {
        this(builder(node, parents, parentCardinalities, cardinality).addRows(table));
    }

    private Cpt(Builder b) {
        if (b.row != b.rows) {
            throw new IllegalArgumentException("table has " + b.row + " rows, expected " + b.rows);
        }
        node = b.node;
        parents = b.parents;
        parentCardinalities = b.parentCardinalities;
        cardinality = b.cardinality;
        rows = b.rows;
        rowStart = b.rowStart;
        values = Arrays.copyOf(b.values, b.size);
        probabilities = Arrays.copyOf(b.probabilities, b.size);
    }

    /**
     * An empty CPT of {@code node} given {@code parents} to fill row by row, in row order.
     * {@code cardinality} is the node's number of values, {@code parentCardinalities} the parents'.
     */
    public static Builder builder(int node, int[] parents, int[] parentCardinalities, int cardinality) {
        return new Builder(node, parents, parentCardinalities, cardinality);
    }

    /** The node this table is for. */
    public int node() {
        return node;
    }

    /** The parents, in the order that numbers the rows (a copy). */
    public int[] parents() {
        return parents.clone();
    }

    /** The parents' cardinalities, aligned with {@link #parents()} (a copy). */
    public int[] parentCardinalities() {
        return parentCardinalities.clone();
    }

    /** Number of values of the node. */
    public int cardinality() {
        return cardinality;
    }

    /** Number of parent configurations (rows). */
    public int rows() {
        return rows;
    }

    /** P(node = value | the parent configuration {@code row}). */
    public double p(int row, int value) {
        if (value < 0 || value >= cardinality) {
            throw new IndexOutOfBoundsException("value " + value + " of " + cardinality);
        }
        int at = Arrays.binarySearch(values, start(row), end(row), value);
        return at >= 0 ? probabilities[at] : 0.0;
    }

    /** The row of the parent values found in {@code assignment}, indexed by node. */
    public int rowOf(int[] assignment) {
        int row = 0;
        for (int i = 0; i < parents.length; i++) {
            row = row * parentCardinalities[i] + assignment[parents[i]];
        }
        return row;
    }

    /** A copy of one row's distribution, one probability per value. */
    public double[] distribution(int row) {
        double[] d = new double[cardinality];
        for (int i = start(row), end = end(row); i < end; i++) {
            d[values[i]] = probabilities[i];
        }
        return d;
    }

    /** The index of the first stored entry of {@code row}. */
    public int start(int row) {
        return rowStart[row];
    }

    /** One past the index of the last stored entry of {@code row}. */
    public int end(int row) {
        return rowStart[row + 1];
    }

    /** The value of stored entry {@code i}. */
    public int value(int i) {
        return values[i];
    }

    /** The probability of stored entry {@code i}. */
    public double probability(int i) {
        return probabilities[i];
    }

    /** Number of stored entries (those other than {@code +0.0}). */
    public int entries() {
        return values.length;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Cpt c && c.node == node && c.cardinality == cardinality
                && Arrays.equals(c.parents, parents) && Arrays.equals(c.parentCardinalities, parentCardinalities)
                && Arrays.equals(c.rowStart, rowStart) && Arrays.equals(c.values, values)
                && Arrays.equals(c.probabilities, probabilities);
    }

    /** The hash of the dense table's record form: {@code 31 (31 node + hash(parents)) + hash(table)}. */
    @Override
    public int hashCode() {
        // Arrays.hashCode of the dense table: h = 31 h + hash(entry), and a +0.0 entry hashes to 0
        int h = 1;
        int last = -1; // dense index of the last entry folded in
        for (int r = 0; r < rows; r++) {
            for (int i = start(r); i < end(r); i++) {
                int at = r * cardinality + values[i];
                h = h * pow31(at - last - 1) * 31 + Double.hashCode(probabilities[i]);
                last = at;
            }
        }
        h *= pow31(rows * cardinality - last - 1);
        return 31 * (31 * node + Arrays.hashCode(parents)) + h;
    }

    private static int pow31(int e) {
        int result = 1;
        int base = 31;
        for (int k = e; k > 0; k >>= 1) {
            if ((k & 1) != 0) {
                result *= base;
            }
            base *= base;
        }
        return result;
    }

    @Override
    public String toString() {
        return "Cpt[node=" + node + ", parents=" + Arrays.toString(parents) + ", rows=" + rows + "]";
    }

    /**
     * Fills a {@link Cpt} row by row (row 0 first) from dense rows, keeping their entries other
     * than {@code +0.0}; {@link #build()} once every row is in. Not thread-safe.
     */
    public static final class Builder {
        private final int node;
        private final int[] parents;
        private final int[] parentCardinalities;
        private final int cardinality;
        private final int rows;
        private final int[] rowStart;
        private int[] values = new int[16];
        private double[] probabilities = new double[16];
        private int size;
        private int row;

        private Builder(int node, int[] parents, int[] parentCardinalities, int cardinality) {
            this.node = node;
            this.parents = parents.clone();
            this.parentCardinalities = parentCardinalities.clone();
            this.cardinality = cardinality;
            if (parents.length != parentCardinalities.length) {
                throw new IllegalArgumentException("parents and parent cardinalities differ in length");
            }
            if (cardinality < 1) {
                throw new IllegalArgumentException("cardinality " + cardinality);
            }
            long q = 1;
            for (int c : parentCardinalities) {
                if (c < 1) {
                    throw new IllegalArgumentException("parent cardinality " + c);
                }
                q *= c;
            }
            if (q * cardinality > Integer.MAX_VALUE - 8) {
                throw new IllegalArgumentException("a table of " + q + " rows of " + cardinality + " values");
            }
            this.rows = (int) q;
            this.rowStart = new int[rows + 1];
        }

        /** Appends the next row: {@code distribution[value]} for every value. */
        public Builder addRow(double[] distribution) {
            if (distribution.length != cardinality) {
                throw new IllegalArgumentException("row of " + distribution.length + " values, expected "
                        + cardinality);
            }
            return addFrom(distribution, 0);
        }

        /** Appends row {@code r} of {@code other}, which has this builder's cardinality. */
        public Builder addRow(Cpt other, int r) {
            if (other.cardinality != cardinality) {
                throw new IllegalArgumentException("row of " + other.cardinality + " values, expected "
                        + cardinality);
            }
            checkRoom();
            for (int i = other.start(r); i < other.end(r); i++) {
                append(other.values[i], other.probabilities[i]);
            }
            rowStart[++row] = size;
            return this;
        }

        /** Appends every row of the dense {@code table} ({@code table[r * cardinality + value]}). */
        Builder addRows(double[] table) {
            if ((long) (rows - row) * cardinality != table.length) {
                throw new IllegalArgumentException("table has " + table.length + " entries, expected "
                        + (long) (rows - row) * cardinality);
            }
            for (int at = 0; at < table.length; at += cardinality) {
                addFrom(table, at);
            }
            return this;
        }

        private Builder addFrom(double[] table, int at) {
            checkRoom();
            for (int k = 0; k < cardinality; k++) {
                double p = table[at + k];
                if (Double.doubleToRawLongBits(p) != 0L) {
                    append(k, p);
                }
            }
            rowStart[++row] = size;
            return this;
        }

        private void checkRoom() {
            if (row == rows) {
                throw new IllegalStateException("all " + rows + " rows are in");
            }
        }

        private void append(int value, double p) {
            if (size == values.length) {
                values = Arrays.copyOf(values, 2 * size);
                probabilities = Arrays.copyOf(probabilities, 2 * size);
            }
            values[size] = value;
            probabilities[size] = p;
            size++;
        }

        /** The table; every row must be in. */
        public Cpt build() {
            return new Cpt(this);
        }
    }
}
