package io.github.qualmdp.refine;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.QTree;

import java.util.Arrays;

/**
 * The exploration data in the columns refinement needs: the Q-tree variables at t and t+1, the
 * actions and rewards, which moves were blocked (the position did not change) and which of those
 * away from the domain's edge (an obstacle), and estimates from the data of the step, the move
 * noise and each action's direction. Immutable once built; the estimates are computed on first use.
 */
final class Samples {
    final double[][] t;
    final double[][] t1;
    /** Per reward variable, its declared range when periodic, else null. */
    final io.github.qualmdp.data.VariableRange[] periodic;
    final int[] action;
    final double[] reward;
    final boolean[] blocked;
    /** Blocked away from the domain's edge (where a clipped move stays put): an obstacle. */
    final boolean[] walled;
    final int actionCount;
    final int schemaSize;
    private final TransitionDataset data;

    Samples(TransitionDataset data, QTree qt) {
        this.data = data;
        TransitionSchema schema = data.schema();
        int[] idx = qt.schemaIndex(schema);
        t = new double[idx.length][];
        t1 = new double[idx.length][];
        periodic = new io.github.qualmdp.data.VariableRange[idx.length];
        for (int v = 0; v < idx.length; v++) {
            t[v] = data.columnT(idx[v]);
            t1[v] = data.columnT1(idx[v]);
            io.github.qualmdp.data.StateVariable sv = schema.variable(idx[v]);
            periodic[v] = sv.periodic() ? sv.range() : null;
        }
        action = data.actions();
        reward = data.rewards();
        actionCount = schema.actions().size();
        schemaSize = schema.size();
        int n = data.size();
        blocked = new boolean[n];
        walled = new boolean[n];
        Box dom = qt.domain();
        for (int r = 0; r < n; r++) {
            boolean same = true;
            for (int v = 0; v < t.length && same; v++) {
                same = t[v][r] == t1[v][r];
            }
            blocked[r] = same;
            boolean edge = false;
            for (int v = 0; v < t.length; v++) {
                edge |= t[v][r] <= dom.lo(v) || t[v][r] >= dom.hi(v);
            }
            walled[r] = same && !edge;
        }
    }

    /** The displacement of row {@code r} along reward variable {@code v}: the short way round a periodic one. */
    double disp(int v, int r) {
        return periodic[v] == null ? t1[v][r] - t[v][r] : periodic[v].displacement(t[v][r], t1[v][r]);
    }

    private double step = Double.NaN;
    private int[][] directions;

    /**
     * {@code [variable][action]}: +1 or −1 when the action's moves that changed the position go
     * that way along the variable on average by more than half a step, else 0.
     */
    int[][] directions() {
        if (directions == null) {
            double[][] sum = new double[t.length][actionCount];
            int[] cnt = new int[actionCount];
            for (int r = 0; r < blocked.length; r++) {
                if (!blocked[r]) {
                    cnt[action[r]]++;
                    for (int v = 0; v < t.length; v++) {
                        sum[v][action[r]] += disp(v, r);
                    }
                }
            }
            int[][] d = new int[t.length][actionCount];
            for (int v = 0; v < t.length; v++) {
                for (int a = 0; a < actionCount; a++) {
                    double m = cnt[a] == 0 ? 0 : sum[v][a] / cnt[a];
                    d[v][a] = m > step() / 2 ? 1 : m < -step() / 2 ? -1 : 0;
                }
            }
            directions = d;
        }
        return directions;
    }

    private double noise = Double.NaN;

    /**
     * The move noise (a standard deviation, m) estimated from the data: of the moves that
     * changed the position, the displacement across the largest one (the smaller coordinate
     * change), kept when under half a step (not a slip), median absolute value x 1.4826; 0 with
     * one variable or no such move.
     */
    double noise() {
        if (Double.isNaN(noise)) {
            int n = blocked.length;
            double[] d = new double[n];
            int k = 0;
            for (int r = 0; r < n && t.length > 1; r++) {
                if (blocked[r]) {
                    continue;
                }
                double big = 0;
                double small = Double.POSITIVE_INFINITY;
                for (int v = 0; v < t.length; v++) {
                    double m = Math.abs(disp(v, r));
                    if (m > big) {
                        small = Math.min(small, big == 0 ? Double.POSITIVE_INFINITY : big);
                        big = m;
                    } else {
                        small = Math.min(small, m);
                    }
                }
                if (small < step() / 2) {
                    d[k++] = small;
                }
            }
            if (k == 0) {
                noise = 0;
            } else {
                double[] s = Arrays.copyOf(d, k);
                Arrays.sort(s);
                noise = 1.4826 * s[k / 2];
            }
        }
        return noise;
    }

    /** The median move length (largest coordinate change) of the rows that moved; 1 if none. */
    double step() {
        if (Double.isNaN(step)) {
            step = medianMove();
        }
        return step;
    }

    private double medianMove() {
        int n = blocked.length;
        double[] d = new double[n];
        int k = 0;
        for (int r = 0; r < n; r++) {
            if (!blocked[r]) {
                double m = 0;
                for (int v = 0; v < t.length; v++) {
                    m = Math.max(m, Math.abs(disp(v, r)));
                }
                d[k++] = m;
            }
        }
        if (k == 0) {
            return 1;
        }
        double[] s = Arrays.copyOf(d, k);
        Arrays.sort(s);
        return s[k / 2] > 0 ? s[k / 2] : 1;
    }

    /** The q-state of every row's state at t in {@code qt}. */
    int[] statesAtT(QTree qt) {
        int n = action.length;
        int[] out = new int[n];
        double[] p = new double[t.length];
        for (int r = 0; r < n; r++) {
            for (int v = 0; v < p.length; v++) {
                p[v] = t[v][r];
            }
            out[r] = qt.lookup(p);
        }
        return out;
    }

    /** Row {@code r}'s state at t in schema order. */
    void stateT(int r, double[] out) {
        for (int v = 0; v < out.length; v++) {
            out[v] = data.valueT(v, r);
        }
    }

    /** Row {@code r}'s state at t+1 in schema order. */
    void stateT1(int r, double[] out) {
        for (int v = 0; v < out.length; v++) {
            out[v] = data.valueT1(v, r);
        }
    }
}
