package io.github.qualmdp.mdp;

/**
 * The discount factor γ of every MDP in qualmdp: its one default and its one range check, used by
 * the scenario file ({@code discount}), the solvers, the evaluation and every command's
 * {@code --discount}.
 */
public final class Discount {
    /** The discount when nothing gives one (a scenario without {@code discount}, a log). */
    public static final double DEFAULT = 0.9;

    private Discount() {
    }

    /**
     * Returns {@code gamma} when it lies in the open interval (0, 1).
     *
     * @param what the name the message starts with ({@code discount}, {@code --discount})
     * @throws IllegalArgumentException {@code "<what> = <gamma> must be in (0, 1)"} otherwise
     */
    public static double check(String what, double gamma) {
        if (!(gamma > 0 && gamma < 1)) {
            throw new IllegalArgumentException(what + " = " + gamma + " must be in (0, 1)");
        }
        return gamma;
    }
}
