package io.github.qualmdp.job;

import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.refine.RefineOptions;

/**
 * The refinement as a user gives it: the criteria (a label, a comma-separated list or
 * {@code default}; null: no refinement) and the stopping rule; a value not given (null) is the
 * default. {@link #options()} turns them into validated {@link RefineOptions}.
 *
 * @param criteria   the criteria, or null when not refining
 * @param budget     most q-states
 * @param minSamples fewest samples on each side of a split (0: from the data's density)
 * @param minGain    smallest gain of a data-driven split
 * @param rounds     most rounds
 */
public record RefineSettings(String criteria, Integer budget, Integer minSamples, Double minGain, Integer rounds) {
    /** The default criteria and stopping rule, not refining. */
    public static final RefineSettings DEFAULTS = new RefineSettings(null, RefineOptions.defaults().maxQStates(), null,
            RefineOptions.defaults().minGain(), RefineOptions.defaults().maxRounds());

    /**
     * The refinement options, or null when not refining; the stopping rule is checked either way, so
     * that {@code --refine-budget 0} is not ignored without a word.
     */
    public RefineOptions options() {
        RefineOptions o = optionsOrDefault();
        return criteria == null ? null : o;
    }

    /** The refinement options, with the default criteria when none are given. */
    public RefineOptions optionsOrDefault() {
        return build(criteria == null ? "default" : criteria);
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
