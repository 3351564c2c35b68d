package io.github.qualmdp.data;

import java.util.Arrays;
import java.util.Objects;

/**
 * An immutable transition log in columns: for each state variable its values at t and at t+1
 * (a nominal value as its index, as a double), the action index and the reward of every row, and
 * for an episodic task whether the state at t+1 ended the episode (a terminal state: absorbing,
 * no reward after it; no row is terminal in a log without the column).
 * Build one with {@link Builder}. The column accessors return the internal arrays for speed:
 * callers must not modify them.
 */
public final class TransitionDataset {
    /**
     * The largest reward magnitude of a log: the solvers sum rewards over a horizon and the
     * evaluation squares returns, and rewards of ±1e308 overflow to infinity there (a scenario's
     * rewards have the same bound).
     */
    public static final double MAX_REWARD = 1e100;

    private final TransitionSchema schema;
    private final double[][] atT;
    private final double[][] atT1;
    private final int[] action;
    private final double[] reward;
    /** Per row, whether its state at t+1 is terminal; null when no row is. */
    private final boolean[] terminal;

    private TransitionDataset(TransitionSchema schema, double[][] atT, double[][] atT1, int[] action,
                              double[] reward) {
        this(schema, atT, atT1, action, reward, null);
    }

    private TransitionDataset(TransitionSchema schema, double[][] atT, double[][] atT1, int[] action,
                              double[] reward, boolean[] terminal) {
        this.schema = schema;
        this.atT = atT;
        this.atT1 = atT1;
        this.action = action;
        this.reward = reward;
        this.terminal = terminal;
    }

    /** Whether the state at t+1 of row {@code row} is terminal (it ended its episode). */
    public boolean terminal(int row) {
        return terminal != null && terminal[row];
    }

    /** Whether some row's state at t+1 is terminal. */
    public boolean hasTerminals() {
        return terminal != null;
    }

    /**
     * A data set over the given columns, which it keeps (not copied): one column per variable at t
     * and at t+1, the action indices and the rewards, all of one length.
     */
    static TransitionDataset ofColumns(TransitionSchema schema, double[][] atT, double[][] atT1, int[] action,
                                       double[] reward) {
        int k = schema.size();
        if (atT.length != k || atT1.length != k) {
            throw new IllegalArgumentException(atT.length + "/" + atT1.length + " columns, schema has " + k);
        }
        int n = reward.length;
        for (int v = 0; v < k; v++) {
            if (atT[v].length != n || atT1[v].length != n) {
                throw new IllegalArgumentException("variable " + schema.variable(v).name() + " has "
                        + atT[v].length + "/" + atT1[v].length + " rows, expected " + n);
            }
        }
        if (action.length != n) {
            throw new IllegalArgumentException(action.length + " actions for " + n + " rows");
        }
        int na = schema.actions().size();
        for (int a : action) {
            if (a < 0 || a >= na) {
                throw new IllegalArgumentException("action index " + a + " out of range");
            }
        }
        return new TransitionDataset(schema, atT, atT1, action, reward);
    }

    public TransitionSchema schema() {
        return schema;
    }

    /** This log with row r's state at t+1 terminal where {@code flags[r]} is not 0 (none: no row is). */
    TransitionDataset withTerminals(double[] flags) {
        if (flags.length != size()) {
            throw new IllegalArgumentException(flags.length + " terminal flags for " + size() + " rows");
        }
        boolean[] end = new boolean[flags.length];
        boolean any = false;
        for (int r = 0; r < end.length; r++) {
            end[r] = flags[r] != 0;
            any |= end[r];
        }
        return new TransitionDataset(schema, atT, atT1, action, reward, any ? end : null);
    }

    /**
     * This log with schema {@code s} and the state columns {@code t} / {@code t1} (kept, not copied),
     * the actions, rewards and terminal flags shared: what declaring a variable's range makes of it.
     */
    TransitionDataset withStates(TransitionSchema s, double[][] t, double[][] t1) {
        if (s.size() != schema.size() || t.length != s.size() || t1.length != s.size()
                || !s.actions().equals(schema.actions())) {
            throw new IllegalArgumentException("schema " + s + " does not fit the log's " + schema);
        }
        return new TransitionDataset(s, t, t1, action, reward, terminal);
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
        boolean[] end = terminal == null ? null : Arrays.copyOf(terminal, n);
        if (end != null) {
            boolean any = false;
            for (boolean e : end) {
                any |= e;
            }
            end = any ? end : null;
        }
        return new TransitionDataset(schema, t, t1, Arrays.copyOf(action, n), Arrays.copyOf(reward, n), end);
    }

    /** Collects rows one by one, growing as needed; {@link #build()} freezes them. */
    public static final class Builder {
        private final TransitionSchema schema;
        private double[][] atT;
        private double[][] atT1;
        private int[] action;
        private double[] reward;
        /** Null until a terminal row is added. */
        private boolean[] terminal;
        private int n;
        /** The arrays belong to a built data set: copy them before the next row. */
        private boolean shared;

        public Builder(TransitionSchema schema, int expectedRows) {
            this.schema = Objects.requireNonNull(schema, "schema");
            int cap = Math.max(16, expectedRows);
            int k = schema.size();
            atT = new double[k][cap];
            atT1 = new double[k][cap];
            action = new int[cap];
            reward = new double[cap];
        }

        /** Appends a row whose state at t+1 is terminal when {@code end} (see {@link #add(double[], int, double[], double)}). */
        public Builder add(double[] t, int actionIndex, double[] t1, double rewardValue, boolean end) {
            add(t, actionIndex, t1, rewardValue);
            if (end) {
                if (terminal == null) {
                    terminal = new boolean[reward.length];
                }
                terminal[n - 1] = true;
            }
            return this;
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
            if (shared) {
                atT = copy(atT, reward.length);
                atT1 = copy(atT1, reward.length);
                action = action.clone();
                reward = reward.clone();
                terminal = terminal == null ? null : terminal.clone();
                shared = false;
            }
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
            terminal = terminal == null ? null : Arrays.copyOf(terminal, cap);
        }

        /**
         * The rows so far, trimmed, as an immutable data set. When the builder is exactly full (the
         * expected rows were given) its arrays are handed over without a copy, and the builder starts
         * afresh on its next row.
         */
        public TransitionDataset build() {
            if (n == reward.length) {
                shared = true;
                return new TransitionDataset(schema, atT, atT1, action, reward, terminal);
            }
            return new TransitionDataset(schema, copy(atT, n), copy(atT1, n), Arrays.copyOf(action, n),
                    Arrays.copyOf(reward, n), terminal == null ? null : Arrays.copyOf(terminal, n));
        }

        private static double[][] copy(double[][] cols, int n) {
            double[][] c = new double[cols.length][];
            for (int v = 0; v < c.length; v++) {
                c[v] = Arrays.copyOf(cols[v], n);
            }
            return c;
        }
    }
}
