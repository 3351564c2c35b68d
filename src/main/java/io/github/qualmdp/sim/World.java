package io.github.qualmdp.sim;

import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.scenario.Area;
import io.github.qualmdp.scenario.Region;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Shape;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.SplittableRandom;

/**
 * The continuous robot world of a {@link Scenario}, with the fixed semantics of docs/architecture.md §2:
 * the reward of a position, the bound sensors, and the noisy move. Immutable and thread-safe;
 * every random draw comes from the generator the caller passes in.
 *
 * <p>A move is a pure function of three random numbers, so an oracle can integrate over the
 * true dynamics: {@link #move(double, double, int, double, double, double, double[])} takes a
 * uniform {@code u} in [0, 1) that picks the outcome ({@link #outcome(double)}: 0 = along the
 * action with probability {@code 1 - slip}, 1 and 2 = the perpendicular directions with
 * {@code slip/2} each, see {@link #direction(int, int)}) and two standard normals {@code zx},
 * {@code zy}; the displacement is {@code step} along the direction plus {@code sigma * zx} on x
 * and {@code sigma * zy} on y ({@link #displace}). The random form
 * {@link #move(double, double, int, SplittableRandom, double[])} draws {@code u}, then
 * {@code zx}, then {@code zy} from the generator.
 */
public final class World {
    /** Action names, in index order: right (+x), left (-x), up (+y), down (-y). */
    public static final List<String> ACTIONS = List.of("right", "left", "up", "down");
    /** Index of {@code right} (+x). */
    public static final int RIGHT = 0;
    /** Index of {@code left} (-x). */
    public static final int LEFT = 1;
    /** Index of {@code up} (+y). */
    public static final int UP = 2;
    /** Index of {@code down} (-y). */
    public static final int DOWN = 3;
    /** Values of a bound sensor, in index order. */
    public static final List<String> BOUND_VALUES = List.of("low", "none", "high");
    /** Bound sensor value: within one step of the lower bound. */
    public static final int LOW = 0;
    /** Bound sensor value: away from both bounds. */
    public static final int NONE = 1;
    /** Bound sensor value: within one step of the upper bound. */
    public static final int HIGH = 2;

    private static final double[] DX = {1, -1, 0, 0};
    private static final double[] DY = {0, 0, 1, -1};
    /** PERP[action][k]: the k-th perpendicular direction of the action (k = 0, 1). */
    private static final int[][] PERP = {{UP, DOWN}, {UP, DOWN}, {RIGHT, LEFT}, {RIGHT, LEFT}};

    private final Scenario scenario;
    private final double xMin;
    private final double xMax;
    private final double yMin;
    private final double yMax;
    private final double step;
    private final double slip;
    private final double sigma;
    private final Shape[] regionShapes;
    private final double[] regionRewards;
    private final double defaultReward;
    private final Shape[] obstacles;
    private final TransitionSchema schema;

    public World(Scenario scenario) {
        this.scenario = Objects.requireNonNull(scenario, "scenario");
        Area a = scenario.area();
        xMin = a.xMin();
        xMax = a.xMax();
        yMin = a.yMin();
        yMax = a.yMax();
        step = scenario.step();
        slip = scenario.noise().slip();
        sigma = scenario.noise().sigma();
        List<Region> rs = scenario.regions();
        regionShapes = new Shape[rs.size()];
        regionRewards = new double[rs.size()];
        for (int i = 0; i < rs.size(); i++) {
            regionShapes[i] = rs.get(i).shape();
            regionRewards[i] = rs.get(i).reward();
        }
        defaultReward = scenario.defaultReward();
        obstacles = scenario.obstacles().toArray(new Shape[0]);
        List<StateVariable> vars = new ArrayList<>();
        vars.add(StateVariable.numeric("x"));
        vars.add(StateVariable.numeric("y"));
        if (scenario.boundSensors()) {
            vars.add(StateVariable.nominal("boundX", BOUND_VALUES));
            vars.add(StateVariable.nominal("boundY", BOUND_VALUES));
        }
        schema = new TransitionSchema(vars, ACTIONS);
    }

    public Scenario scenario() {
        return scenario;
    }

    /**
     * The exploration schema: {@code x}, {@code y} numeric, then {@code boundX}, {@code boundY}
     * nominal {low, none, high} when the scenario has bound sensors; actions {@link #ACTIONS}.
     */
    public TransitionSchema schema() {
        return schema;
    }

    /** True when the scenario has bound sensors (the schema holds boundX and boundY). */
    public boolean hasBoundSensors() {
        return scenario.boundSensors();
    }

    /** Reward at {@code (x, y)}: the first region (file order) that contains it, else the default reward. */
    public double reward(double x, double y) {
        for (int i = 0; i < regionShapes.length; i++) {
            if (regionShapes[i].contains(x, y)) {
                return regionRewards[i];
            }
        }
        return defaultReward;
    }

