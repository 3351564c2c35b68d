package io.github.qualmdp.mdp;

/**
 * How value iteration updates the value vector within one sweep: {@code JACOBI} computes every
 * state from the previous sweep's values (parallelisable; results independent of the thread
 * count), {@code GAUSS_SEIDEL} updates in place in increasing state order (single-threaded,
 * usually fewer sweeps).
 */
public enum Sweep {
    JACOBI,
    GAUSS_SEIDEL
}
