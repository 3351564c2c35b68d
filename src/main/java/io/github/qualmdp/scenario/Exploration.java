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

    /** The defaults: 20,000 transitions, episodes of 40 steps, seed 1. */
    public static Exploration defaults() {
        return new Exploration(DEFAULT_TRANSITIONS, DEFAULT_EPISODE_LENGTH, DEFAULT_SEED);
    }
}
