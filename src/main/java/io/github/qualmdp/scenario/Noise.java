package io.github.qualmdp.scenario;

/**
 * Actuator noise of a move (docs/architecture.md §2): {@code slip} is the probability of moving along a
 * perpendicular direction instead of the intended one (half each way), in {@code [0, 1]};
 * {@code sigma >= 0} is the standard deviation in metres of the Gaussian noise added to x and to y.
 * Defaults when the scenario file omits them: {@link #DEFAULT_SLIP}, {@link #DEFAULT_SIGMA}.
 */
public record Noise(double slip, double sigma) {
    /** Slip probability when the file gives none. */
    public static final double DEFAULT_SLIP = 0.1;
    /** Noise standard deviation (m) when the file gives none. */
    public static final double DEFAULT_SIGMA = 0.05;

    public Noise {
        if (!(slip >= 0 && slip <= 1)) {
            throw new IllegalArgumentException("slip = " + slip + " must be in [0, 1]");
        }
        if (!(sigma >= 0) || !Double.isFinite(sigma)) {
            throw new IllegalArgumentException("sigma = " + sigma + " must be a finite number >= 0");
        }
    }

    /** The defaults: slip 0.1, sigma 0.05. */
    public static Noise defaults() {
        return new Noise(DEFAULT_SLIP, DEFAULT_SIGMA);
    }
}
