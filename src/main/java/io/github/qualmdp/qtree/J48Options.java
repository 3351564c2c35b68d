package io.github.qualmdp.qtree;

import weka.classifiers.trees.J48;

/**
 * Settings of the Weka J48 learner that induces the reward tree (step 1), validated here.
 *
 * <p>The defaults ({@link #DEFAULTS}) are chosen to recover reward regions, not to generalise
 * over noisy labels: in the robot world the reward is a deterministic function of the position
 * at t, so every class label is right and every split that separates two rewards is real.
 * <ul>
 * <li>{@code unpruned = true} ({@code -U}): C4.5's error-based pruning merges small pure leaves
 *     whose pessimistic error estimate is not better than their parent's, i.e. it deletes small
 *     reward regions (a 1 m x 1 m goal in a 10 m x 10 m area holds about 1% of the samples).</li>
 * <li>{@code minLeaf = 2} ({@code -M 2}, J48's default): J48 already asks each side of a numeric
 *     split for {@code max(M, min(25, 0.1 * N / classes))} instances (C45Split), so with
 *     thousands of samples this floor hardly matters; raising it would erase thin regions.</li>
 * <li>{@code mdlCorrection = false} ({@code -J}): the MDL correction subtracts
 *     {@code log2(candidate split points) / N} from a numeric split's gain, which penalises exactly
 *     the continuous coordinates that carry the regions and can stop the small-gain splits that
 *     isolate a small region.</li>
 * <li>{@code splitAtDataValue = false} ({@code -doNotMakeSplitPointActualValue}, present in Weka
 *     3.8.7): by default J48 moves each split point from the midpoint of the two neighbouring
 *     sorted values down to the largest data value {@code <=} it (C45Split.setSplitPoint). The
 *     midpoint is the better estimate of a region's edge (unbiased, half the gap away at most,
 *     instead of up to a whole gap on the low side). The Q-tree copies J48's split points
 *     bit for bit either way, so its lookups agree with J48's {@code classifyInstance}.</li>
 * <li>{@code confidence = 0.25} ({@code -C}): used only when pruning; J48 refuses a confidence
 *     other than 0.25 for an unpruned tree, so it is not passed then.</li>
 * <li>{@code sampleLimit = }{@value #DEFAULT_SAMPLE_LIMIT} (not a Weka option): a log with more
 *     rows gives J48 a stratified, weighted sample of that many (see {@link RewardTree}); 0 gives it
 *     every row. The default is measured in {@code docs/logs.md}.</li>
 * </ul>
 *
 * @param unpruned         build an unpruned tree ({@code -U})
 * @param confidence       pruning confidence in (0, 1) ({@code -C}), ignored when unpruned
 * @param minLeaf          minimum instances per leaf ({@code -M}), at least 1
 * @param mdlCorrection    apply the MDL correction to numeric splits (J48's default; {@code -J} turns it off)
 * @param splitAtDataValue move split points to a data value (J48's default)
 * @param sampleLimit      most rows J48 learns from (a stratified sample of a larger log); 0: all
 */
public record J48Options(boolean unpruned, double confidence, int minLeaf, boolean mdlCorrection,
                         boolean splitAtDataValue, int sampleLimit) {
    /** J48's pruning confidence when pruning is asked for without one. */
    public static final double DEFAULT_CONFIDENCE = 0.25;
    /** Most rows J48 learns from by default. */
    public static final int DEFAULT_SAMPLE_LIMIT = 100_000;
    /** Region-recovering defaults: unpruned, M = 2, no MDL correction, midpoint thresholds, sample limit. */
    public static final J48Options DEFAULTS = new J48Options(true, DEFAULT_CONFIDENCE, 2, false, false);

    /** Options with the default sample limit. */
    public J48Options(boolean unpruned, double confidence, int minLeaf, boolean mdlCorrection,
                      boolean splitAtDataValue) {
        this(unpruned, confidence, minLeaf, mdlCorrection, splitAtDataValue, DEFAULT_SAMPLE_LIMIT);
    }

    /** These options with sample limit {@code n} (0: every row). */
    public J48Options withSampleLimit(int n) {
        return new J48Options(unpruned, confidence, minLeaf, mdlCorrection, splitAtDataValue, n);
    }

    public J48Options {
        if (sampleLimit < 0) {
            throw new IllegalArgumentException("sample limit must be >= 0 (0: every row), got " + sampleLimit);
        }
        if (sampleLimit > 0 && sampleLimit < 100) {
            throw new IllegalArgumentException("a sample limit below 100 rows leaves J48 too little, got " + sampleLimit);
        }
        if (!(confidence > 0 && confidence < 1)) {
            throw new IllegalArgumentException("confidence must lie in (0, 1), got " + confidence);
        }
        if (minLeaf < 1) {
            throw new IllegalArgumentException("minLeaf must be at least 1, got " + minLeaf);
        }
        if (unpruned && confidence != 0.25) {
            throw new IllegalArgumentException("confidence " + confidence
                    + " has no effect on an unpruned tree (J48 refuses it); prune, or leave it at 0.25");
        }
    }

    /** A J48 configured with these settings. */
    J48 configure(J48 j48) {
        j48.setUnpruned(unpruned);
        if (!unpruned) {
            j48.setConfidenceFactor((float) confidence);
        }
        j48.setMinNumObj(minLeaf);
        j48.setUseMDLcorrection(mdlCorrection);
        j48.setDoNotMakeSplitPointActualValue(!splitAtDataValue);
        return j48;
    }

    /** The equivalent Weka command-line options (for provenance and the Weka GUI). */
    public String wekaOptions() {
        StringBuilder b = new StringBuilder();
        if (unpruned) {
            b.append("-U");
        } else {
            b.append("-C ").append((float) confidence);
        }
        b.append(" -M ").append(minLeaf);
        if (!mdlCorrection) {
            b.append(" -J");
        }
        if (!splitAtDataValue) {
            b.append(" -doNotMakeSplitPointActualValue");
        }
        return b.toString();
    }
}
