package io.github.qualmdp.refine;

import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.QTree;

/**
 * What a {@link SplitCriterion} sees in one round of a refinement: the current Q-tree, the model
 * learned and solved on it ({@code null} in the rounds before the first solution), the samples, the
 * q-state of every sample at t, and the two constraints every split must keep: at least
 * {@code minSamples} samples and {@code minSide} metres of width on each side.
 */
record Round(QTree qtree, LearnedModel model, Samples samples, int[] stateOfRow, int[][] rowsOfState,
             int minSamples, double minSide) {
    /** A round on {@code qtree}: every sample's q-state and the samples of every q-state. */
    static Round of(QTree qtree, LearnedModel model, Samples samples, int minSamples, double minSide) {
        int[] state = samples.statesAtT(qtree);
        int q = qtree.size();
        int[] cnt = new int[q];
        for (int s : state) {
            cnt[s]++;
        }
        int[][] rows = new int[q][];
        for (int s = 0; s < q; s++) {
            rows[s] = new int[cnt[s]];
        }
        int[] fill = new int[q];
        for (int r = 0; r < state.length; r++) {
            rows[state[r]][fill[state[r]]++] = r;
        }
        return new Round(qtree, model, samples, state, rows, minSamples, minSide);
    }

    /** The samples whose state at t lies in q-state {@code id}. */
    int[] rows(int id) {
        return rowsOfState[id];
    }

    /** The box of q-state {@code id}. */
    Box box(int id) {
        return qtree.state(id).box();
    }

    /**
     * Whether splitting q-state {@code id} at {@code t} on variable {@code v} leaves {@code minSide}
     * of width (only when {@code withSide}) and {@code minSamples} samples on each side.
     */
    boolean admissible(int id, int v, double t, boolean withSide) {
        return Thresholds.admissible(v, t, box(id), rows(id), samples, minSamples, withSide ? minSide : 0);
    }
}
