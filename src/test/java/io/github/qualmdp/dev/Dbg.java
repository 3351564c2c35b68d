package io.github.qualmdp.dev;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.qtree.QTree;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

public final class Dbg {
    public static void main(String[] a) {
        Scenario s = Scenarios.load(a[0]);
        World w = new World(s);
        TransitionDataset data = Explorer.explore(w, 20000, 40, s.exploration().seed(), x -> { });
        LearnedModel q = Learner.qualitative(data, LearnOptions.defaults(0.9));
        QTree t = q.abstraction().qtree();
        System.out.println("base " + t.size() + " domain " + t.domain());
        for (double m : new double[] {0.1, 0.25, 0.5, 1}) {
            QTree p = t.withoutThinSplits(m);
            System.out.println("minWidth " + m + " -> " + p.size());
        }
        System.out.println(io.github.qualmdp.qtree.QTreeText.format(t).substring(0, 1500));
    }
}
