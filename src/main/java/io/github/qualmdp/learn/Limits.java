package io.github.qualmdp.learn;

import io.github.qualmdp.files.InvalidInputException;

import java.util.List;
import java.util.Locale;

/**
 * Upper bounds on the size of what learning builds, checked before the expensive steps (J48 for
 * what the options and the log's schema already fix, K2 for the q-states), so that an absurd
 * request ends in one line naming the limit instead of minutes of work and an out-of-memory.
 * The names are those of the CLI's {@code --limit NAME=N}:
 * <ul>
 * <li>{@code qstates} (default {@value #DEFAULT_QSTATES}): q-states of the Q-tree or grid cells.
 *     K2 counts the {@code Q_t1} node against {@code Q_t} and up to two more parents, about
 *     |Q|² × 9 cells for the bound sensors, which must stay under K2's table cap of 2^28;</li>
 * <li>{@code factored-states} (default {@value #DEFAULT_FACTORED_STATES}): the product of the
 *     factors' cardinalities, one policy entry each in {@code model.json};</li>
 * <li>{@code values} (default {@value #DEFAULT_VALUES}): values of one factor other than
 *     {@code Q}, that is nominal values of a state variable or bins of a discretizer;</li>
 * <li>{@code reward-classes} (default {@value #DEFAULT_REWARD_CLASSES}): the largest
 *     {@code --reward-classes};</li>
 * <li>{@code horizon} (default {@value #DEFAULT_HORIZON}): steps of the horizon H with
 *     γ<sup>H</sup> &lt; 1e-3 that the discount implies: an evaluation episode is H steps long and value
 *     iteration needs a few H sweeps, so a discount of 0.999999 (H near 7 million) is refused
 *     rather than left to run for hours;</li>
 * <li>{@code shapes} (default {@value io.github.qualmdp.scenario.Scorable#DEFAULT_MAX_SHAPES}): regions
 *     and obstacles of a scenario that is run or evaluated, each checked per move and per oracle cell;</li>
 * <li>{@code obstacles} (default {@value io.github.qualmdp.scenario.Scorable#DEFAULT_MAX_OBSTACLES}): the
 *     obstacles among them, which the oracle checks every sampled move against (999 take minutes).</li>
 * </ul>
 *
 * @param qStates        most q-states
 * @param factoredStates most factored states
 * @param values         most values of a factor other than {@code Q}
 * @param rewardClasses  most reward classes
 * @param horizon        most steps of the discount's horizon
 * @param shapes         most regions and obstacles of a scenario
 * @param obstacles      most obstacles of a scenario
 */
