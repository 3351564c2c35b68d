package io.github.qualmdp.qtree;

import io.github.qualmdp.data.DiscreteDataset;
import io.github.qualmdp.data.DiscreteVariable;
import io.github.qualmdp.data.StateVariable;

import java.util.ArrayList;
import java.util.List;

/**
 * Steps 4 to 6: a log in qualitative terms, in compact int columns: for each factor
 * ({@code Q, d1, …}) its value at t and at t+1, and the action of every row.
 *
 * <p>Views (all {@link DiscreteDataset}s sharing or copying these columns):
 * <ul>
 * <li>{@link #all()}: step 4's qualified data set, {@code Q_t, d_t…, action, Q_t1, d_t1…}
 *     (the exploration ARFF's layout; {@code action} is a nominal column);</li>
 * <li>{@link #temporal()}: step 5's temporal order {@code Q_t, d_t…, Q_t1, d_t1…} without action;</li>
 * <li>{@link #forAction(int)} / {@link #byAction()}: step 6, the temporal columns of one action's
 *     rows (2n columns, K2's input).</li>
 * </ul>
 */
public final class QualifiedDataset {
    private final List<DiscreteVariable> factors;
    private final String actionName;
    private final List<String> actions;
    private final int[][] t;
    private final int[] action;
    private final int[][] t1;

    QualifiedDataset(List<DiscreteVariable> factors, String actionName, List<String> actions, int[][] t,
                     int[] action, int[][] t1) {
        this.factors = List.copyOf(factors);
        this.actionName = actionName;
        this.actions = List.copyOf(actions);
        this.t = t;
        this.action = action;
        this.t1 = t1;
    }

    /** The factors (base names). */
    public List<DiscreteVariable> factors() {
        return factors;
    }

    /** The action names, in index order. */
    public List<String> actions() {
        return actions;
    }

    public int size() {
        return action.length;
    }

    /** Value of factor {@code f} at t in row {@code row}. */
    public int valueT(int f, int row) {
        return t[f][row];
    }

    /** Value of factor {@code f} at t+1 in row {@code row}. */
    public int valueT1(int f, int row) {
        return t1[f][row];
    }

    public int action(int row) {
        return action[row];
    }

    /** The temporal variables {@code Q_t, d_t…, Q_t1, d_t1…}. */
    public List<DiscreteVariable> temporalVariables() {
        List<DiscreteVariable> v = new ArrayList<>();
        factors.forEach(f -> v.add(f.renamed(f.name() + StateVariable.AT_T)));
        factors.forEach(f -> v.add(f.renamed(f.name() + StateVariable.AT_T1)));
        return v;
    }

    /** {@code Q_t, d_t…, action, Q_t1, d_t1…} over all rows (shares the columns). */
    public DiscreteDataset all() {
        List<DiscreteVariable> v = new ArrayList<>();
        List<int[]> c = new ArrayList<>();
        for (int f = 0; f < factors.size(); f++) {
            v.add(factors.get(f).renamed(factors.get(f).name() + StateVariable.AT_T));
            c.add(t[f]);
        }
        v.add(new DiscreteVariable(actionName, actions));
        c.add(action);
        for (int f = 0; f < factors.size(); f++) {
            v.add(factors.get(f).renamed(factors.get(f).name() + StateVariable.AT_T1));
            c.add(t1[f]);
        }
        return new DiscreteDataset(v, c.toArray(new int[0][]));
    }

    /** {@code Q_t, d_t…, Q_t1, d_t1…} over all rows (shares the columns). */
    public DiscreteDataset temporal() {
        int w = factors.size();
        int[][] c = new int[2 * w][];
        for (int f = 0; f < w; f++) {
            c[f] = t[f];
            c[w + f] = t1[f];
        }
        return new DiscreteDataset(temporalVariables(), c);
    }

    /** The temporal columns of the rows with action {@code a} (copied, in row order). */
    public DiscreteDataset forAction(int a) {
        if (a < 0 || a >= actions.size()) {
            throw new IllegalArgumentException("action " + a + " out of range [0, " + actions.size() + ")");
        }
        int n = 0;
        for (int x : action) {
            if (x == a) {
                n++;
            }
        }
        int w = factors.size();
        int[][] c = new int[2 * w][n];
        int k = 0;
        for (int r = 0; r < action.length; r++) {
            if (action[r] == a) {
                for (int f = 0; f < w; f++) {
                    c[f][k] = t[f][r];
                    c[w + f][k] = t1[f][r];
                }
                k++;
            }
        }
        return new DiscreteDataset(temporalVariables(), c);
    }

    /** {@link #forAction(int)} for every action, in action order. */
    public List<DiscreteDataset> byAction() {
        List<DiscreteDataset> out = new ArrayList<>();
        for (int a = 0; a < actions.size(); a++) {
            out.add(forAction(a));
        }
        return out;
    }
}
