package io.github.qualmdp.files;

import java.util.List;

import com.fasterxml.jackson.annotation.JsonInclude;

/**
 * Where a learned model comes from (its {@code "provenance"} block in {@code model.json}): the
 * data's digest and size, the exploration seed (null when unknown), the scenario it was explored in
 * (null for a log), the learning options and the versions of the programs that wrote it. Holds no
 * times, so equal inputs give equal bytes.
 *
 * @param data     the transition data
 * @param seed     the exploration seed, or null
 * @param scenario the scenario the data was explored in, or null (a log)
 * @param options    the learning options
 * @param versions   the versions
 * @param rewardTree what the qualitative model's reward tree learned from and how well it fits every row
 *                   (null for other models)
 */
@JsonInclude(JsonInclude.Include.ALWAYS)
public record Provenance(Data data, Long seed, Scenario scenario, Options options, Versions versions,
                         @JsonInclude(JsonInclude.Include.NON_NULL) RewardTree rewardTree) {
    /** Provenance of a model without a reward tree's record. */
    public Provenance(Data data, Long seed, Scenario scenario, Options options, Versions versions) {
        this(data, seed, scenario, options, versions, null);
    }

    /** Provenance of a model learned from a log (no scenario). */
    public Provenance(Data data, Long seed, Options options, Versions versions) {
        this(data, seed, null, options, versions);
    }

    /** The data a model was learned from: SHA-256 of the log file (or written ARFF) and its rows. */
    public record Data(String sha256, int rows) {
    }

    /**
     * The scenario a model's data was explored in: its name and the SHA-256 of its canonical text
     * (what {@code evaluate} checks a scenario file against).
     */
    public record Scenario(String name, String sha256) {
    }

    /**
     * The learning options: which state the rewards belong to ({@code t} or {@code t1}), reward
     * variables, reward classes, J48's Weka options, discretizers, K2's options, the CPT prior, the
     * motion prior (null: none) and the solver's settings, as text, and the most rows J48 learns from
     * (0: all).
     */
    public record Options(String rewardOf, List<String> rewardVariables, int maxRewardClasses, String j48,
                          List<String> discretize, String k2, String cptPrior, String motionPrior, String solver,
                          int j48Sample) {
    }

    /** This provenance with {@code r}. */
    public Provenance withRewardTree(RewardTree r) {
        return new Provenance(data, seed, scenario, options, versions, r);
    }

    /**
     * The reward tree's data: the log's rows, the rows J48 learned from (fewer on a large log: a
     * stratified sample) and the share of all rows whose reward class the tree gives.
     */
    public record RewardTree(int rows, int sampleRows, double agreement) {
    }

    /** Versions of qualmdp, Java (specification) and Weka. */
    public record Versions(String qualmdp, String java, String weka) {
    }
}
