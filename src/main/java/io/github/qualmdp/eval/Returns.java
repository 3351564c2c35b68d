package io.github.qualmdp.eval;

/**
 * Discounted returns of one controller over a set of evaluation episodes: their mean
 * {@code J}, standard error and count.
 */
public record Returns(double mean, double standardError, int episodes) {
    public Returns {
        if (episodes < 1) {
            throw new IllegalArgumentException("episodes " + episodes);
        }
    }

    /** The mean and standard error of {@code returns}. */
    public static Returns of(double[] returns) {
        int n = returns.length;
        double sum = 0;
        for (double r : returns) {
            sum += r;
        }
        double mean = sum / n;
        double ss = 0;
        for (double r : returns) {
            ss += (r - mean) * (r - mean);
        }
        double se = n > 1 ? Math.sqrt(ss / (n - 1) / n) : 0;
        return new Returns(mean, se, n);
    }

    /**
     * Normalized score {@code (J - J_random) / (J_oracle - J_random)}: 1 is the oracle, 0 a random
     * walk; NaN when the oracle is no better than random.
     */
    public static double normalizedScore(double j, double jRandom, double jOracle) {
        double span = jOracle - jRandom;
        return span > 0 ? (j - jRandom) / span : Double.NaN;
    }
}
