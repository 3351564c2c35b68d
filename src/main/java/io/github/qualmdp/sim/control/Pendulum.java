package io.github.qualmdp.sim.control;

import java.util.List;
import java.util.SortedMap;
import java.util.SplittableRandom;
import java.util.TreeMap;

/**
 * Pendulum swing-up: a point mass {@code m} on a massless rod of length {@code l} under gravity
 * {@code g}, with viscous joint friction {@code b} and a motor of torque {@code -u}, 0 or
 * {@code +u} (actions {@code left}, {@code none}, {@code right}). The state is {@code theta}
 * (periodic over [-π, π), 0 upright, π hanging) and {@code theta_dot} (clipped to ±8 rad/s, a
 * speed limit the drawn ranges keep a free swing below: the bottom speed of a fall from upright,
 * 2√(g/l), is at most 7.3 rad/s).
 *
 * <p>Dynamics: θ̈ = (g/l) sin θ − b θ̇ / (m l²) + τ / (m l²), one classical Runge–Kutta step of
 * {@code dt} with the torque held, then {@code noise * z} added to θ̇ (one standard normal per
 * step). The motor is weaker than gravity ({@code u < m g l}), so the pendulum cannot be lifted
 * straight up: it must pump. Reward R(s, a) = −(θ² + wθ̇ θ̇² + wτ τ²) of the state left and the
 * torque applied. No state is terminal; starts are uniform over the whole box.
 */
public final class Pendulum extends ControlSystem {
    /** The family name. */
    public static final String FAMILY = "pendulum";
    /** Action names in index order: torque −u, 0, +u. */
    public static final List<String> ACTIONS = List.of("left", "none", "right");
    /** The speed limit of {@code theta_dot}, rad/s. */
    public static final double MAX_SPEED = 8.0;
    /** Seconds of the discount's time constant: γ = exp(−dt / 5 s). */
    static final double HORIZON_SECONDS = 5.0;
    /** Seconds of an exploration episode. */
    static final double EPISODE_SECONDS = 10.0;

    private final Constants c;
    private final Variable theta;
    private final Variable thetaDot;

    /**
     * The constants of one pendulum: mass (kg), length (m), gravity (m/s²), friction b (N·m·s),
     * time step dt (s), motor torque u (N·m), the reward weights of θ̇² and τ², and the standard
     * deviation of the noise added to θ̇ per step (rad/s).
     */
    public record Constants(double mass, double length, double gravity, double friction, double dt,
                            double torque, double wThetaDot, double wTorque, double noise) {
        public Constants {
            require("mass", mass, 1e-9, Double.MAX_VALUE);
            require("length", length, 1e-9, Double.MAX_VALUE);
            require("gravity", gravity, 0, Double.MAX_VALUE);
            require("friction", friction, 0, Double.MAX_VALUE);
            require("dt", dt, 1e-9, 1);
            require("torque", torque, 0, Double.MAX_VALUE);
            require("wThetaDot", wThetaDot, 0, Double.MAX_VALUE);
            require("wTorque", wTorque, 0, Double.MAX_VALUE);
            require("noise", noise, 0, Double.MAX_VALUE);
        }

        /**
         * Draws, in this order: mass U[0.5, 1.5), length U[0.8, 1.2), gravity U[9, 10.5),
         * friction U[0, 0.05), dt U[0.03, 0.07), torque = U[0.3, 0.7) · m g l (a motor weaker
         * than gravity), wThetaDot U[0.05, 0.2), wTorque U[0.0005, 0.002), noise U[0.01, 0.05).
         */
        public static Constants draw(SplittableRandom rng) {
            double m = uniform(rng, 0.5, 1.5);
            double l = uniform(rng, 0.8, 1.2);
            double g = uniform(rng, 9.0, 10.5);
            double b = uniform(rng, 0, 0.05);
            double dt = uniform(rng, 0.03, 0.07);
            double u = uniform(rng, 0.3, 0.7) * m * g * l;
            double wv = uniform(rng, 0.05, 0.2);
            double wu = uniform(rng, 0.0005, 0.002);
            double noise = uniform(rng, 0.01, 0.05);
            return new Constants(m, l, g, b, dt, u, wv, wu, noise);
        }

        SortedMap<String, Double> asMap() {
            SortedMap<String, Double> p = new TreeMap<>();
            p.put("mass", mass);
            p.put("length", length);
            p.put("gravity", gravity);
            p.put("friction", friction);
            p.put("dt", dt);
            p.put("torque", torque);
            p.put("w_theta_dot", wThetaDot);
            p.put("w_torque", wTorque);
            p.put("noise", noise);
            return p;
        }
    }

