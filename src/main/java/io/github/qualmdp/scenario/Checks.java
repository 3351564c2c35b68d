package io.github.qualmdp.scenario;

/** Argument checks shared by the scenario records; messages start with the parameter name. */
final class Checks {
    private Checks() {
    }

    static void finite(String name, double v) {
        if (!Double.isFinite(v)) {
            throw new IllegalArgumentException(name + " = " + v + " must be a finite number");
        }
    }

    /** The largest reward magnitude, that of a log ({@code TransitionDataset.MAX_REWARD}). */
    static final double MAX_REWARD = 1e100;

    /** A finite reward of at most {@link #MAX_REWARD} in magnitude. */
    static void reward(String name, double v) {
        finite(name, v);
        if (!(Math.abs(v) <= MAX_REWARD)) {
            throw new IllegalArgumentException(name + " = " + v + " is beyond the largest reward magnitude, " + MAX_REWARD
                    + " (sums over a horizon and squares of returns must stay finite); rescale the rewards");
        }
    }

    /** Finite bounds with {@code xMin < xMax} and {@code yMin < yMax}: a box of positive area. */
    static void box(double xMin, double xMax, double yMin, double yMax) {
        finite("xMin", xMin);
        finite("xMax", xMax);
        finite("yMin", yMin);
        finite("yMax", yMax);
        if (!(xMin < xMax)) {
            throw new IllegalArgumentException("xMin = " + xMin + " must be < xMax = " + xMax);
        }
        if (!(yMin < yMax)) {
            throw new IllegalArgumentException("yMin = " + yMin + " must be < yMax = " + yMax);
        }
    }
}
