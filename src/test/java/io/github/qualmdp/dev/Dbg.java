package io.github.qualmdp.dev;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

public final class Dbg {
    public static void main(String[] a) {
        Scenario s = Scenarios.load(a[0]);
        World w = new World(s);
        TransitionDataset data = Explorer.explore(w, 20000, 40, 1, x -> { });
        LearnOptions lo = LearnOptions.defaults(0.9);
        LearnedModel g = Learner.grid(data, 0.5, lo);
        LearnedModel d = Smooth.motion(g, data, 2, -6);
        LearnedModel p = Learner.grid(data, 0.5, lo.withMotion(new io.github.qualmdp.motion.MotionPrior(2, 6, 48, 96)));
        for (int act = 0; act < 4; act++) {
            double[] td = d.dbns().get(act).dbn().cptOf(0).tableView();
            double[] tp = p.dbns().get(act).dbn().cptOf(0).tableView();
            double[] tg = g.dbns().get(act).dbn().cptOf(0).tableView();
            int r = d.dbns().get(act).dbn().cptOf(0).cardinality();
            double maxd = 0;
            int bad = 0;
            for (int i = 0; i < td.length; i++) {
                maxd = Math.max(maxd, Math.abs(td[i] - tp[i]));
                if (Math.abs(td[i] - tp[i]) > 0.05) {
                    if (bad++ < 5) {
                        System.out.printf("act %d row %d val %d dev %.3f prod %.3f k2 %.3f%n", act, i / r, i % r, td[i], tp[i], tg[i]);
                    }
                }
            }
            System.out.println("act " + act + " max diff " + maxd + " bad " + bad + " parents " + java.util.Arrays.toString(d.dbns().get(act).dbn().cptOf(0).parents()));
        }
    }
}
