package io.github.qualmdp.sim;

import io.github.qualmdp.data.TransitionDataset;

import java.util.SplittableRandom;
import java.util.function.LongConsumer;

/**
 * Random exploration of a {@link World} (DESIGN.md §2): episodes of {@code episodeLength} steps,
 * each from a start drawn uniformly over the free area, actions uniform at random, until exactly
 * {@code transitions} rows. One {@link SplittableRandom} is made from the seed and split, in a
 * fixed order, into the streams for starts, actions and moves, so the same world and seed give
 * the same rows. A row holds the state at t (x, y and, with bound sensors, boundX, boundY), the
 * action, the state at t+1 and the reward of the position at t.
 */
public final class Explorer {
    /** Rows between two progress reports. */
    static final int PROGRESS_EVERY = 1 << 16;

    private Explorer() {
    }

    /**
     * Explores; {@code progress} (may be null) receives the number of rows done from time to time
     * and at the end.
     */
    public static TransitionDataset explore(World w, int transitions, int episodeLength, long seed,
                                            LongConsumer progress) {
        if (transitions <= 0) {
            throw new IllegalArgumentException("transitions = " + transitions + " must be > 0");
        }
        if (episodeLength <= 0) {
            throw new IllegalArgumentException("episodeLength = " + episodeLength + " must be > 0");
        }
        SplittableRandom root = new SplittableRandom(seed);
        SplittableRandom starts = root.split();
        SplittableRandom actions = root.split();
        SplittableRandom moves = root.split();
        boolean bounds = w.hasBoundSensors();
        int k = w.schema().size();
        int nActions = World.ACTIONS.size();
        TransitionDataset.Builder b = new TransitionDataset.Builder(w.schema(), transitions);
        double[] pos = new double[2];
        double[] next = new double[2];
        double[] t = new double[k];
        double[] t1 = new double[k];
        int step = episodeLength;
        for (int row = 0; row < transitions; row++) {
            if (step == episodeLength) {
                w.randomFreePosition(starts, pos);
                step = 0;
            }
            int a = actions.nextInt(nActions);
            w.move(pos[0], pos[1], a, moves, next);
            t[0] = pos[0];
            t[1] = pos[1];
            t1[0] = next[0];
            t1[1] = next[1];
            if (bounds) {
                t[2] = w.boundX(pos[0]);
                t[3] = w.boundY(pos[1]);
                t1[2] = w.boundX(next[0]);
                t1[3] = w.boundY(next[1]);
            }
            b.add(t, a, t1, w.reward(pos[0], pos[1]));
            pos[0] = next[0];
            pos[1] = next[1];
            step++;
            if (progress != null && (row + 1) % PROGRESS_EVERY == 0) {
                progress.accept(row + 1);
            }
        }
        if (progress != null) {
            progress.accept(transitions);
        }
        return b.build();
    }

    /** Explores with the scenario's own exploration settings. */
    public static TransitionDataset explore(World w, LongConsumer progress) {
        var e = w.scenario().exploration();
        return explore(w, e.transitions(), e.episodeLength(), e.seed(), progress);
    }
}
