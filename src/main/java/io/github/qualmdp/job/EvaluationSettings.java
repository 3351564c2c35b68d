package io.github.qualmdp.job;

import io.github.qualmdp.eval.Evaluator;
import io.github.qualmdp.eval.Oracle;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.scenario.Scenario;

/**
 * The settings of measuring policies in the simulator as a user gives them: the oracle's resolution
 * and sampling, the number of evaluation episodes and their seed. A bad value is an
 * {@link InvalidInputException} naming the flag.
 *
 * @param oracleCell    the oracle grid's cell (null: the scenario's step / 10)
 * @param oracleSamples sampled moves per oracle cell and direction where a move can meet an obstacle
 * @param episodes      evaluation episodes
 * @param seed          seed of the evaluation's start positions and random streams
 */
public record EvaluationSettings(Double oracleCell, int oracleSamples, int episodes, long seed) {
    /** Seed of the oracle's sampled moves. */
    public static final long ORACLE_SEED = 7L;

    /** The defaults: step / 10, 64 samples, the evaluator's episodes and seed. */
    public static final EvaluationSettings DEFAULTS = new EvaluationSettings(null, 64,
            Evaluator.Options.defaults().episodes(), Evaluator.Options.defaults().seed());

    /** The oracle's settings for scenario {@code s}. */
    public Oracle.Options oracle(Scenario s) {
        try {
            return new Oracle.Options(oracleCell != null ? oracleCell : s.step() / 10, oracleSamples, ORACLE_SEED);
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException("--oracle-cell/--oracle-samples: " + e.getMessage());
        }
    }

    /** The most evaluation episodes: a million episodes of three policies already take a minute. */
    public static final int MAX_EPISODES = 1_000_000;

    /** The evaluation's settings. */
    public Evaluator.Options evaluation() {
        if (episodes > MAX_EPISODES) {
            throw new InvalidInputException("--eval-episodes " + episodes + ": at most " + MAX_EPISODES
                    + " (each episode is a full rollout of every policy)");
        }
        try {
            return new Evaluator.Options(episodes, seed);
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException("--eval-episodes: " + e.getMessage());
        }
    }
}
