package io.github.qualmdp.mdp;

import java.util.Arrays;
import java.util.HashSet;
import java.util.List;
import java.util.Objects;

/**
 * An MDP over explicit (flat) states with sparse transitions in one stacked CSR matrix: row
 * {@code state · A + action} holds the successors of (state, action) in
 * {@code colIdx[rowPtr[row] … rowPtr[row+1]-1]} with probabilities in {@code prob[…]}, in
 * increasing successor order, every probability positive, each row summing to 1 within 1e-9.
 * {@code reward[state]} is R(s), the reward of the state being left.
 *
 * <p>Built from a {@link FactoredMdp} with {@link #fromFactored(FactoredMdp)} in
 * O(non-zeros), or row by row with {@link #builder(int, List)}. Both estimate the memory before
 * allocating and throw {@link ModelTooLargeException} when it would not fit. Immutable.
 */
public final class FlatMdp {
    /** Non-zeros per (state, action) assumed by {@link #builder(int, List)} when not told. */
    public static final int DEFAULT_SUCCESSORS_PER_ROW = 4;
    private static final long MAX_ARRAY = Integer.MAX_VALUE - 8;

    final int states;
    final int actionCount;
    final List<String> actions;
    final int[] rowPtr;
    final int[] colIdx;
    final double[] prob;
    final double[] reward;
    final boolean[] included; // null: all

    private FlatMdp(int states, List<String> actions, int[] rowPtr, int[] colIdx, double[] prob, double[] reward,
                    boolean[] included) {
        this.states = states;
        this.actions = actions;
        this.actionCount = actions.size();
        this.rowPtr = rowPtr;
        this.colIdx = colIdx;
        this.prob = prob;
        this.reward = reward;
        this.included = included;
    }

    /**
     * Estimated heap bytes of a flat MDP and the working set of solving it: the CSR
     * (4·(S·A+1) + 12·nnz), the rewards (8·S), two value vectors and a policy (20·S).
     */
    public static long estimateBytes(long states, int actions, long nonZeros) {
        return 4 * (states * actions + 1) + 12 * nonZeros + 8 * states + 20 * states + 64 * 4;
    }

    private static void requireFits(long states, int actions, long nonZeros) {
        long bytes = estimateBytes(states, actions, nonZeros);
        String what = "flat MDP of " + states + " states, " + actions + " actions, " + nonZeros + " non-zeros";
        if (states * actions + 1 > MAX_ARRAY || nonZeros > MAX_ARRAY) {
            throw new ModelTooLargeException(what + " (beyond Java's array length limit)", bytes);
        }
        ModelTooLargeException.requireFits(what, bytes);
    }

    /**
     * The flat form of {@code mdp}: each row is the product of the DBN's t+1 CPTs, enumerated
     * depth first with zero branches pruned (see {@link FactoredMdp}); rows of excluded states are
     * a self-loop of probability 1 with reward 0. Two passes over the non-zeros: one counts them
     * (for the exact memory check), one fills the arrays.
     */
    public static FlatMdp fromFactored(FactoredMdp mdp) {
        int s = mdp.stateCount();
        int a = mdp.actions().size();
        requireFits(s, a, (long) s * a); // every row has at least one entry
        SuccessorEnumerator e = new SuccessorEnumerator(mdp);
        long nnz = 0;
        for (int st = 0; st < s; st++) {
            if (!mdp.isIncluded(st)) {
                nnz += a;
                continue;
            }
            for (int ac = 0; ac < a; ac++) {
                nnz += e.enumerate(st, ac);
            }
        }
        requireFits(s, a, nnz);
        int[] rowPtr = new int[s * a + 1];
        int[] col = new int[(int) nnz];
        double[] p = new double[(int) nnz];
        double[] r = new double[s];
        boolean[] inc = mdp.isRestricted() ? new boolean[s] : null;
        int k = 0;
        int row = 0;
        for (int st = 0; st < s; st++) {
            boolean in = mdp.isIncluded(st);
            if (inc != null) {
                inc[st] = in;
            }
            r[st] = in ? mdp.reward(st) : 0.0;
            for (int ac = 0; ac < a; ac++) {
                if (!in) {
                    col[k] = st;
                    p[k] = 1.0;
                    k++;
                } else {
                    int m = e.enumerate(st, ac);
                    int[] ss = e.statesView();
                    double[] pp = e.probabilitiesView();
                    double sum = 0;
                    for (int j = 0; j < m; j++) {
                        col[k + j] = ss[j];
                        p[k + j] = pp[j];
                        sum += pp[j];
                    }
                    if (Math.abs(sum - 1) > 1e-9) {
                        throw new IllegalStateException("successors of state " + st + " under " + mdp.actions().get(ac)
                                + " sum to " + sum);
                    }
                    k += m;
                }
                rowPtr[++row] = k;
            }
        }
        return new FlatMdp(s, mdp.actions(), rowPtr, col, p, r, inc);
    }

