package io.github.qualmdp.dev;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.motion.OccupancyMap;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

public final class OccDbg {
    public static void main(String[] a) {
        Scenario s = Scenarios.load(a[0]);
        TransitionDataset d = Explorer.explore(new World(s), Integer.parseInt(a[1]), 40, 1, x -> { });
        double[][] t = {d.columnT(0), d.columnT(1)};
        double[][] t1 = {d.columnT1(0), d.columnT1(1)};
        OccupancyMap m = OccupancyMap.of(Box.domain(new double[] {0, 0}, new double[] {10, 10}), t, t1, d.actions(), Double.parseDouble(a[2]));
        System.out.println("cell " + m.cell() + " free " + m.freeFraction());
        int n = (int) Math.ceil(10 / m.cell());
        StringBuilder b = new StringBuilder();
        for (int iy = n - 1; iy >= 0; iy -= 1) {
            for (int ix = 0; ix < n; ix++) {
                b.append(m.isFree(new double[] {(ix + 0.5) * m.cell(), (iy + 0.5) * m.cell()}) ? '.' : '#');
            }
            b.append('\n');
        }
        System.out.print(b);
    }
}
