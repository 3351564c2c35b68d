package io.github.qualmdp.eval;

import java.util.List;

/** The measurements of one scenario and exploration seed: the oracle, a random walk and each model. */
public record ScenarioResult(String scenario, long seed, int transitions, int oracleStates, Returns oracle,
                             Returns random, List<ModelScore> models) {
    public ScenarioResult {
        models = List.copyOf(models);
    }

    /** The row of model {@code name}, or null. */
    public ModelScore model(String name) {
        return models.stream().filter(m -> m.model().equals(name)).findFirst().orElse(null);
    }
}
