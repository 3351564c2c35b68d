package io.github.qualmdp.mdp;

/**
 * The tie-break rule shared by all solvers: among the actions whose Q-value is within
 * {@code 1e-12 · max(1, |Q_best|)} of the best Q-value, the lowest action index wins.
 */
public final class Greedy {
    /** Relative tie tolerance. */
    static final double TIE = 1e-12;

    private Greedy() {
    }

    /** The tie tolerance around {@code best}. */
    static double tolerance(double best) {
        return TIE * Math.max(1.0, Math.abs(best));
    }

    /** The chosen action among {@code q[0 … actions-1]}. */
    public static int select(double[] q, int actions) {
        double best = Double.NEGATIVE_INFINITY;
        for (int a = 0; a < actions; a++) {
            if (q[a] > best) {
                best = q[a];
            }
        }
        double floor = best - tolerance(best);
        for (int a = 0; a < actions; a++) {
            if (q[a] >= floor) {
                return a;
            }
        }
        return 0;
    }
}
