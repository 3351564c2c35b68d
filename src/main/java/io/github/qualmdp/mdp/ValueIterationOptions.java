package io.github.qualmdp.mdp;

import java.util.Objects;

/**
 * Settings of value iteration (and of policy iteration, which uses {@code gamma},
 * {@code maxIterations} and {@code epsilon} for its final residual).
 *
 * <p>{@code gamma} is the discount, in (0, 1). The solver stops when the Bellman residual (sup norm
 * of V<sub>k+1</sub> − V<sub>k</sub>) falls below {@link #stopThreshold()} =
 * ε(1−γ)/(2γ), which makes the greedy policy ε-optimal, or after {@code maxIterations} sweeps.
 * {@code threads} bounds the worker count of Jacobi sweeps over a flat MDP (Gauss–Seidel and the
 * factored solver run on the calling thread).
 */
public record ValueIterationOptions(double gamma, double epsilon, int maxIterations, Sweep sweep, int threads) {
    /** Default discount: {@link Discount#DEFAULT}. */
    public static final double DEFAULT_GAMMA = Discount.DEFAULT;
    /** Default ε of the ε-optimal policy. */
    public static final double DEFAULT_EPSILON = 1e-6;
    /** Default sweep cap. */
    public static final int DEFAULT_MAX_ITERATIONS = 1_000_000;

    public ValueIterationOptions {
        Discount.check("discount", gamma);
        if (!(epsilon > 0) || Double.isInfinite(epsilon)) {
            throw new IllegalArgumentException("epsilon must be positive and finite: " + epsilon);
        }
        if (maxIterations < 1) {
            throw new IllegalArgumentException("maxIterations must be >= 1: " + maxIterations);
        }
        Objects.requireNonNull(sweep, "sweep");
        if (threads < 1) {
            throw new IllegalArgumentException("threads must be >= 1: " + threads);
        }
    }

    /** γ = 0.9, ε = 1e-6, 1,000,000 sweeps at most, Jacobi, one thread. */
    public static ValueIterationOptions defaults() {
        return new ValueIterationOptions(DEFAULT_GAMMA, DEFAULT_EPSILON, DEFAULT_MAX_ITERATIONS, Sweep.JACOBI, 1);
    }

    /** The defaults with discount {@code gamma}. */
    public static ValueIterationOptions withDiscount(double gamma) {
        return defaults().withGamma(gamma);
    }

    public ValueIterationOptions withGamma(double g) {
        return new ValueIterationOptions(g, epsilon, maxIterations, sweep, threads);
    }

    public ValueIterationOptions withEpsilon(double e) {
        return new ValueIterationOptions(gamma, e, maxIterations, sweep, threads);
    }

    public ValueIterationOptions withMaxIterations(int n) {
        return new ValueIterationOptions(gamma, epsilon, n, sweep, threads);
    }

    public ValueIterationOptions withSweep(Sweep s) {
        return new ValueIterationOptions(gamma, epsilon, maxIterations, s, threads);
    }

    public ValueIterationOptions withThreads(int t) {
        return new ValueIterationOptions(gamma, epsilon, maxIterations, sweep, t);
    }

    /** ε(1−γ)/(2γ): the residual below which the solver stops. */
    public double stopThreshold() {
        return epsilon * (1 - gamma) / (2 * gamma);
    }
}
