package io.github.qualmdp.cli;

import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.learn.Limits;
import io.github.qualmdp.qtree.Abstraction;
import io.github.qualmdp.qtree.Discretizer;
import io.github.qualmdp.qtree.J48Options;
import io.github.qualmdp.qtree.RewardTree;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import picocli.CommandLine.Option;

/**
 * The flags of steps 1–3, shared by every command that abstracts a log: reward variables, the
 * reward-class limit, J48's settings, the discretizers and the size limits. Bad values are
 * {@link InvalidInputException}s naming the flag.
 */
public final class AbstractionFlags {
    @Option(names = "--reward-vars", split = ",", paramLabel = "VAR",
            description = "Numeric state variables the reward tree may split on (default: every numeric one).")
    List<String> rewardVars = new ArrayList<>();

    @Option(names = "--discretize", paramLabel = "VAR=CUTS",
            description = "Discretizer of a numeric variable outside the reward tree: VAR=c1,c2,... (cut points; "
                    + "bins x<=c1, c1<x<=c2, ...) or VAR=#N (N equal-width bins over the observed range). "
                    + "Repeatable; a variable without one gets #" + Abstraction.DEFAULT_BINS + ".")
    List<String> discretize = new ArrayList<>();

    @Option(names = "--j48-min-leaf", paramLabel = "M",
            description = "J48 -M: minimum instances per leaf (default: ${DEFAULT-VALUE}).")
    int minLeaf = J48Options.DEFAULTS.minLeaf();

    @Option(names = "--j48-unpruned", negatable = true, defaultValue = "true", fallbackValue = "true",
            description = "J48 -U: unpruned tree (default); --no-j48-unpruned prunes.")
    boolean unpruned;

    @Option(names = "--j48-pruned", description = "Same as --no-j48-unpruned.")
    boolean pruned;

    @Option(names = "--j48-confidence", paramLabel = "C",
            description = "J48 -C: pruning confidence; giving it prunes (" + J48Options.DEFAULT_CONFIDENCE + " when pruned without it).")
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
    int j48Sample = J48Options.DEFAULT_SAMPLE_LIMIT;

    @Option(names = "--reward-classes", paramLabel = "N",
            description = "Most reward classes before binning distinct rewards by 1-D k-means (default: ${DEFAULT-VALUE}).")
    int rewardClasses = RewardTree.DEFAULT_MAX_CLASSES;

    @Option(names = "--limit", paramLabel = "NAME=N", mapFallbackValue = "",
            description = "Raises (or lowers) a limit on the model's size, checked before the work: qstates ("
                    + Limits.DEFAULT_QSTATES + " unless changed), factored-states (" + Limits.DEFAULT_FACTORED_STATES
                    + "), values (nominal values or bins of one variable, " + Limits.DEFAULT_VALUES + "), reward-classes "
                    + "(largest --reward-classes, " + Limits.DEFAULT_REWARD_CLASSES + "), horizon (steps H with "
                    + "discount^H < 1e-3, " + Limits.DEFAULT_HORIZON + "), shapes (regions and obstacles of a scenario run, "
                    + io.github.qualmdp.scenario.Scorable.DEFAULT_MAX_SHAPES + "), obstacles (of those, "
                    + io.github.qualmdp.scenario.Scorable.DEFAULT_MAX_OBSTACLES + "). Repeatable.")
    Map<String, String> limit = new LinkedHashMap<>();

    /** The limits, the defaults with {@code --limit}'s changes. */
    public Limits limits() {
        Limits l = Limits.DEFAULTS;
        for (Map.Entry<String, String> e : limit.entrySet()) {
            long v;
            try {
                v = Long.parseLong(e.getValue().trim());
            } catch (NumberFormatException x) {
                throw new InvalidInputException("--limit " + e.getKey() + "=" + e.getValue() + ": expected a whole number");
            }
            l = l.with(e.getKey(), v);
        }
        return l;
    }

    /** J48's settings from the flags. */
    public J48Options j48() {
        boolean u = unpruned && !pruned && confidence == null;
        boolean useMdl = mdl && !noMdl;
        try {
            return new J48Options(u, confidence == null ? J48Options.DEFAULT_CONFIDENCE : confidence, minLeaf, useMdl,
                    splitAtDataValue, j48Sample);
        } catch (IllegalArgumentException e) {
            // name the flag that gave the value
            String m = String.valueOf(e.getMessage());
            String flag = m.startsWith("confidence") ? "--j48-confidence" : m.startsWith("minLeaf") ? "--j48-min-leaf"
                    : m.contains("sample limit") ? "--j48-sample" : "J48 options";
            throw new InvalidInputException(flag + ": " + m);
        }
    }

    /** The reward-class limit, checked. */
    public int rewardClasses() {
        if (rewardClasses < 1) {
            throw new InvalidInputException("--reward-classes must be at least 1, got " + rewardClasses);
        }
        return rewardClasses;
    }

    /** The discretizer specifications, parsed. */
    public List<Discretizer.Spec> discretizers() {
        List<Discretizer.Spec> specs = new ArrayList<>();
        for (String d : discretize) {
            try {
                specs.add(Discretizer.parse(d));
            } catch (IllegalArgumentException e) {
                throw new InvalidInputException("--discretize: " + e.getMessage());
            }
        }
        return specs;
    }

    /** The reward variables named by {@code --reward-vars} (empty: every numeric one). */
    public List<String> rewardVars() {
        return List.copyOf(rewardVars);
    }
}
