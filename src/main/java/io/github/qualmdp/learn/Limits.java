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
 *     {@code --reward-classes}.</li>
 * </ul>
 *
 * @param qStates        most q-states
 * @param factoredStates most factored states
 * @param values         most values of a factor other than {@code Q}
 * @param rewardClasses  most reward classes
 */
public record Limits(int qStates, long factoredStates, int values, int rewardClasses) {
    public static final int DEFAULT_QSTATES = 4_096;
    public static final long DEFAULT_FACTORED_STATES = 1_000_000;
    public static final int DEFAULT_VALUES = 1_000;
    public static final int DEFAULT_REWARD_CLASSES = 1_000;
    /** The defaults. */
    public static final Limits DEFAULTS = new Limits(DEFAULT_QSTATES, DEFAULT_FACTORED_STATES, DEFAULT_VALUES,
            DEFAULT_REWARD_CLASSES);
    /** The names of the limits, as {@code --limit NAME=N} spells them. */
    public static final List<String> NAMES = List.of("qstates", "factored-states", "values", "reward-classes");

    public Limits {
        if (qStates < 1 || factoredStates < 1 || values < 1 || rewardClasses < 1) {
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
            case "qstates" -> new Limits(v, factoredStates, values, rewardClasses);
            case "factored-states" -> new Limits(qStates, value, values, rewardClasses);
            case "values" -> new Limits(qStates, factoredStates, v, rewardClasses);
            default -> new Limits(qStates, factoredStates, values, v);
        };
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
