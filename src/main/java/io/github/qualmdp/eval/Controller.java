package io.github.qualmdp.eval;

/**
 * Something that picks an action for a continuous state of the world: a learned policy acting
 * through its Q-tree (or grid) and the sensors, the oracle, or a random walk. {@code state} holds
 * one value per state variable in the world's schema order ({@code x, y, boundX, boundY}; a
 * nominal value as its index); the result is an action index of the world.
 */
@FunctionalInterface
public interface Controller {
    /** The action to take in {@code state}. */
    int act(double[] state);
}
