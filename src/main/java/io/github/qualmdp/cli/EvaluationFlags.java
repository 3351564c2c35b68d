package io.github.qualmdp.cli;

import io.github.qualmdp.eval.Evaluator;
import io.github.qualmdp.eval.Oracle;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.scenario.Scenario;

import picocli.CommandLine.Option;

/**
 * The flags of measuring policies in the simulator, shared by {@code run}, {@code compare} and
 * {@code evaluate}: the oracle's resolution and sampling, the number of evaluation episodes and
 * their seed. Bad values are {@link InvalidInputException}s naming the flag.
 */
public final class EvaluationFlags {
    /** Seed of the oracle's sampled moves. */
    static final long ORACLE_SEED = 7L;

    @Option(names = "--oracle-cell", paramLabel = "M", description = "Cell size of the oracle's grid (default: step / 10).")
    Double oracleCell;

    @Option(names = "--oracle-samples", paramLabel = "N",
            description = "Sampled moves per oracle cell and move direction where a move can meet an obstacle "
                    + "(elsewhere the transitions are computed exactly; default: ${DEFAULT-VALUE}).")
    int oracleSamples = 64;

    @Option(names = "--eval-episodes", paramLabel = "N", description = "Evaluation episodes (default: ${DEFAULT-VALUE}).")
    int episodes = Evaluator.Options.defaults().episodes();

    @Option(names = "--eval-seed", paramLabel = "N",
            description = "Seed of the evaluation's start positions and random streams (default: ${DEFAULT-VALUE}).")
    long evalSeed = Evaluator.Options.defaults().seed();

    /** The oracle's settings for scenario {@code s}. */
    public Oracle.Options oracle(Scenario s) {
        try {
            return new Oracle.Options(oracleCell != null ? oracleCell : s.step() / 10, oracleSamples, ORACLE_SEED);
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException("--oracle-cell/--oracle-samples: " + e.getMessage());
        }
    }

    /** The most evaluation episodes: a million episodes of three policies already take a minute. */
    static final int MAX_EPISODES = 1_000_000;

    /** The evaluation's settings. */
    public Evaluator.Options evaluation() {
        if (episodes > MAX_EPISODES) {
            throw new InvalidInputException("--eval-episodes " + episodes + ": at most " + MAX_EPISODES
                    + " (each episode is a full rollout of every policy)");
        }
        try {
            return new Evaluator.Options(episodes, evalSeed);
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException("--eval-episodes: " + e.getMessage());
        }
    }
}