public record Limits(int qStates, long factoredStates, int values, int rewardClasses, int horizon, int shapes,
                     int obstacles) {
    public static final int DEFAULT_QSTATES = 4_096;
    public static final long DEFAULT_FACTORED_STATES = 1_000_000;
    public static final int DEFAULT_VALUES = 1_000;
    public static final int DEFAULT_REWARD_CLASSES = 1_000;
    /** γ = 0.9993 has a horizon of 9,865 steps; 0.999 of 6,905. */
    public static final int DEFAULT_HORIZON = 10_000;
    /** The defaults. */
    public static final Limits DEFAULTS = new Limits(DEFAULT_QSTATES, DEFAULT_FACTORED_STATES, DEFAULT_VALUES,
            DEFAULT_REWARD_CLASSES, DEFAULT_HORIZON, io.github.qualmdp.scenario.Scorable.DEFAULT_MAX_SHAPES,
            io.github.qualmdp.scenario.Scorable.DEFAULT_MAX_OBSTACLES);
    /** The names of the limits, as {@code --limit NAME=N} spells them. */
    public static final List<String> NAMES = List.of("qstates", "factored-states", "values", "reward-classes",
            "horizon", "shapes", "obstacles");

    /** Limits with the default horizon and shape limits. */
    public Limits(int qStates, long factoredStates, int values, int rewardClasses) {
        this(qStates, factoredStates, values, rewardClasses, DEFAULT_HORIZON,
                io.github.qualmdp.scenario.Scorable.DEFAULT_MAX_SHAPES, io.github.qualmdp.scenario.Scorable.DEFAULT_MAX_OBSTACLES);
    }

    public Limits {
        if (qStates < 1 || factoredStates < 1 || values < 1 || rewardClasses < 1 || horizon < 1 || shapes < 1 || obstacles < 1) {
            throw new IllegalArgumentException("limits must be at least 1, got " + this);
        }
    }

    /**
     * These limits with {@code name} set to {@code value}.
     *
     * @throws InvalidInputException naming {@code --limit} for an unknown name or a value below 1
     *         (or above 2^31 - 1 for a limit other than {@code factored-states})
     */
    public Limits with(String name, long value) {
        String n = name.trim().toLowerCase(Locale.ROOT);
        if (!NAMES.contains(n)) {
            throw new InvalidInputException("--limit: unknown limit '" + name + "', expected one of " + NAMES);
        }
        long max = n.equals("factored-states") ? Integer.MAX_VALUE - 8 : Integer.MAX_VALUE;
        if (value < 1 || value > max) {
            throw new InvalidInputException("--limit " + n + "=" + value + ": expected 1 to " + max);
        }
        int v = (int) Math.min(value, Integer.MAX_VALUE);
        return switch (n) {
            case "qstates" -> new Limits(v, factoredStates, values, rewardClasses, horizon, shapes, obstacles);
            case "factored-states" -> new Limits(qStates, value, values, rewardClasses, horizon, shapes, obstacles);
            case "values" -> new Limits(qStates, factoredStates, v, rewardClasses, horizon, shapes, obstacles);
            case "horizon" -> new Limits(qStates, factoredStates, values, rewardClasses, v, shapes, obstacles);
            case "shapes" -> new Limits(qStates, factoredStates, values, rewardClasses, horizon, v, obstacles);
            case "obstacles" -> new Limits(qStates, factoredStates, values, rewardClasses, horizon, shapes, v);
            default -> new Limits(qStates, factoredStates, values, v, horizon, shapes, obstacles);
        };
    }

    /** The smallest H with γ<sup>H</sup> &lt; 1e-3 (the evaluation's horizon), as a long. */
    public static long horizonOf(double gamma) {
        return (long) Math.floor(Math.log(1e-3) / Math.log(gamma)) + 1;
    }

    /**
     * Refuses a discount whose horizon exceeds the {@code horizon} limit, before any work.
     *
     * @param what the option or field that gave the discount ({@code --discount}, {@code discount of scenario X})
     */
    public void requireHorizon(String what, double gamma) {
        long h = horizonOf(gamma);
        if (h > horizon) {
            throw exceeded(horizonText(what, gamma, h), horizon, "steps", "horizon", "or give a discount nearer 0");
        }
    }

    /**
     * {@link #requireHorizon(String, double)} for a command without {@code --limit} ({@code evaluate}):
     * the message names the limit and the remedy it has.
     */
    public void requireHorizon(String what, double gamma, String remedy) {
        long h = horizonOf(gamma);
        if (h > horizon) {
            throw new InvalidInputException(horizonText(what, gamma, h) + ", more than the limit of " + horizon
                    + " steps (" + remedy + ")");
        }
    }

    private static String horizonText(String what, double gamma, long h) {
        return what + " = " + gamma + " has a horizon (gamma^H < 1e-3) of " + String.format(Locale.ROOT, "%,d", h)
                + " steps, each evaluation episode that long and value iteration a few times as many sweeps";
    }

    /** {@code "what, more than the limit of L noun (--limit name=N raises it)"}. */
    static InvalidInputException exceeded(String what, long limit, String noun, String name) {
        return exceeded(what, limit, noun, name, null);
    }

    /** {@link #exceeded(String, long, String, String)} with another remedy after the limit's ({@code also}; null: none). */
    static InvalidInputException exceeded(String what, long limit, String noun, String name, String also) {
        return new InvalidInputException(what + ", more than the limit of " + limit + " " + noun + " (--limit " + name
                + "=N raises it" + (also == null ? "" : "; " + also) + ")");
    }
}
