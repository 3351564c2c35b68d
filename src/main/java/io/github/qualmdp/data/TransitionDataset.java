package io.github.qualmdp.data;

import java.util.Arrays;
import java.util.Objects;

/**
 * An immutable transition log in columns: for each state variable its values at t and at t+1
 * (a nominal value as its index, as a double), the action index and the reward of every row.
 * Build one with {@link Builder}. The column accessors return the internal arrays for speed:
 * callers must not modify them.
 */
public final class TransitionDataset {
    private final TransitionSchema schema;
    private final double[][] atT;
    private final double[][] atT1;
    private final int[] action;
    private final double[] reward;

    private TransitionDataset(TransitionSchema schema, double[][] atT, double[][] atT1, int[] action,
                              double[] reward) {
        this.schema = schema;
        this.atT = atT;
        this.atT1 = atT1;
        this.action = action;
        this.reward = reward;
    }

    public TransitionSchema schema() {
        return schema;
    }

    /** Number of transitions. */
    public int size() {
        return reward.length;
    }

    /** Value of variable {@code var} at t in row {@code row}. */
    public double valueT(int var, int row) {
        return atT[var][row];
    }

    /** Value of variable {@code var} at t+1 in row {@code row}. */
    public double valueT1(int var, int row) {
        return atT1[var][row];
    }

    /** Action index of row {@code row}. */
    public int action(int row) {
        return action[row];
    }

    public double reward(int row) {
        return reward[row];
    }

    /** The column of variable {@code var} at t (read-only). */
    public double[] columnT(int var) {
        return atT[var];
    }

    /** The column of variable {@code var} at t+1 (read-only). */
    public double[] columnT1(int var) {
        return atT1[var];
    }

    /** The action column (read-only). */
    public int[] actions() {
        return action;
    }

    /** The reward column (read-only). */
    public double[] rewards() {
        return reward;
    }

    /** The first {@code n} rows. */
    public TransitionDataset head(int n) {
        if (n < 0 || n > size()) {
            throw new IllegalArgumentException("head(" + n + ") of " + size() + " rows");
        }
        double[][] t = new double[atT.length][];
        double[][] t1 = new double[atT1.length][];
        for (int v = 0; v < t.length; v++) {
            t[v] = Arrays.copyOf(atT[v], n);
            t1[v] = Arrays.copyOf(atT1[v], n);
        }
        return new TransitionDataset(schema, t, t1, Arrays.copyOf(action, n), Arrays.copyOf(reward, n));
    }

    /** Collects rows one by one, growing as needed; {@link #build()} freezes them. */
    public static final class Builder {
        private final TransitionSchema schema;
        private double[][] atT;
        private double[][] atT1;
        private int[] action;
        private double[] reward;
        private int n;

        public Builder(TransitionSchema schema, int expectedRows) {
            this.schema = Objects.requireNonNull(schema, "schema");
            int cap = Math.max(16, expectedRows);
            int k = schema.size();
            atT = new double[k][cap];
            atT1 = new double[k][cap];
            action = new int[cap];
            reward = new double[cap];
        }

        /** Appends a row; {@code t} and {@code t1} hold one value per state variable, in schema order. */
        public Builder add(double[] t, int actionIndex, double[] t1, double rewardValue) {
            int k = schema.size();
            if (t.length != k || t1.length != k) {
                throw new IllegalArgumentException("row has " + t.length + "/" + t1.length
                        + " state values, schema has " + k);
            }
            if (actionIndex < 0 || actionIndex >= schema.actions().size()) {
                throw new IllegalArgumentException("action index " + actionIndex + " out of range");
            }
            ensure(n + 1);
            for (int v = 0; v < k; v++) {
                atT[v][n] = t[v];
                atT1[v][n] = t1[v];
            }
            action[n] = actionIndex;
            reward[n] = rewardValue;
            n++;
            return this;
        }

        public int size() {
            return n;
        }

        private void ensure(int need) {
            if (need <= reward.length) {
                return;
            }
            int cap = Math.max(need, reward.length * 2);
            for (int v = 0; v < atT.length; v++) {
                atT[v] = Arrays.copyOf(atT[v], cap);
                atT1[v] = Arrays.copyOf(atT1[v], cap);
            }
            action = Arrays.copyOf(action, cap);
            reward = Arrays.copyOf(reward, cap);
        }

        /** The rows so far, trimmed, as an immutable data set. */
        public TransitionDataset build() {
            double[][] t = new double[atT.length][];
            double[][] t1 = new double[atT1.length][];
            for (int v = 0; v < t.length; v++) {
                t[v] = Arrays.copyOf(atT[v], n);
                t1[v] = Arrays.copyOf(atT1[v], n);
            }
            return new TransitionDataset(schema, t, t1, Arrays.copyOf(action, n), Arrays.copyOf(reward, n));
        }
    }
}
