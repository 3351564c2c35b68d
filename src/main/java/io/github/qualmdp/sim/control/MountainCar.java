package io.github.qualmdp.sim.control;

import java.util.List;
import java.util.SortedMap;
import java.util.SplittableRandom;
import java.util.TreeMap;

/**
 * Mountain car: an under-powered car in a valley of height sin(3x) must rock back and forth to
 * reach a goal up the right hill. The state is {@code position} in [−1.2, 0.6] and
 * {@code velocity} in [−vmax, vmax]; actions {@code left}, {@code none}, {@code right} push with
 * −f, 0, +f. One step (the classic discrete-time dynamics, a step being one time unit):
 * v' = clip(v + (a − 1) f − k cos(3x) + noise·z), x' = clip(x + v'); at the left wall the car
 * stops (inelastic: a negative v' is zeroed). The motor is weaker than the steepest slope
 * ({@code f < k}), so the car cannot drive straight up.
 *
 * <p>A position at or past the goal is terminal: absorbing, the step from it leaves the state
 * as it is and gives 0 (it still draws its normal, so every step draws the same). Every step
 * from a non-terminal state gives −1. Starts are uniform over the positions left of the goal and
 * the whole velocity range, so that no episode starts finished.
 */
public final class MountainCar extends ControlSystem {
    /** The family name. */
    public static final String FAMILY = "mountain-car";
    /** Action names in index order: push −f, 0, +f. */
    public static final List<String> ACTIONS = List.of("left", "none", "right");
    /** The left wall. */
    public static final double MIN_POSITION = -1.2;
    /** The right end of the track. */
    public static final double MAX_POSITION = 0.6;
    /** Steps of an exploration episode. */
    static final int EPISODE_STEPS = 400;

    private final Constants c;
    private final Variable position;
    private final Variable velocity;

    /**
     * The constants of one car: the motor's push f and the slope's pull k (velocity per step),
     * the speed limit vmax, the goal position, and the standard deviation of the noise added to
     * the velocity per step.
     */
    public record Constants(double force, double gravity, double maxSpeed, double goal, double noise) {
        public Constants {
            require("force", force, 0, Double.MAX_VALUE);
            require("gravity", gravity, 0, Double.MAX_VALUE);
            require("maxSpeed", maxSpeed, 1e-9, Double.MAX_VALUE);
            require("goal", goal, MIN_POSITION, MAX_POSITION);
            require("noise", noise, 0, Double.MAX_VALUE);
        }

        /**
         * Draws, in this order: force U[0.0008, 0.0012), gravity U[0.0022, 0.0028) (the classic
         * 0.001 and 0.0025 in the middle), maxSpeed 0.07 · U[0.9, 1.3), goal U[0.45, 0.55),
         * noise U[0.0001, 0.0004).
         */
        public static Constants draw(SplittableRandom rng) {
            double f = uniform(rng, 0.0008, 0.0012);
            double k = uniform(rng, 0.0022, 0.0028);
            double vmax = 0.07 * uniform(rng, 0.9, 1.3);
            double goal = uniform(rng, 0.45, 0.55);
            double noise = uniform(rng, 0.0001, 0.0004);
            return new Constants(f, k, vmax, goal, noise);
        }

        SortedMap<String, Double> asMap() {
            SortedMap<String, Double> p = new TreeMap<>();
            p.put("force", force);
            p.put("gravity", gravity);
            p.put("max_speed", maxSpeed);
            p.put("goal", goal);
            p.put("noise", noise);
            return p;
        }
    }

    /** The car of {@code seed}: {@link Constants#draw} from {@code new SplittableRandom(seed)}. */
    public static MountainCar of(long seed) {
        return new MountainCar(seed, Constants.draw(new SplittableRandom(seed)));
    }

    /** A car with explicit constants, named after {@code seed}. */
    public MountainCar(long seed, Constants c) {
        super(FAMILY, seed, List.of(Variable.bounded("position", MIN_POSITION, MAX_POSITION),
                Variable.bounded("velocity", -c.maxSpeed, c.maxSpeed)), ACTIONS, c.asMap());
        this.c = c;
        this.position = variables().get(0);
        this.velocity = variables().get(1);
    }

    /** The constants of this car. */
    public Constants constants() {
        return c;
    }

    /**
     * 0.99 a step: a horizon of about a hundred steps, the length of a good pump to the goal, so
     * that shorter routes are worth more.
     */
    @Override
    public double discount() {
        return 0.99;
    }

    /**
     * The same odd count for both variables, so fine that one step of the motor, f, moves the
     * velocity by at least a cell, within [101, 301].
     */
    @Override
    public int[] oracleCells() {
        int n = cellsFor(2 * c.maxSpeed, c.force, 101, 301);
        return new int[] {n, n};
    }

    /** 400 steps: time for a pump from any start (the test's pump policy needs fewer than 300). */
    @Override
    public int episodeLength() {
        return EPISODE_STEPS;
    }

    /** One: the noise on the velocity. */
    @Override
    public int noiseCount() {
        return 1;
    }

    /** True at or past the goal. */
    @Override
    public boolean terminal(double[] state) {
        return state[0] >= c.goal;
    }

    @Override
    public boolean hasTerminalStates() {
        return true;
    }

    /** Uniform over [−1.2, goal) × [−vmax, vmax): two uniforms, position first. */
    @Override
    public void start(SplittableRandom rng, double[] state) {
        state[0] = uniform(rng, MIN_POSITION, c.goal);
        state[1] = velocity.fold(uniform(rng, -c.maxSpeed, c.maxSpeed));
    }

    @Override
    public double transition(double[] state, int action, double[] z, double[] next) {
        checkAction(action);
        if (terminal(state)) {
            next[0] = state[0];
            next[1] = state[1];
            return 0;
        }
        double x = state[0];
        double v = velocity.fold(state[1] + (action - 1) * c.force - c.gravity * Math.cos(3 * x) + c.noise * z[0]);
        double x1 = x + v;
        if (x1 <= MIN_POSITION && v < 0) {
            v = 0;
        }
        next[0] = position.fold(x1);
        next[1] = v;
        return -1;
    }
}
