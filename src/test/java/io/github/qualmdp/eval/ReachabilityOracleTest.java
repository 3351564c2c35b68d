package io.github.qualmdp.eval;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.scenario.Area;
import io.github.qualmdp.scenario.Exploration;
import io.github.qualmdp.scenario.Noise;
import io.github.qualmdp.scenario.Point;
import io.github.qualmdp.scenario.Reachability;
import io.github.qualmdp.scenario.Rect;
import io.github.qualmdp.scenario.Region;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Shape;
import io.github.qualmdp.scenario.WorldFamily;
import io.github.qualmdp.scenario.WorldGenerator;
import io.github.qualmdp.sim.World;

import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Test;

/**
 * The reachability check against an independent judge: the oracle, whose values come from moves
 * sampled with the simulator's true dynamics. A region is reachable from the start exactly when
 * the oracle of a world in which it is the only reward (made positive) values the start above 0.
 */
class ReachabilityOracleTest {
    private static final Oracle.Options COARSE = new Oracle.Options(0.1, 16, 7L);

    private static Oracle oracle(Scenario s) {
        return Oracle.solve(s, new World(s), s.discount(), COARSE);
    }

    private static Scenario only(Scenario s, Region r) {
        return new Scenario(s.name(), "", s.area(), s.step(), s.noise(), s.start(), 0,
                List.of(new Region(r.name(), r.shape(), Math.abs(r.reward()))), s.obstacles(), true, s.discount(),
                s.exploration());
    }

    @Test
    void theOracleValuesExactlyTheCellsThatCannotReachAWalledOffGoal() {
        List<Shape> walls = List.of(new Rect(5, 8, 5, 5.1), new Rect(5, 5.1, 5, 8), new Rect(7.9, 8, 5, 8),
                new Rect(5, 8, 7.9, 8));
        Scenario boxed = new Scenario("boxed", "", new Area(0, 10, 0, 10), 0.5, Noise.defaults(), new Point(0.25, 0.25),
                0, List.of(new Region("goal", new Rect(6, 7, 6, 7), 10)), walls, true, 0.9, Exploration.defaults());
        Reachability reach = Reachability.of(boxed);
        Oracle o = oracle(boxed);
        World w = new World(boxed);
        int checked = 0;
        for (int ix = 0; ix < 100; ix++) {
            for (int iy = 0; iy < 100; iy++) {
                double x = (ix + 0.5) / 10;
                double y = (iy + 0.5) / 10;
                if (!w.isFree(x, y)) {
                    continue;
                }
                checked++;
                boolean valued = o.value(x, y) > 0;
                assertEquals(!valued, reach.reachable(x, y), "(" + x + ", " + y + ")");
            }
        }
        assertTrue(checked > 9000, "checked " + checked);
        assertTrue(o.value(0.25, 0.25) == 0, "from the start the goal is out of reach");
    }

    @Test
    void everyRegionOfAGeneratedWorldIsReachableForTheOracleToo() {
        List<Scenario> worlds = new ArrayList<>();
        for (long seed = 1; seed <= 4; seed++) {
            worlds.add(WorldGenerator.generate(WorldFamily.standard(), seed));
            worlds.add(WorldGenerator.generate(WorldFamily.walls(), seed));
        }
        int regions = 0;
        for (Scenario w : worlds) {
            for (Region r : w.regions()) {
                double v = oracle(only(w, r)).value(w.start().x(), w.start().y());
                assertTrue(v > 0, w.name() + " " + r.name() + ": oracle value at the start " + v);
                regions++;
            }
        }
        assertTrue(regions >= 16, "regions checked: " + regions);
    }
}
