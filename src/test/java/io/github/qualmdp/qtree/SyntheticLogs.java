package io.github.qualmdp.qtree;

import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.TransitionSchema;

import java.util.List;
import java.util.SplittableRandom;

/**
 * Synthetic transition logs for the tests: x, y in [0, 10] and z in [0, 5] (continuous; the reward
 * ignores z), a nominal "b" in {low, none, high} that follows x; four moves of 0.5 with noise.
 * Reward: 10 in the goal [7, 9] x [6.5, 9], -5 in the pit [2, 4] x [1, 3.5] (first match), else 0.
 */
final class SyntheticLogs {
    static final double[] GOAL = {7, 9, 6.5, 9};
    static final double[] PIT = {2, 4, 1, 3.5};
    static final List<String> ACTIONS = List.of("right", "left", "up", "down");
    static final TransitionSchema SCHEMA = new TransitionSchema(List.of(StateVariable.numeric("x"),
            StateVariable.numeric("y"), StateVariable.numeric("z"),
            StateVariable.nominal("b", List.of("low", "none", "high"))), ACTIONS);

    private SyntheticLogs() {
    }

    static double reward(double x, double y) {
        if (x >= GOAL[0] && x <= GOAL[1] && y >= GOAL[2] && y <= GOAL[3]) {
            return 10;
        }
        if (x >= PIT[0] && x <= PIT[1] && y >= PIT[2] && y <= PIT[3]) {
            return -5;
        }
        return 0;
    }

    static double bound(double x) {
        return x < 0.5 ? 0 : x > 9.5 ? 2 : 1;
    }

    static TransitionDataset log(int n, long seed) {
        SplittableRandom rnd = new SplittableRandom(seed);
        TransitionDataset.Builder b = new TransitionDataset.Builder(SCHEMA, n);
        for (int i = 0; i < n; i++) {
            double x = rnd.nextDouble() * 10;
            double y = rnd.nextDouble() * 10;
            double z = rnd.nextDouble() * 5;
            int a = rnd.nextInt(4);
            double dx = a == 0 ? 0.5 : a == 1 ? -0.5 : 0;
            double dy = a == 2 ? 0.5 : a == 3 ? -0.5 : 0;
            double x1 = clip(x + dx + 0.05 * rnd.nextGaussian(), 10);
            double y1 = clip(y + dy + 0.05 * rnd.nextGaussian(), 10);
            double z1 = clip(z + 0.2 * rnd.nextGaussian(), 5);
            b.add(new double[] {x, y, z, bound(x)}, a, new double[] {x1, y1, z1, bound(x1)}, reward(x, y));
        }
        return b.build();
    }

    private static double clip(double v, double hi) {
        return Math.max(0, Math.min(hi, v));
    }
}
