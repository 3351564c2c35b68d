package io.github.qualmdp.scenario;

/**
 * Settings of the random exploration (docs/architecture.md §2): {@code transitions > 0} rows collected in
 * episodes of {@code episodeLength > 0} steps, every random choice from {@code seed}. Defaults
 * when the file omits them: 20,000 transitions, episodes of 40 steps, seed 1.
 */
public record Exploration(int transitions, int episodeLength, long seed) {
    /** Transitions when the file gives none. */
    public static final int DEFAULT_TRANSITIONS = 20_000;
    /** Episode length when the file gives none. */
    public static final int DEFAULT_EPISODE_LENGTH = 40;
    /** Seed when the file gives none. */
    public static final long DEFAULT_SEED = 1;

    public Exploration {
        if (transitions <= 0) {
            throw new IllegalArgumentException("transitions = " + transitions + " must be > 0");
        }
        if (episodeLength <= 0) {
            throw new IllegalArgumentException("episodeLength = " + episodeLength + " must be > 0");
        }
    }

    /**
     * Bytes a transition of the robot world takes while it is explored: x, y and the two bound
     * sensors at t and t+1, the reward (doubles) and the action, twice over while the columns grow.
     */
    static final long BYTES_PER_TRANSITION = 2 * (9 * 8 + 4);

    /**
     * Refuses, before any work, an exploration of {@code transitions} rows that cannot fit in the
     * Java heap however it is used ({@code --transitions 2147483647} needs some 300 GiB), rather than
     * failing with an out-of-memory after minutes.
     *
     * @param what the option or field that asked for them ({@code --transitions})
     */
    public static void requireFits(String what, long transitions) {
        long bytes = transitions * BYTES_PER_TRANSITION;
        long heap = Runtime.getRuntime().maxMemory();
        if (bytes > heap) {
            throw new io.github.qualmdp.files.InvalidInputException(String.format(java.util.Locale.ROOT,
                    "%s %d: the exploration needs about %.1f GiB, more than the Java heap of %d MiB; ask for fewer "
                            + "transitions (at most about %,d here) or give Java more (java -Xmx16g -jar qualmdp.jar ...)",
                    what, transitions, bytes / (double) (1L << 30), heap >> 20, heap / BYTES_PER_TRANSITION));
        }
    }

    /** The defaults: 20,000 transitions, episodes of 40 steps, seed 1. */
    public static Exploration defaults() {
        return new Exploration(DEFAULT_TRANSITIONS, DEFAULT_EPISODE_LENGTH, DEFAULT_SEED);
    }
}