    /** A builder of {@code states} states and these actions, assuming about 4 successors per row. */
    public static Builder builder(int states, List<String> actions) {
        return new Builder(states, actions, (long) states * actions.size() * DEFAULT_SUCCESSORS_PER_ROW);
    }

    /** A builder that reserves room for {@code expectedNonZeros} transitions (an estimate or exact count). */
    public static Builder builder(int states, List<String> actions, long expectedNonZeros) {
        return new Builder(states, actions, expectedNonZeros);
    }

    /** Number of states. */
    public int stateCount() {
        return states;
    }

    /** The action names (the action index of the solvers). */
    public List<String> actions() {
        return actions;
    }

    /** Number of actions. */
    public int actionCount() {
        return actionCount;
    }

    /** Number of stored transitions. */
    public long nonZeros() {
        return rowPtr[states * actionCount];
    }

    /** R(state). */
    public double reward(int state) {
        return reward[state];
    }

    /** A copy of the rewards. */
    public double[] rewards() {
        return reward.clone();
    }

    /** Whether {@code state} is part of the model (false only for states excluded from a factored model). */
    public boolean isIncluded(int state) {
        return included == null || included[state];
    }

    /** The successors of (state, action), increasing. */
    public int[] successors(int state, int action) {
        int row = row(state, action);
        return Arrays.copyOfRange(colIdx, rowPtr[row], rowPtr[row + 1]);
    }

    /** The probabilities of {@link #successors(int, int)}, in the same order. */
    public double[] probabilities(int state, int action) {
        int row = row(state, action);
        return Arrays.copyOfRange(prob, rowPtr[row], rowPtr[row + 1]);
    }

    /** P(successor | state, action), 0 if not stored. */
    public double probability(int state, int action, int successor) {
        int row = row(state, action);
        int k = Arrays.binarySearch(colIdx, rowPtr[row], rowPtr[row + 1], successor);
        return k >= 0 ? prob[k] : 0.0;
    }

    /** Bytes a Jacobi sweep must move at least: CSR arrays, rewards, reading and writing the values. */
    public long bytesPerSweep() {
        return 4L * (rowPtr.length) + 12L * nonZeros() + 8L * states * 3;
    }

    private int row(int state, int action) {
        Objects.checkIndex(state, states);
        Objects.checkIndex(action, actionCount);
        return state * actionCount + action;
    }

    @Override
    public String toString() {
        return "FlatMdp[states=" + states + ", actions=" + actions + ", nonZeros=" + nonZeros() + "]";
    }

    /**
     * Builds a flat MDP row by row: {@link #addRow} once per (state, action) in increasing
     * (state, action) order (state-major), every row present. A row may list a successor more
     * than once (the probabilities add up, e.g. two moves blocked by walls) and in any order; zero
     * probabilities are dropped; the row must sum to 1 within 1e-9. Rewards default to 0.
     */
    public static final class Builder {
        private final int states;
        private final List<String> actions;
        private final int a;
        private final int[] rowPtr;
        private final double[] reward;
        private int[] col;
        private double[] prob;
        private int nextRow;
        private int k;
        private boolean built;
        private int[] sortIdx = new int[8];
        private double[] sortP = new double[8];

        private Builder(int states, List<String> actions, long expectedNonZeros) {
            if (states < 1) {
                throw new IllegalArgumentException("states must be >= 1: " + states);
            }
            Objects.requireNonNull(actions, "actions");
            if (actions.isEmpty()) {
                throw new IllegalArgumentException("actions: at least one action is needed");
            }
            if (new HashSet<>(actions).size() != actions.size()) {
                throw new IllegalArgumentException("actions: duplicate names " + actions);
            }
            if (expectedNonZeros < 0) {
                throw new IllegalArgumentException("expectedNonZeros " + expectedNonZeros);
            }
            this.states = states;
            this.actions = List.copyOf(actions);
            this.a = actions.size();
            long rows = (long) states * a;
            long cap = Math.max(rows, expectedNonZeros);
            requireFits(states, a, cap);
            rowPtr = new int[(int) rows + 1];
            reward = new double[states];
            col = new int[(int) cap];
            prob = new double[(int) cap];
        }

