package io.github.qualmdp.sim.control;

import java.util.List;
import java.util.SortedMap;
import java.util.SplittableRandom;
import java.util.TreeMap;

/**
 * Double integrator: a puck of mass {@code m} on a track [−L, L] with viscous friction
 * {@code c}, pushed by {@code push-left} (force −F_left), {@code none} or {@code push-right}
 * (+F_right), to be brought to rest at a target. The state is {@code position} and
 * {@code velocity} in [−vmax, vmax]. One step holds the force for {@code dt} and integrates
 * m v̇ = F − c v exactly, then adds {@code noise * z} to the velocity (one standard normal per
 * step); the walls are inelastic (a puck clipped at a wall stops). A drawn vmax is a quarter
 * above the fastest a push from rest can make the puck, so the clip at ±vmax seldom binds.
 *
 * <p>Reward R(s, a) = −((x − target)² + wv v² + wf F²) of the state left and the force applied.
 * No state is terminal; starts are uniform over the whole box.
 */
public final class DoubleIntegrator extends ControlSystem {
    /** The family name. */
    public static final String FAMILY = "double-integrator";
    /** Action names in index order: force −F_left, 0, +F_right. */
    public static final List<String> ACTIONS = List.of("push-left", "none", "push-right");
    /** Seconds of the discount's time constant: γ = exp(−dt / 5 s). */
    static final double HORIZON_SECONDS = 5.0;
    /** Seconds of an exploration episode. */
    static final double EPISODE_SECONDS = 10.0;

    private final Constants c;
    private final Variable position;
    private final Variable velocity;

    /**
     * The constants of one puck: the track's half-length L (m), mass (kg), the two push forces
     * (N), friction c (N·s/m, 0 allowed), time step (s), speed limit (m/s), target position (m),
     * the reward weights of v² and F², and the standard deviation of the velocity noise per step
     * (m/s).
     */
    public record Constants(double halfLength, double mass, double pushLeft, double pushRight, double friction,
                            double dt, double maxSpeed, double target, double wVelocity, double wForce,
                            double noise) {
        public Constants {
            require("halfLength", halfLength, 1e-9, Double.MAX_VALUE);
            require("mass", mass, 1e-9, Double.MAX_VALUE);
            require("pushLeft", pushLeft, 0, Double.MAX_VALUE);
            require("pushRight", pushRight, 0, Double.MAX_VALUE);
            require("friction", friction, 0, Double.MAX_VALUE);
            require("dt", dt, 1e-9, 1);
            require("maxSpeed", maxSpeed, 1e-9, Double.MAX_VALUE);
            require("target", target, -halfLength, halfLength);
            require("wVelocity", wVelocity, 0, Double.MAX_VALUE);
            require("wForce", wForce, 0, Double.MAX_VALUE);
            require("noise", noise, 0, Double.MAX_VALUE);
        }

        /**
         * Draws, in this order: halfLength U[1, 2), mass U[0.5, 2), pushLeft and pushRight
         * U[0.5, 1.5) each, friction U[0.2, 0.6), dt U[0.05, 0.1), target U[−L/2, L/2),
         * wVelocity U[0.1, 1), wForce U[0, 0.05), noise U[0.005, 0.02). The speed limit is
         * derived: 1.25 times the lower of the terminal speed F_max / c and the speed of a push
         * across the whole track from rest, √(2 · 2L · F_max / m).
         */
        public static Constants draw(SplittableRandom rng) {
            double half = uniform(rng, 1, 2);
            double m = uniform(rng, 0.5, 2);
            double left = uniform(rng, 0.5, 1.5);
            double right = uniform(rng, 0.5, 1.5);
            double fr = uniform(rng, 0.2, 0.6);
            double dt = uniform(rng, 0.05, 0.1);
            double target = uniform(rng, -half / 2, half / 2);
            double wv = uniform(rng, 0.1, 1);
            double wf = uniform(rng, 0, 0.05);
            double noise = uniform(rng, 0.005, 0.02);
            double fMax = Math.max(left, right);
            double vmax = 1.25 * Math.min(fMax / fr, Math.sqrt(2 * 2 * half * fMax / m));
            return new Constants(half, m, left, right, fr, dt, vmax, target, wv, wf, noise);
        }

        SortedMap<String, Double> asMap() {
            SortedMap<String, Double> p = new TreeMap<>();
            p.put("half_length", halfLength);
            p.put("mass", mass);
            p.put("push_left", pushLeft);
            p.put("push_right", pushRight);
            p.put("friction", friction);
            p.put("dt", dt);
            p.put("max_speed", maxSpeed);
            p.put("target", target);
            p.put("w_velocity", wVelocity);
            p.put("w_force", wForce);
            p.put("noise", noise);
            return p;
        }
    }

