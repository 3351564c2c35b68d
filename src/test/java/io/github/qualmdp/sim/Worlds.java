package io.github.qualmdp.sim;

import io.github.qualmdp.scenario.Area;
import io.github.qualmdp.scenario.Exploration;
import io.github.qualmdp.scenario.Noise;
import io.github.qualmdp.scenario.Point;
import io.github.qualmdp.scenario.Region;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Shape;

import java.util.List;

/** Small worlds for tests, on the 10 m x 10 m area with 0.5 m moves unless said otherwise. */
final class Worlds {
    static final Area AREA = new Area(0, 10, 0, 10);

    private Worlds() {
    }

    static World world(double slip, double sigma, List<Region> regions, List<Shape> obstacles) {
        return new World(scenario(AREA, slip, sigma, regions, obstacles, true));
    }

    static Scenario scenario(Area area, double slip, double sigma, List<Region> regions, List<Shape> obstacles,
                             boolean bounds) {
        return new Scenario("test", "", area, 0.5, new Noise(slip, sigma),
                new Point(area.xMin() + 0.01, area.yMin() + 0.01), 0, regions, obstacles, bounds, 0.9,
                Exploration.defaults());
    }
}
