package io.github.qualmdp.learn;

import io.github.qualmdp.bn.CptPrior;
import io.github.qualmdp.bn.K2Options;
import io.github.qualmdp.mdp.Sweep;
import io.github.qualmdp.mdp.ValueIterationOptions;
import io.github.qualmdp.motion.MotionPrior;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.Discretizer;
import io.github.qualmdp.qtree.J48Options;
import io.github.qualmdp.qtree.RewardTree;

import java.util.List;
import java.util.Objects;

/**
 * Every setting of the learning pipeline, validated: the reward variables (empty: every numeric
 * state variable), the reward-class limit and J48 settings (steps 1–2), discretizers (step 3),
 * the K2 search and CPT prior (step 7), the solver, the domain of the reward variables
 * (null: from the data; a scenario gives its area), the {@link Limits} on the model's size, and
 * the {@link MotionPrior} that smooths the CPT of {@code Q_t1} (null: none, K2's CPTs as the paper
 * has them). {@link #defaults(double)} holds the defaults, with the discount of the problem: the
 * paper's model, without a motion prior.
 */
public record LearnOptions(List<String> rewardVariables, int maxRewardClasses, J48Options j48,
                           List<Discretizer.Spec> discretize, K2Options k2, CptPrior prior,
                           ValueIterationOptions solver, Box domain, Limits limits, MotionPrior motion) {
    public LearnOptions {
        rewardVariables = List.copyOf(rewardVariables);
        discretize = List.copyOf(discretize);
        Objects.requireNonNull(j48, "j48");
        Objects.requireNonNull(k2, "k2");
        Objects.requireNonNull(prior, "prior");
        Objects.requireNonNull(solver, "solver");
        Objects.requireNonNull(limits, "limits");
        if (maxRewardClasses < 1) {
            throw new IllegalArgumentException("maxRewardClasses must be >= 1, got " + maxRewardClasses);
        }
    }

    /** Options without a motion prior. */
    public LearnOptions(List<String> rewardVariables, int maxRewardClasses, J48Options j48,
                        List<Discretizer.Spec> discretize, K2Options k2, CptPrior prior,
                        ValueIterationOptions solver, Box domain, Limits limits) {
        this(rewardVariables, maxRewardClasses, j48, discretize, k2, prior, solver, domain, limits, null);
    }

    /** The defaults of every stage, with discount {@code gamma}. */
    public static LearnOptions defaults(double gamma) {
        return new LearnOptions(List.of(), RewardTree.DEFAULT_MAX_CLASSES, J48Options.DEFAULTS, List.of(),
                K2Options.defaults(), CptPrior.defaults(),
                ValueIterationOptions.defaults().withGamma(gamma).withSweep(Sweep.GAUSS_SEIDEL), null, Limits.DEFAULTS);
    }

    public LearnOptions withDomain(Box d) {
        return new LearnOptions(rewardVariables, maxRewardClasses, j48, discretize, k2, prior, solver, d, limits, motion);
    }

    public LearnOptions withSolver(ValueIterationOptions s) {
        return new LearnOptions(rewardVariables, maxRewardClasses, j48, discretize, k2, prior, s, domain, limits, motion);
    }

    public LearnOptions withLimits(Limits l) {
        return new LearnOptions(rewardVariables, maxRewardClasses, j48, discretize, k2, prior, solver, domain, l, motion);
    }

    /** These options with motion prior {@code m} (null: none). */
    public LearnOptions withMotion(MotionPrior m) {
        return new LearnOptions(rewardVariables, maxRewardClasses, j48, discretize, k2, prior, solver, domain, limits, m);
    }
}
