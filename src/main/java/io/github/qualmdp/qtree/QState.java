package io.github.qualmdp.qtree;

import java.util.Objects;

/**
 * A qualitative state: one leaf of a Q-tree, a box of similar reward (paper §4.1). Every leaf is
 * its own q-state, even where two leaves share a reward, so q-states are connected regions.
 *
 * @param id     index in the Q-tree's tree order (depth first, {@code le} before {@code gt}), from 0
 * @param name   {@code q<id>}
 * @param box    the region, clipped to the domain (semantics in {@link Box})
 * @param reward mean reward observed in the region; NaN when no sample fell in it
 * @param count  number of samples (at t) that fell in the region
 */
public record QState(int id, String name, Box box, double reward, int count) {
    public QState {
        if (id < 0) {
            throw new IllegalArgumentException("q-state id must be >= 0, got " + id);
        }
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(box, "box");
        if (count < 0) {
            throw new IllegalArgumentException("q-state count must be >= 0, got " + count);
        }
        if (Double.isInfinite(reward)) {
            throw new IllegalArgumentException("q-state reward must be finite or NaN, got " + reward);
        }
    }

    /** The canonical name of q-state {@code id}. */
    public static String nameOf(int id) {
        return "q" + id;
    }
}
