package io.github.qualmdp.learn;

import io.github.qualmdp.bn.DbnLearner;
import io.github.qualmdp.mdp.FactoredMdp;
import io.github.qualmdp.mdp.Solution;
import io.github.qualmdp.qtree.Abstraction;
import io.github.qualmdp.qtree.RewardTree;

import java.util.List;
import java.util.Objects;

/**
 * A factored MDP learned from a transition log, and its solution: the abstraction (Q-tree,
 * discretizers, discrete variables), one DBN per action with the K2 result behind it, the
 * factored MDP restricted to the states observed in the data and those reachable from them, the
 * value-iteration solution, and the compiled policy that acts on continuous states.
 * {@code rewardTree} is the J48 tree of a qualitative model, null for a grid. Timings: learning
 * (steps 1–7) and one solve (flattening included), in nanoseconds.
 */
public record LearnedModel(ModelKind kind, Abstraction abstraction, RewardTree rewardTree,
                           List<DbnLearner.Learned> dbns, FactoredMdp mdp, long nonZeros, Solution solution,
                           CompiledPolicy policy, LearnOptions options, long learnNanos, long solveNanos,
                           io.github.qualmdp.motion.MotionCheck motionCheck) {
    public LearnedModel {
        Objects.requireNonNull(kind, "kind");
        Objects.requireNonNull(abstraction, "abstraction");
        dbns = List.copyOf(dbns);
        Objects.requireNonNull(mdp, "mdp");
        Objects.requireNonNull(solution, "solution");
        Objects.requireNonNull(policy, "policy");
    }

    /** The action for a continuous state in the schema's variable order (a {@code Controller}). */
    public int act(double[] state) {
        return policy.act(state);
    }

    /** Number of q-states (or grid cells). */
    public int qStates() {
        return abstraction.qtree().size();
    }

    /** Number of factored states the solver kept (observed or reachable). */
    public int states() {
        return mdp.includedCount();
    }
}
