package io.github.qualmdp.files;

import java.util.List;

import com.fasterxml.jackson.annotation.JsonInclude;

/**
 * Where a learned model comes from (its {@code "provenance"} block in {@code model.json}): the
 * data's digest and size, the exploration seed (null when unknown), the learning options and the
 * versions of the programs that wrote it. Holds no times, so equal inputs give equal bytes.
 *
 * @param data     the transition data
 * @param seed     the exploration seed, or null
 * @param options  the learning options
 * @param versions the versions
 */
@JsonInclude(JsonInclude.Include.ALWAYS)
public record Provenance(Data data, Long seed, Options options, Versions versions) {
    /** The data a model was learned from: SHA-256 of the log file (or written ARFF) and its rows. */
    public record Data(String sha256, int rows) {
    }

    /**
     * The learning options: reward variables, reward classes, J48's Weka options, discretizers,
     * K2's options, the CPT prior, the motion prior (null: none) and the solver's settings, as text.
     */
    public record Options(List<String> rewardVariables, int maxRewardClasses, String j48, List<String> discretize,
                          String k2, String cptPrior, String motionPrior, String solver) {
    }

    /** Versions of qualmdp, Java (specification) and Weka. */
    public record Versions(String qualmdp, String java, String weka) {
    }
}
