package io.github.qualmdp.sim;

import io.github.qualmdp.data.TransitionDataset;

import java.util.SplittableRandom;
import java.util.function.LongConsumer;

/**
 * Random exploration of a {@link DynamicSystem} (docs/architecture.md §2): episodes of {@code episodeLength}
 * steps (cut short by a terminal state), each from the system's start distribution, actions
 * uniform at random, until exactly {@code transitions} rows. One {@link SplittableRandom} is made
 * from the seed and split, in a fixed order, into the streams for starts, actions and moves, so the
 * same system and seed give the same rows. A row holds the observation at t (for the robot world
 * x, y and, with bound sensors, boundX, boundY), the action, the observation at t+1 and the reward
 * of the step.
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
        return explore(new RobotSystem(w), transitions, episodeLength, seed, progress);
    }

    /**
     * Explores {@code system}: episodes of {@code episodeLength} steps (or until a terminal state)
     * from {@link DynamicSystem#start}, actions uniform at random, until exactly {@code transitions}
     * rows; a row holds the observation at t, the action, the observation at t+1 and the reward of
     * the step. The starts, the actions and the steps draw from three streams split off the seed in
     * that order, so the robot world explored through its {@link RobotSystem} gives the rows it
     * always gave. {@code progress} (may be null) receives the rows done from time to time and at
     * the end.
     */
    public static TransitionDataset explore(DynamicSystem system, int transitions, int episodeLength, long seed,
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
        int k = system.schema().size();
        int nActions = system.schema().actions().size();
        TransitionDataset.Builder b = new TransitionDataset.Builder(system.schema(), transitions);
        double[] state = new double[system.dimensions()];
        double[] next = new double[system.dimensions()];
        double[] t = new double[k];
        double[] t1 = new double[k];
        int step = episodeLength;
        for (int row = 0; row < transitions; row++) {
            if (step == episodeLength) {
                system.start(starts, state);
                step = 0;
            }
            int a = actions.nextInt(nActions);
            double r = system.step(state, a, moves, next);
            system.observe(state, t);
            system.observe(next, t1);
            boolean end = system.terminal(next);
            b.add(t, a, t1, r, end);
            double[] swap = state;
            state = next;
            next = swap;
            step = end ? episodeLength : step + 1;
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
