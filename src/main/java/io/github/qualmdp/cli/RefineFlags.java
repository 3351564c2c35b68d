package io.github.qualmdp.cli;

import io.github.qualmdp.job.RefineSettings;
import io.github.qualmdp.refine.Criterion;

import picocli.CommandLine.Option;

/**
 * The refinement flags: {@code --refine [CRITERION]} (the default combination when given without
 * a value; a criterion label or a comma-separated list) and the stopping rule.
 * {@link #settings()} gathers them into {@link RefineSettings}, which checks them.
 */
public final class RefineFlags {
    @Option(names = "--refine", arity = "0..1", fallbackValue = "default", paramLabel = "CRITERION",
            completionCandidates = Criterion.Labels.class,
            description = "Refine the q-states: default (gap,obstacle,extent,reference,spread,regret: splits that keep most of the "
                + "policy of a finer grid learned from the same samples (12 samples a cell on average, at most half a "
                + "step and no more cells than --limit qstates; a sample's loss weighed by how much that grid's policy visits it), in turn with splits "
                + "where its values spread most inside a box, then rounds that split where the refined model's own policy loses most by that grid's values; after "
                + "every split a box that holds both sides of an obstacle, by its samples' gap or by the motion prior's map "
                + "of the free space, is split at it, and a rewarded box that reaches far past its samples into background is cut back to them), or ${COMPLETION-CANDIDATES}, or a comma-separated list "
                + "(default when given without a value).")
    String refine;

    @Option(names = "--refine-budget", paramLabel = "N",
            description = "Refinement: most q-states (default: ${DEFAULT-VALUE}).")
    Integer budget = RefineSettings.DEFAULTS.budget();

    @Option(names = "--refine-min-samples", paramLabel = "N",
            description = "Refinement: fewest samples on each side of a split (default: 0, from the data's density: "
                    + "0.8 of the samples of an average step-by-step square).")
    Integer minSamples;

    @Option(names = "--refine-min-gain", paramLabel = "G",
            description = "Refinement: smallest gain of a data-driven split (default: ${DEFAULT-VALUE}).")
    Double minGain = RefineSettings.DEFAULTS.minGain();

    @Option(names = "--refine-rounds", paramLabel = "N", description = "Refinement: most rounds (default: ${DEFAULT-VALUE}).")
    Integer rounds = RefineSettings.DEFAULTS.rounds();

    /** The settings these flags give. */
    RefineSettings settings() {
        return new RefineSettings(refine, budget, minSamples, minGain, rounds);
    }
}
