package io.github.qualmdp.mdp;

/**
 * Told after each sweep of value iteration: the 1-based sweep number, its Bellman residual and
 * its wall time. For progress bars and benchmarks; it runs on the solving thread, so keep it cheap.
 */
@FunctionalInterface
public interface SweepListener {
    void afterSweep(int sweep, double residual, long sweepNanos);
}