    /** {@link #LOW} if {@code x < xMin + step}, else {@link #HIGH} if {@code x > xMax - step}, else {@link #NONE}. */
    public int boundX(double x) {
        return x < xMin + step ? LOW : x > xMax - step ? HIGH : NONE;
    }

    /** {@link #LOW} if {@code y < yMin + step}, else {@link #HIGH} if {@code y > yMax - step}, else {@link #NONE}. */
    public int boundY(double y) {
        return y < yMin + step ? LOW : y > yMax - step ? HIGH : NONE;
    }

    /** True when {@code (x, y)} is in the closed area and in no obstacle. */
    public boolean isFree(double x, double y) {
        if (x < xMin || x > xMax || y < yMin || y > yMax) {
            return false;
        }
        for (Shape o : obstacles) {
            if (o.contains(x, y)) {
                return false;
            }
        }
        return true;
    }

    /** Probability of a move outcome: 0 along the action ({@code 1 - slip}), 1 or 2 perpendicular ({@code slip/2}). */
    public double outcomeProbability(int outcome) {
        return switch (outcome) {
            case 0 -> 1 - slip;
            case 1, 2 -> slip / 2;
            default -> throw new IllegalArgumentException("outcome = " + outcome + " must be 0, 1 or 2");
        };
    }

    /** The outcome that a uniform {@code u} in [0, 1) selects: 0 if {@code u < 1 - slip}, 1 if {@code u < 1 - slip/2}, else 2. */
    public int outcome(double u) {
        return u < 1 - slip ? 0 : u < 1 - slip / 2 ? 1 : 2;
    }

    /**
     * The direction (an action index) that outcome {@code outcome} of {@code action} moves along:
     * the action itself for 0; for 1 and 2 the perpendiculars (up, down for right/left; right,
     * left for up/down).
     */
    public static int direction(int action, int outcome) {
        return outcome == 0 ? action : PERP[action][outcome - 1];
    }

    /** The unit vector {@code {dx, dy}} of direction (action index) {@code dir}. */
    public static double[] unit(int dir) {
        return new double[] {DX[dir], DY[dir]};
    }

    /**
     * Deterministic displacement along direction {@code dir}: target
     * {@code (x + step*dx + sigma*zx, y + step*dy + sigma*zy)}, clipped to the closed area; if it
     * lies in an obstacle or the segment to it meets one, the robot stays at {@code (x, y)}.
     * Writes the new position to {@code out[0], out[1]}.
     */
    public void displace(double x, double y, int dir, double zx, double zy, double[] out) {
        double nx = x + step * DX[dir] + sigma * zx;
        double ny = y + step * DY[dir] + sigma * zy;
        nx = nx < xMin ? xMin : nx > xMax ? xMax : nx;
        ny = ny < yMin ? yMin : ny > yMax ? yMax : ny;
        for (Shape o : obstacles) {
            if (o.segmentCrosses(x, y, nx, ny)) {
                out[0] = x;
                out[1] = y;
                return;
            }
        }
        out[0] = nx;
        out[1] = ny;
    }

    /** Deterministic move: outcome from the uniform {@code u}, then {@link #displace} with the normals {@code zx, zy}. */
    public void move(double x, double y, int action, double u, double zx, double zy, double[] out) {
        displace(x, y, direction(action, outcome(u)), zx, zy, out);
    }

    /** A random move of {@code action} from {@code (x, y)}; draws u, zx, zy from {@code rng}; writes to {@code out}. */
    public void move(double x, double y, int action, SplittableRandom rng, double[] out) {
        if (action < 0 || action >= DX.length) {
            throw new IllegalArgumentException("action = " + action + " must be in [0, 4)");
        }
        double u = rng.nextDouble();
        double zx = rng.nextGaussian();
        double zy = rng.nextGaussian();
        move(x, y, action, u, zx, zy, out);
    }

    /**
     * The state the robot observes at {@code (x, y)}, in {@link #schema()} order: x, y, and with
     * bound sensors the indices of boundX and boundY. Writes to {@code out}.
     */
    public void observe(double x, double y, double[] out) {
        out[0] = x;
        out[1] = y;
        if (scenario.boundSensors()) {
            out[2] = boundX(x);
            out[3] = boundY(y);
        }
    }

    /** A position drawn uniformly over the free area (rejection sampling); writes to {@code out}. */
    public void randomFreePosition(SplittableRandom rng, double[] out) {
        for (long attempt = 0; attempt < 100_000_000L; attempt++) {
            double x = xMin + rng.nextDouble() * (xMax - xMin);
            double y = yMin + rng.nextDouble() * (yMax - yMin);
            if (isFree(x, y)) {
                out[0] = x;
                out[1] = y;
                return;
            }
        }
        throw new IllegalStateException("no free position found in 1e8 draws: the free area is too small");
    }
}
