package io.github.qualmdp.job;

import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.learn.Limits;
import io.github.qualmdp.qtree.Abstraction;
import io.github.qualmdp.qtree.Discretizer;
import io.github.qualmdp.qtree.J48Options;
import io.github.qualmdp.qtree.RewardTree;
import io.github.qualmdp.scenario.Scorable;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The settings of steps 1–3 as a user gives them: reward variables, discretizers, J48's settings,
 * the reward-class limit and the size limits. The accessors below turn them into the domain's
 * options; a bad value is an {@link InvalidInputException} naming the flag.
 *
 * @param rewardVars       numeric variables the reward tree may split on (empty: every numeric one)
 * @param discretize       discretizer specifications, {@code VAR=c1,c2} or {@code VAR=#N}
 * @param minLeaf          J48 -M
 * @param pruned           J48 prunes (without -U)
 * @param confidence       J48 -C (null: the default; giving it prunes)
 * @param mdl              J48's MDL correction of numeric splits
 * @param splitAtDataValue J48 moves split points to a data value
 * @param j48Sample        rows J48 learns from in a larger log (0: every row)
 * @param rewardClasses    most reward classes
 * @param limits           changes to the size limits, by name
 */
public record AbstractionSettings(List<String> rewardVars, List<String> discretize, int minLeaf, boolean pruned,
                                  Double confidence, boolean mdl, boolean splitAtDataValue, int j48Sample,
                                  int rewardClasses, Map<String, String> limits) {
    /** Bins of a numeric variable without a discretizer. */
    public static final int DEFAULT_BINS = Abstraction.DEFAULT_BINS;
    /** J48's pruning confidence when it prunes without one given. */
    public static final double DEFAULT_CONFIDENCE = J48Options.DEFAULT_CONFIDENCE;
    /** Default limit on q-states. */
    public static final int DEFAULT_QSTATES = Limits.DEFAULT_QSTATES;
    /** Default limit on factored states. */
    public static final long DEFAULT_FACTORED_STATES = Limits.DEFAULT_FACTORED_STATES;
    /** Default limit on the values of one variable. */
    public static final int DEFAULT_VALUES = Limits.DEFAULT_VALUES;
    /** Default limit on {@code rewardClasses}. */
    public static final int DEFAULT_REWARD_CLASSES = Limits.DEFAULT_REWARD_CLASSES;
    /** Default limit on the evaluation's horizon, in steps. */
    public static final int DEFAULT_HORIZON = Limits.DEFAULT_HORIZON;
    /** Default limit on a scenario's regions and obstacles. */
    public static final int DEFAULT_MAX_SHAPES = Scorable.DEFAULT_MAX_SHAPES;
    /** Default limit on a scenario's obstacles. */
    public static final int DEFAULT_MAX_OBSTACLES = Scorable.DEFAULT_MAX_OBSTACLES;

    /** The paper's settings: every numeric variable, J48 unpruned without MDL, 16 reward classes. */
    public static final AbstractionSettings DEFAULTS = new AbstractionSettings(List.of(), List.of(),
            J48Options.DEFAULTS.minLeaf(), false, null, false, false, J48Options.DEFAULT_SAMPLE_LIMIT,
            RewardTree.DEFAULT_MAX_CLASSES, Map.of());

    public AbstractionSettings {
        rewardVars = List.copyOf(rewardVars);
        discretize = List.copyOf(discretize);
        limits = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(limits));
    }

    /** The limits: the defaults with {@link #limits()}'s changes. */
    public Limits sizeLimits() {
        Limits l = Limits.DEFAULTS;
        for (Map.Entry<String, String> e : limits.entrySet()) {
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

    /** J48's settings. */
    public J48Options j48() {
        try {
            return new J48Options(!pruned && confidence == null,
                    confidence == null ? J48Options.DEFAULT_CONFIDENCE : confidence, minLeaf, mdl, splitAtDataValue,
                    j48Sample);
        } catch (IllegalArgumentException e) {
            // name the flag that gave the value
            String m = String.valueOf(e.getMessage());
            String flag = m.startsWith("confidence") ? "--j48-confidence" : m.startsWith("minLeaf") ? "--j48-min-leaf"
                    : m.contains("sample limit") ? "--j48-sample" : "J48 options";
            throw new InvalidInputException(flag + ": " + m);
        }
    }

    /** The reward-class limit, checked. */
    public int checkedRewardClasses() {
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
}