    /** The puck of {@code seed}: {@link Constants#draw} from {@code new SplittableRandom(seed)}. */
    public static DoubleIntegrator of(long seed) {
        return new DoubleIntegrator(seed, Constants.draw(new SplittableRandom(seed)));
    }

    /** A puck with explicit constants, named after {@code seed}. */
    public DoubleIntegrator(long seed, Constants c) {
        super(FAMILY, seed, List.of(Variable.bounded("position", -c.halfLength, c.halfLength),
                Variable.bounded("velocity", -c.maxSpeed, c.maxSpeed)), ACTIONS, c.asMap());
        this.c = c;
        this.position = variables().get(0);
        this.velocity = variables().get(1);
    }

    /** The constants of this puck. */
    public Constants constants() {
        return c;
    }

    /**
     * {@code exp(-dt / 5 s)} (0.990 at dt 0.05): the next five seconds, about the time to stop
     * the puck at the target from anywhere, count, whatever the step.
     */
    @Override
    public double discount() {
        return Math.exp(-c.dt / HORIZON_SECONDS);
    }

    /**
     * The same odd count for both variables, so fine that one step of the weaker push,
     * F_min dt / m, moves the velocity by at least a cell, within [101, 301].
     */
    @Override
    public int[] oracleCells() {
        double aMin = Math.min(c.pushLeft, c.pushRight) / c.mass;
        int n = cellsFor(2 * c.maxSpeed, aMin * c.dt, 101, 301);
        return new int[] {n, n};
    }

    /** Ten seconds of steps. */
    @Override
    public int episodeLength() {
        return (int) Math.ceil(EPISODE_SECONDS / c.dt);
    }

    /** One: the noise on the velocity. */
    @Override
    public int noiseCount() {
        return 1;
    }

    /** The force of {@code action}: −F_left, 0, +F_right. */
    public double force(int action) {
        checkAction(action);
        return action == 0 ? -c.pushLeft : action == 1 ? 0 : c.pushRight;
    }

    @Override
    public double transition(double[] state, int action, double[] z, double[] next) {
        double f = force(action);
        double x = state[0];
        double v = state[1];
        double dx = x - c.target;
        double reward = -(dx * dx + c.wVelocity * v * v + c.wForce * f * f);
        double h = c.dt;
        double x1;
        double v1;
        if (c.friction == 0) {
            double a = f / c.mass;
            v1 = v + a * h;
            x1 = x + v * h + 0.5 * a * h * h;
        } else {
            double k = c.friction / c.mass;
            double vInf = f / c.friction;
            double decay = Math.exp(-k * h);
            v1 = vInf + (v - vInf) * decay;
            x1 = x + vInf * h + (v - vInf) * (-Math.expm1(-k * h)) / k;
        }
        v1 = velocity.fold(v1 + c.noise * z[0]);
        if (x1 <= -c.halfLength && v1 < 0 || x1 >= c.halfLength && v1 > 0) {
            v1 = 0;
        }
        next[0] = position.fold(x1);
        next[1] = v1;
        return reward;
    }
}
