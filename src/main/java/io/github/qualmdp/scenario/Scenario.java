package io.github.qualmdp.scenario;

import io.github.qualmdp.files.RunLayout;

import java.util.List;
import java.util.Objects;

/**
 * One simulated world (docs/architecture.md §2), as a scenario file describes it. Validated here: every
 * message starts with the field it is about ({@code step}, {@code regions[2] (pit)}, …), and the
 * reader prefixes the file name. Defaults that the reader applies when a file omits a field:
 * {@code description} "", {@code step} {@value #DEFAULT_STEP}, {@code noise}
 * {@link Noise#defaults()}, {@code start} the centre of the lower-left step cell
 * {@code (xMin + step/2, yMin + step/2)}, {@code defaultReward} 0, {@code regions} and
 * {@code obstacles} none, {@code boundSensors} true, {@code discount} {@value #DEFAULT_DISCOUNT},
 * {@code exploration} {@link Exploration#defaults()}; a missing {@code name} is the file's base name.
 *
 * <p>Constraints: {@code name} a plain file name (it names the default output folder);
 * {@code 0 < step <} the area's shorter side; {@code noise.sigma <= step}; {@code discount} in (0, 1); every region and obstacle lies
 * inside the closed area; some point of the area is free of obstacles (checked on a
 * {@value #FREE_GRID} x {@value #FREE_GRID} sample grid); {@code start} is inside the area and
 * outside every obstacle.
 */
public record Scenario(String name, String description, Area area, double step, Noise noise, Point start,
                       double defaultReward, List<Region> regions, List<Shape> obstacles, boolean boundSensors,
                       double discount, Exploration exploration) {
    /** Move length (m) when the file gives none. */
    public static final double DEFAULT_STEP = 0.5;
    /** Discount factor when the file gives none. */
    public static final double DEFAULT_DISCOUNT = io.github.qualmdp.mdp.Discount.DEFAULT;
    /** Points per axis of the grid on which free space is checked. */
    public static final int FREE_GRID = 400;

    /** This scenario with discount {@code gamma} (checked as the file's {@code discount}). */
    public Scenario withDiscount(double gamma) {
        return new Scenario(name, description, area, step, noise, start, defaultReward, regions, obstacles,
                boundSensors, gamma, exploration);
    }

    public Scenario {
        Objects.requireNonNull(name, "name");
        if (name.isBlank()) {
            throw new IllegalArgumentException("name is blank");
        }
        if (!RunLayout.isPlainName(name)) {
            throw new IllegalArgumentException("name '" + printable(name) + "' must be a plain file name (it names "
                    + "the output folder): no / or \\, no control characters, not . or .., at most "
                    + io.github.qualmdp.files.OutputFiles.MAX_NAME_BYTES + " bytes");
        }
        Objects.requireNonNull(description, "description");
        Objects.requireNonNull(area, "area");
        Objects.requireNonNull(noise, "noise");
        Objects.requireNonNull(start, "start");
        Objects.requireNonNull(exploration, "exploration");
        regions = List.copyOf(regions);
        obstacles = List.copyOf(obstacles);
        if (!(step > 0) || !Double.isFinite(step)) {
            throw new IllegalArgumentException("step = " + step + " must be a finite number > 0");
        }
        if (!(step < Math.min(area.width(), area.height()))) {
            throw new IllegalArgumentException("step = " + step + " must be smaller than the area's sides ("
                    + area.width() + " x " + area.height() + " m)");
        }
        if (!(noise.sigma() <= step)) {
            throw new IllegalArgumentException("noise.sigma = " + noise.sigma() + " must be at most the step ("
                    + step + " m): noise larger than a move drowns the actions");
        }
        Checks.finite("defaultReward", defaultReward);
        io.github.qualmdp.mdp.Discount.check("discount", discount);
        for (int i = 0; i < regions.size(); i++) {
            Region r = regions.get(i);
            if (!r.shape().within(area)) {
                throw new IllegalArgumentException("regions[" + i + "] (" + r.name() + ") " + r.shape().describe()
                        + " is not inside the area " + area.describe());
            }
        }
        for (int i = 0; i < obstacles.size(); i++) {
            if (!obstacles.get(i).within(area)) {
                throw new IllegalArgumentException("obstacles[" + i + "] " + obstacles.get(i).describe()
                        + " is not inside the area " + area.describe());
            }
        }
        if (!obstacles.isEmpty() && !hasFreePoint(area, obstacles)) {
            throw new IllegalArgumentException("obstacles cover the whole area: no free point on a "
                    + FREE_GRID + " x " + FREE_GRID + " sample grid");
        }
        if (!area.contains(start.x(), start.y())) {
            throw new IllegalArgumentException("start (" + start.x() + ", " + start.y()
                    + ") is outside the area " + area.describe());
        }
        for (int i = 0; i < obstacles.size(); i++) {
            if (obstacles.get(i).contains(start.x(), start.y())) {
                throw new IllegalArgumentException("start (" + start.x() + ", " + start.y()
                        + ") is inside obstacles[" + i + "]");
            }
        }
    }

    /** {@code s} with control characters shown as {@code \\uXXXX}, for messages. */
    static String printable(String s) {
        StringBuilder b = new StringBuilder();
        s.codePoints().limit(300).forEach(c -> {
            if (Character.isISOControl(c) || c == 0x2028 || c == 0x2029) {
                b.append(String.format("\\u%04x", c));
            } else {
                b.appendCodePoint(c);
            }
        });
        return b.toString();
    }

    /** The default start: the centre of the lower-left step cell. */
    public static Point defaultStart(Area area, double step) {
        return new Point(Math.min(area.xMin() + step / 2, area.xMax()), Math.min(area.yMin() + step / 2, area.yMax()));
    }

    private static boolean hasFreePoint(Area area, List<Shape> obstacles) {
        for (int i = 0; i < FREE_GRID; i++) {
            double x = area.xMin() + (i + 0.5) * area.width() / FREE_GRID;
            for (int j = 0; j < FREE_GRID; j++) {
                double y = area.yMin() + (j + 0.5) * area.height() / FREE_GRID;
                boolean free = true;
                for (Shape s : obstacles) {
                    if (s.contains(x, y)) {
                        free = false;
                        break;
                    }
                }
                if (free) {
                    return true;
                }
            }
        }
        return false;
    }
}
