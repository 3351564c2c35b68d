package io.github.qualmdp.cli;

import io.github.qualmdp.job.EvaluationSettings;

import picocli.CommandLine.Option;

/**
 * The flags of measuring policies in the simulator, shared by {@code run}, {@code compare} and
 * {@code evaluate}: the oracle's resolution and sampling, the number of evaluation episodes and
 * their seed, gathered into {@link EvaluationSettings}, which checks them.
 */
public final class EvaluationFlags {
    @Option(names = "--oracle-cell", paramLabel = "M", description = "Cell size of the oracle's grid (default: step / 10).")
    Double oracleCell;

    @Option(names = "--oracle-samples", paramLabel = "N",
            description = "Sampled moves per oracle cell and move direction where a move can meet an obstacle "
                    + "(elsewhere the transitions are computed exactly; default: ${DEFAULT-VALUE}).")
    int oracleSamples = EvaluationSettings.DEFAULTS.oracleSamples();

    @Option(names = "--eval-episodes", paramLabel = "N", description = "Evaluation episodes (default: ${DEFAULT-VALUE}).")
    int episodes = EvaluationSettings.DEFAULTS.episodes();

    @Option(names = "--eval-seed", paramLabel = "N",
            description = "Seed of the evaluation's start positions and random streams (default: ${DEFAULT-VALUE}).")
    long evalSeed = EvaluationSettings.DEFAULTS.seed();

    /** The settings these flags give. */
    public EvaluationSettings settings() {
        return new EvaluationSettings(oracleCell, oracleSamples, episodes, evalSeed);
    }
}
