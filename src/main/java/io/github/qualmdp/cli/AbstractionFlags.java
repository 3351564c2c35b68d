package io.github.qualmdp.cli;

import io.github.qualmdp.job.AbstractionSettings;
import io.github.qualmdp.job.Flags;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import picocli.CommandLine.Option;

/**
 * The flags of steps 1–3, shared by every command that abstracts a log: reward variables, the
 * reward-class limit, J48's settings, the discretizers and the size limits, gathered into
 * {@link AbstractionSettings}, which checks them.
 */
public final class AbstractionFlags {
    @Option(names = "--reward-vars", split = ",", paramLabel = "VAR",
            description = "Numeric state variables the reward tree may split on (default: every numeric one).")
    List<String> rewardVars = new ArrayList<>();

    @Option(names = "--discretize", paramLabel = "VAR=CUTS",
            description = "Discretizer of a numeric variable outside the reward tree: VAR=c1,c2,... (cut points; "
                    + "bins x<=c1, c1<x<=c2, ...) or VAR=#N (N equal-width bins over the observed range). "
                    + "Repeatable; a variable without one gets #" + AbstractionSettings.DEFAULT_BINS + ".")
    List<String> discretize = new ArrayList<>();

    @Option(names = Flags.J48_MIN_LEAF, paramLabel = "M",
            description = "J48 -M: minimum instances per leaf (default: ${DEFAULT-VALUE}).")
    int minLeaf = AbstractionSettings.DEFAULTS.minLeaf();

    @Option(names = "--j48-unpruned", negatable = true, defaultValue = "true", fallbackValue = "true",
            description = "J48 -U: unpruned tree (default); --no-j48-unpruned prunes.")
    boolean unpruned;

    /** The old spelling of {@code --no-j48-unpruned}, kept so that old command lines still work; not in the help. */
    @Option(names = "--j48-pruned", hidden = true, description = "Deprecated: the same as --no-j48-unpruned.")
    boolean pruned;

    @Option(names = "--j48-confidence", paramLabel = "C",
            description = "J48 -C: pruning confidence; giving it prunes (" + AbstractionSettings.DEFAULT_CONFIDENCE + " when pruned without it).")
    Double confidence;

    @Option(names = "--j48-mdl", negatable = true, defaultValue = "false", fallbackValue = "true",
            description = "J48's MDL correction of numeric splits (default off, i.e. -J).")
    boolean mdl;

    @Option(names = "--j48-no-mdl", description = "Same as --no-j48-mdl (the default).")
    boolean noMdl;

    @Option(names = "--j48-split-at-data-value",
            description = "Move split points to a data value as J48 does by default (without it: midpoints between data values).")
    boolean splitAtDataValue;

    @Option(names = "--j48-sample", paramLabel = "N",
            description = "J48 learns from a stratified, weighted sample of N rows of a larger log; 0: every row "
                    + "(default: ${DEFAULT-VALUE}).")
    int j48Sample = AbstractionSettings.DEFAULTS.j48Sample();

    @Option(names = "--reward-classes", paramLabel = "N",
            description = "Most reward classes before binning distinct rewards by 1-D k-means (default: ${DEFAULT-VALUE}).")
    int rewardClasses = AbstractionSettings.DEFAULTS.rewardClasses();

    @Option(names = "--limit", paramLabel = "NAME=N", mapFallbackValue = "",
            description = "Raises (or lowers) a limit on the model's size, checked before the work: qstates ("
                    + AbstractionSettings.DEFAULT_QSTATES + " unless changed), factored-states (" + AbstractionSettings.DEFAULT_FACTORED_STATES
                    + "), values (nominal values or bins of one variable, " + AbstractionSettings.DEFAULT_VALUES + "), reward-classes "
                    + "(largest --reward-classes, " + AbstractionSettings.DEFAULT_REWARD_CLASSES + "), horizon (steps H with "
                    + "discount^H < 1e-3, " + AbstractionSettings.DEFAULT_HORIZON + "), shapes (regions and obstacles of a "
                    + "scenario run, " + AbstractionSettings.DEFAULT_MAX_SHAPES + "), obstacles (of those, "
                    + AbstractionSettings.DEFAULT_MAX_OBSTACLES + "). Repeatable.")
    Map<String, String> limit = new LinkedHashMap<>();

    /** The settings these flags give ({@code --j48-pruned} the same switch as {@code --no-j48-unpruned}). */
    public AbstractionSettings settings() {
        return new AbstractionSettings(rewardVars, discretize, minLeaf, !unpruned || pruned, confidence, mdl && !noMdl,
                splitAtDataValue, j48Sample, rewardClasses, limit);
    }
}
