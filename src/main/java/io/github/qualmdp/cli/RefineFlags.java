package io.github.qualmdp.cli;

import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.refine.Criterion;
import io.github.qualmdp.refine.RefineOptions;

import picocli.CommandLine.Option;

/**
 * The refinement flags: {@code --refine [CRITERION]} (the default combination when given without
 * a value; a criterion label or a comma-separated list) and the stopping rule.
 * {@link #options()} turns them into validated {@link RefineOptions} (null when not refining).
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
    Integer budget = RefineOptions.defaults().maxQStates();

    @Option(names = "--refine-min-samples", paramLabel = "N",
            description = "Refinement: fewest samples on each side of a split (default: 0, from the data's density: "
                    + "0.8 of the samples of an average step-by-step square).")
    Integer minSamples;

    @Option(names = "--refine-min-gain", paramLabel = "G",
            description = "Refinement: smallest gain of a data-driven split (default: ${DEFAULT-VALUE}).")
    Double minGain = RefineOptions.defaults().minGain();

    @Option(names = "--refine-rounds", paramLabel = "N", description = "Refinement: most rounds (default: ${DEFAULT-VALUE}).")
    Integer rounds = RefineOptions.defaults().maxRounds();

    /** Whether {@code --refine} was given. */
    boolean given() {
        return refine != null;
    }

    /**
     * The refinement options, or null when {@code --refine} was not given; the other refinement
     * flags are checked either way, so that {@code --refine-budget 0} is not ignored without a word.
     */
    RefineOptions options() {
        RefineOptions o = optionsOrDefault();
        return refine == null ? null : o;
    }

    /** The refinement options, with the default criteria when {@code --refine} was not given. */
    RefineOptions optionsOrDefault() {
        return build(refine == null ? "default" : refine);
    }

    private RefineOptions build(String spec) {
        try {
            RefineOptions d = RefineOptions.defaults();
            return new RefineOptions(RefineOptions.parseCriteria(spec), budget != null ? budget : d.maxQStates(),
                    minSamples != null ? minSamples : d.minSamples(), d.sideShare(),
                    minGain != null ? minGain : d.minGain(), rounds != null ? rounds : d.maxRounds(),
                    d.splitsPerRound(), d.capSteps(), d.rewardSteps(), d.minSideSteps(), d.minLeafSteps(),
                    d.referenceSteps(), d.structureShare(), d.solutionRounds());
        } catch (IllegalArgumentException e) {
            String m = String.valueOf(e.getMessage());
            // name the flag that gave the value, not the field of RefineOptions
            String[][] flags = {{"maxQStates", "--refine-budget"}, {"maxRounds", "--refine-rounds"},
                {"minSamples", "--refine-min-samples"}, {"minGain", "--refine-min-gain"}};
            for (String[] f : flags) {
                if (m.startsWith(f[0] + " ")) {
                    throw new InvalidInputException(f[1] + m.substring(f[0].length()));
                }
            }
            throw new InvalidInputException("--refine: " + m);
        }
    }
}
