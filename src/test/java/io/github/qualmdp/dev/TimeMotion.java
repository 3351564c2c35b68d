package io.github.qualmdp.dev;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.motion.MotionPrior;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

public final class TimeMotion {
    public static void main(String[] a) {
        Scenario s = Scenarios.load(a[0]);
        TransitionDataset data = Explorer.explore(new World(s), 20000, 40, 1, x -> { });
        LearnOptions lo = LearnOptions.defaults(0.9);
        for (int i = 0; i < 3; i++) {
            long t0 = System.nanoTime();
            LearnedModel g = Learner.grid(data, 0.5, lo);
            long t1 = System.nanoTime();
            LearnedModel gm = Learner.grid(data, 0.5, lo.withMotion(MotionPrior.defaults()));
            long t2 = System.nanoTime();
            System.out.printf("grid %.0f ms, with motion %.0f ms%n", (t1 - t0) / 1e6, (t2 - t1) / 1e6);
        }
    }
}