    /** The pendulum of {@code seed}: {@link Constants#draw} from {@code new SplittableRandom(seed)}. */
    public static Pendulum of(long seed) {
        return new Pendulum(seed, Constants.draw(new SplittableRandom(seed)));
    }

    /** A pendulum with explicit constants, named after {@code seed}. */
    public Pendulum(long seed, Constants c) {
        super(FAMILY, seed, List.of(Variable.periodic("theta", -Math.PI, Math.PI),
                Variable.bounded("theta_dot", -MAX_SPEED, MAX_SPEED)), ACTIONS, c.asMap());
        this.c = c;
        this.theta = variables().get(0);
        this.thetaDot = variables().get(1);
    }

    /** The constants of this pendulum. */
    public Constants constants() {
        return c;
    }

    /**
     * {@code exp(-dt / 5 s)} (0.990 at dt 0.05): the reward of the next five seconds, about a
     * swing-up, counts, whatever the step.
     */
    @Override
    public double discount() {
        return Math.exp(-c.dt / HORIZON_SECONDS);
    }

    /**
     * The same odd count for both variables, so fine that one step of full torque, u dt / (m l²),
     * moves θ̇ by at least a cell, within [101, 251]: 63,001 cells at most.
     */
    @Override
    public int[] oracleCells() {
        int n = cellsFor(2 * MAX_SPEED, c.torque * c.dt / (c.mass * c.length * c.length), 101, 251);
        return new int[] {n, n};
    }

    /** Ten seconds of steps: time for several swings of pumping. */
    @Override
    public int episodeLength() {
        return (int) Math.ceil(EPISODE_SECONDS / c.dt);
    }

    /** One: the noise on θ̇. */
    @Override
    public int noiseCount() {
        return 1;
    }

    /** The torque of {@code action}: −u, 0, +u. */
    public double torque(int action) {
        checkAction(action);
        return (action - 1) * c.torque;
    }

    @Override
    public double transition(double[] state, int action, double[] z, double[] next) {
        double tau = torque(action);
        double th = state[0];
        double w = state[1];
        double reward = -(th * th + c.wThetaDot * w * w + c.wTorque * tau * tau);
        double h = c.dt;
        double a1 = acceleration(th, w, tau);
        double w2 = w + h / 2 * a1;
        double a2 = acceleration(th + h / 2 * w, w2, tau);
        double w3 = w + h / 2 * a2;
        double a3 = acceleration(th + h / 2 * w2, w3, tau);
        double w4 = w + h * a3;
        double a4 = acceleration(th + h * w3, w4, tau);
        next[0] = theta.fold(th + h / 6 * (w + 2 * w2 + 2 * w3 + w4));
        next[1] = thetaDot.fold(w + h / 6 * (a1 + 2 * a2 + 2 * a3 + a4) + c.noise * z[0]);
        return reward;
    }

    /** θ̈ at angle {@code th}, speed {@code w} and torque {@code tau}. */
    double acceleration(double th, double w, double tau) {
        double inertia = c.mass * c.length * c.length;
        return c.gravity / c.length * Math.sin(th) + (tau - c.friction * w) / inertia;
    }
}