        /** Sets R(state). */
        public Builder reward(int state, double r) {
            if (built) {
                throw new IllegalStateException("already built");
            }
            Objects.checkIndex(state, states);
            if (!Double.isFinite(r)) {
                throw new IllegalArgumentException("reward of state " + state + " is " + r);
            }
            reward[state] = r;
            return this;
        }

        /** Sets every reward. */
        public Builder rewards(double[] r) {
            if (r.length != states) {
                throw new IllegalArgumentException("rewards has " + r.length + " entries for " + states + " states");
            }
            for (int s = 0; s < states; s++) {
                reward(s, r[s]);
            }
            return this;
        }

        /** Adds the row of (state, action): the next one in (state, action) order. */
        public Builder addRow(int state, int action, int[] successors, double[] probabilities) {
            if (built) {
                throw new IllegalStateException("already built");
            }
            Objects.checkIndex(state, states);
            Objects.checkIndex(action, a);
            int row = state * a + action;
            if (row != nextRow) {
                throw new IllegalArgumentException("row (state " + state + ", action " + action + ") out of order: "
                        + "expected (state " + nextRow / a + ", action " + nextRow % a + ")");
            }
            if (successors.length != probabilities.length) {
                throw new IllegalArgumentException("state " + state + " action " + action + ": " + successors.length
                        + " successors but " + probabilities.length + " probabilities");
            }
            int m = successors.length;
            if (sortIdx.length < m) {
                sortIdx = new int[Math.max(m, 2 * sortIdx.length)];
                sortP = new double[sortIdx.length];
            }
            double sum = 0;
            int n = 0;
            for (int j = 0; j < m; j++) {
                int t = successors[j];
                double p = probabilities[j];
                if (t < 0 || t >= states) {
                    throw new IllegalArgumentException("state " + state + " action " + action + ": successor " + t
                            + " out of range [0, " + states + ")");
                }
                if (!(p >= 0) || p > 1 + 1e-9) {
                    throw new IllegalArgumentException("state " + state + " action " + action + ": probability " + p
                            + " of successor " + t);
                }
                sum += p;
                if (p == 0) {
                    continue;
                }
                // insertion into the sorted prefix, merging duplicates
                int pos = n;
                while (pos > 0 && sortIdx[pos - 1] > t) {
                    pos--;
                }
                if (pos > 0 && sortIdx[pos - 1] == t) {
                    sortP[pos - 1] += p;
                } else {
                    System.arraycopy(sortIdx, pos, sortIdx, pos + 1, n - pos);
                    System.arraycopy(sortP, pos, sortP, pos + 1, n - pos);
                    sortIdx[pos] = t;
                    sortP[pos] = p;
                    n++;
                }
            }
            if (Math.abs(sum - 1) > 1e-9) {
                throw new IllegalArgumentException("state " + state + " action " + action + ": probabilities sum to "
                        + sum + ", not 1");
            }
            if (k + n > col.length) {
                grow(k + n);
            }
            System.arraycopy(sortIdx, 0, col, k, n);
            System.arraycopy(sortP, 0, prob, k, n);
            k += n;
            rowPtr[++nextRow] = k;
            return this;
        }

        private void grow(long need) {
            long cap = Math.max(need, col.length + (col.length >> 1) + 16);
            cap = Math.min(cap, MAX_ARRAY);
            // old and new arrays coexist during the copy
            long bytes = estimateBytes(states, a, cap) + 12L * col.length;
            if (need > MAX_ARRAY) {
                throw new ModelTooLargeException("flat MDP beyond Java's array length limit", bytes);
            }
            ModelTooLargeException.requireFits("growing a flat MDP to " + cap + " non-zeros", 12L * cap);
            col = Arrays.copyOf(col, (int) cap);
            prob = Arrays.copyOf(prob, (int) cap);
        }

        /** The flat MDP; every (state, action) row must have been added. */
        public FlatMdp build() {
            if (built) {
                throw new IllegalStateException("already built");
            }
            if (nextRow != states * a) {
                throw new IllegalStateException("only " + nextRow + " of " + (long) states * a + " rows were added; next"
                        + " is (state " + nextRow / a + ", action " + nextRow % a + ")");
            }
            built = true;
            int[] c = col;
            double[] p = prob;
            if (c.length - k > (k >> 4)) {
                c = Arrays.copyOf(col, k);
                p = Arrays.copyOf(prob, k);
            }
            col = null;
            prob = null;
            return new FlatMdp(states, actions, rowPtr, c, p, reward, null);
        }
    }
}
