package io.github.qualmdp.learn;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.TransitionSchema;

import io.github.qualmdp.qtree.RewardTree;

import java.util.Locale;

import weka.core.Instance;
import weka.core.Instances;

/**
 * Which state a log's {@code reward} belongs to: {@link #T}, the state being left (qualmdp's own
 * convention and the simulator's: the reward of a transition from s is R(s)), or {@link #T1}, the
 * state reached (a common logging convention: the reward observed on arrival). The model always
 * keeps R(s) per q-state; with {@code T1} the reward function is learned from the states at t+1,
 * where the rewards were observed, and the transitions stay as they are. For one reward function
 * R both conventions have the same optimal policy: with V(s) = R(s) + γ·V'(s), where V' is the
 * value under reward on arrival, both Bellman equations give the same greedy action.
 */
public enum RewardTime {
    /** The reward is that of the state at t (the default). */
    T,
    /** The reward is that of the state at t+1. */
    T1;

    /** {@code t} or {@code t1}, as the command line writes it. */
    public String label() {
        return name().toLowerCase(Locale.ROOT);
    }

    /**
     * {@code t} or {@code t1} (case-insensitive).
     *
     * @throws IllegalArgumentException for anything else
     */
    public static RewardTime parse(String s) {
        return switch (s.trim().toLowerCase(Locale.ROOT)) {
            case "t" -> T;
            case "t1", "t+1" -> T1;
            default -> throw new IllegalArgumentException("'" + s + "', expected t or t1");
        };
    }

    /**
     * The samples of the reward function R(s) in {@code data}, as a transition data set whose state at
     * t is the state the reward belongs to: {@code data} itself for {@link #T}; for {@link #T1}, every
     * row with its two states swapped (the state at t+1 first). Only the states at t and the rewards
     * of the result are meant to be read (the reward tree, the reward of each q-state).
     */
    public TransitionDataset rewardSamples(TransitionDataset data) {
        if (this == T) {
            return data;
        }
        TransitionSchema schema = data.schema();
        int n = schema.size();
        TransitionDataset.Builder b = new TransitionDataset.Builder(schema, data.size());
        double[] t = new double[n];
        double[] t1 = new double[n];
        for (int row = 0; row < data.size(); row++) {
            for (int v = 0; v < n; v++) {
                t[v] = data.valueT1(v, row);
                t1[v] = data.valueT(v, row);
            }
            b.add(t, data.action(row), t1, data.reward(row));
        }
        return b.build();
    }

    /**
     * How J48 fits the rewards: leaves of its tree and the share of rows it classifies right.
     *
     * @param leaves   q-states of the reward tree
     * @param accuracy the share of training rows whose reward class the tree predicts (0..1)
     */
    public record Score(int leaves, double accuracy) {
    }

    /**
     * The check of a log's reward time: the reward tree's fit with the rewards taken at t and at t+1,
     * the time used, and a warning when the other time fits much better (null when not).
     *
     * @param used    the time the model was learned with
     * @param atT     J48's fit with the rewards as those of the states at t
     * @param atT1    J48's fit with the rewards as those of the states at t+1
     * @param warning a sentence for the user, or null
     */
    public record Fit(String used, Score atT, Score atT1, String warning) {
    }

    /** J48's fit in {@code tree}: its leaves and its training accuracy. */
    public static Score score(RewardTree tree) {
        Instances in = tree.instances();
        int n = in.numInstances();
        if (tree.j48() == null || n == 0) {
            return new Score(tree.qtree().size(), 1.0);
        }
        int right = 0;
        try {
            for (int i = 0; i < n; i++) {
                Instance x = in.instance(i);
                right += (int) tree.j48().classifyInstance(x) == (int) x.classValue() ? 1 : 0;
            }
        } catch (Exception e) {
            throw new IllegalStateException("J48 failed to classify: " + e.getMessage(), e);
        }
        return new Score(tree.qtree().size(), (double) right / n);
    }

    /**
     * The fit of both times, given the tree learned at the time used and the one learned at the
     * other. The other time "fits much better" when its tree has at most half the leaves (and at
     * least 3 fewer) at no more than half a percentage point less training accuracy: a reward that
     * belongs to the other state looks like noise to J48, which then grows many small leaves.
     */
    public Fit fit(RewardTree used, RewardTree other) {
        Score u = score(used);
        Score o = score(other);
        String warning = null;
        if (2 * o.leaves() <= u.leaves() && o.leaves() + 3 <= u.leaves() && o.accuracy() >= u.accuracy() - 0.005) {
            RewardTime better = this == T ? T1 : T;
            warning = String.format(Locale.ROOT, "the rewards fit the states at %s much better than those at %s "
                    + "(J48: %d leaves, %.1f%% of rows right, against %d leaves, %.1f%%); if the log's reward is "
                    + "that of the state %s, pass --reward-of %s", better == T1 ? "t+1" : "t", this == T1 ? "t+1" : "t",
                    o.leaves(), 100 * o.accuracy(), u.leaves(), 100 * u.accuracy(),
                    better == T1 ? "reached" : "left", better.label());
        }
        Score atT = this == T ? u : o;
        Score atT1 = this == T ? o : u;
        return new Fit(label(), atT, atT1, warning);
    }

    /**
     * The check of {@code q}, learned from {@code data} with the rewards taken at this time: J48 is
     * learned once more with the rewards at the other time (same options), and both fits compared
     * ({@link #fit}).
     */
    public Fit check(TransitionDataset data, LearnedModel q) {
        LearnOptions o = q.options();
        RewardTime other = this == T ? T1 : T;
        RewardTree alt = RewardTree.learn(other.rewardSamples(data), o.rewardVariables(), o.maxRewardClasses(),
                o.j48(), o.domain());
        return fit(q.rewardTree(), alt);
    }
}
