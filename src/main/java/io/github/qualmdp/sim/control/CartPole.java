package io.github.qualmdp.sim.control;

import java.util.List;
import java.util.SortedMap;
import java.util.SplittableRandom;
import java.util.TreeMap;

/**
 * Cart-pole, a continuing keep-up task: a cart of mass M on a track [−2.4, 2.4] m carries a
 * uniform pole of mass m and half-length l on a joint; actions {@code left} and {@code right}
 * push the cart with −F and +F. The state is {@code x}, {@code x_dot} (clipped to ±3 m/s, the
 * motor's top speed), {@code theta} (periodic over [−π, π), 0 upright, positive toward +x) and
 * {@code theta_dot} (clipped to ±10 rad/s; the pole falling from upright passes the bottom at
 * most at 9.3 rad/s over the drawn ranges).
 *
 * <p>Dynamics: the standard cart-pole equations (Barto, Sutton and Anderson 1983; Florian 2007),
 * the Euler–Lagrange equations of this cart and pole, with viscous track friction c (the cart
 * feels F − c ẋ; Coulomb friction's sign switch at ẋ = 0 would make a step discontinuous) and
 * viscous joint friction μ (a torque −μ θ̇ on the pole): with p = (F − c ẋ + m l θ̇² sin θ) / (M + m),
 * θ̈ = (g sin θ − p cos θ − μ θ̇ / (m l)) / (l (4/3 − m cos² θ / (M + m))) and
 * ẍ = p − m l θ̈ cos θ / (M + m); g = 9.8 m/s². One classical Runge–Kutta step of {@code dt} with
 * the force held, then noise on ẋ and on θ̇ (two standard normals per step, in that order). At a
 * track end the cart stops (ẋ zeroed when moving outward) and the pole keeps its angular
 * momentum about the joint, so θ̇ gains 3 ẋ cos θ / (4 l).
 *
 * <p>Reward R(s, a) = 1 when the state left has |θ| &lt; 0.21 rad and |x| &lt; 0.8 · 2.4 m, else 0.
 * No state is terminal. Starts are near upright: x U[−1.2, 1.2), ẋ U[−0.5, 0.5),
 * θ U[−0.15, 0.15), θ̇ U[−0.5, 0.5), four uniforms in that order, because the task is to keep
 * the pole up (starts over a full rotation would make it a swing-up).
 */
public final class CartPole extends ControlSystem {
    /** The family name. */
    public static final String FAMILY = "cart-pole";
    /** Action names in index order: force −F, +F. */
    public static final List<String> ACTIONS = List.of("left", "right");
    /** Gravity, m/s². */
    public static final double GRAVITY = 9.8;
    /** Half the track, m: the cart's x lies in [−TRACK, TRACK]. */
    public static final double TRACK = 2.4;
    /** Speed limit of the cart, m/s. */
    public static final double MAX_CART_SPEED = 3.0;
    /** Speed limit of the pole, rad/s. */
    public static final double MAX_POLE_SPEED = 10.0;
    /** The angle below which the pole counts as up, rad. */
    public static final double UP_ANGLE = 0.21;
    /** The fraction of the track within which the cart counts as on it. */
    public static final double ON_TRACK = 0.8;
    /** Seconds of the discount's time constant: γ = exp(−dt / 2 s). */
    static final double HORIZON_SECONDS = 2.0;
    /** Seconds of an exploration episode. */
    static final double EPISODE_SECONDS = 5.0;

    private final Constants c;

    /**
     * The constants of one cart-pole: cart and pole masses (kg), the pole's half-length (m), the
     * push force (N), track and joint friction (N·s/m, N·m·s), time step (s), and the standard
     * deviations of the noise on ẋ (m/s) and θ̇ (rad/s) per step.
     */
    public record Constants(double cartMass, double poleMass, double halfLength, double force,
                            double cartFriction, double poleFriction, double dt, double noiseCart,
                            double noisePole) {
        public Constants {
            require("cartMass", cartMass, 1e-9, Double.MAX_VALUE);
            require("poleMass", poleMass, 1e-9, Double.MAX_VALUE);
            require("halfLength", halfLength, 1e-9, Double.MAX_VALUE);
            require("force", force, 0, Double.MAX_VALUE);
            require("cartFriction", cartFriction, 0, Double.MAX_VALUE);
            require("poleFriction", poleFriction, 0, Double.MAX_VALUE);
            require("dt", dt, 1e-9, 1);
            require("noiseCart", noiseCart, 0, Double.MAX_VALUE);
            require("noisePole", noisePole, 0, Double.MAX_VALUE);
        }

        /**
         * Draws, in this order: cartMass U[0.8, 1.2), poleMass U[0.05, 0.2), halfLength
         * U[0.4, 0.6), force U[8, 12), cartFriction U[0, 0.1), poleFriction U[0, 0.002), dt
         * U[0.02, 0.04), noiseCart U[0.002, 0.01), noisePole U[0.005, 0.02) (the classic 1, 0.1,
         * 0.5, 10 N and 0.02 s at or near the middle).
         */
        public static Constants draw(SplittableRandom rng) {
            double cart = uniform(rng, 0.8, 1.2);
            double pole = uniform(rng, 0.05, 0.2);
            double half = uniform(rng, 0.4, 0.6);
            double f = uniform(rng, 8, 12);
            double fc = uniform(rng, 0, 0.1);
            double fp = uniform(rng, 0, 0.002);
            double dt = uniform(rng, 0.02, 0.04);
            double nc = uniform(rng, 0.002, 0.01);
            double np = uniform(rng, 0.005, 0.02);
            return new Constants(cart, pole, half, f, fc, fp, dt, nc, np);
        }

        SortedMap<String, Double> asMap() {
            SortedMap<String, Double> p = new TreeMap<>();
            p.put("cart_mass", cartMass);
            p.put("pole_mass", poleMass);
            p.put("half_length", halfLength);
            p.put("force", force);
            p.put("cart_friction", cartFriction);
            p.put("pole_friction", poleFriction);
            p.put("dt", dt);
            p.put("noise_cart", noiseCart);
            p.put("noise_pole", noisePole);
            return p;
        }
    }

    /** The cart-pole of {@code seed}: {@link Constants#draw} from {@code new SplittableRandom(seed)}. */
    public static CartPole of(long seed) {
        return new CartPole(seed, Constants.draw(new SplittableRandom(seed)));
    }

    /** A cart-pole with explicit constants, named after {@code seed}. */
    public CartPole(long seed, Constants c) {
        super(FAMILY, seed, List.of(Variable.bounded("x", -TRACK, TRACK),
                Variable.bounded("x_dot", -MAX_CART_SPEED, MAX_CART_SPEED),
                Variable.periodic("theta", -Math.PI, Math.PI),
                Variable.bounded("theta_dot", -MAX_POLE_SPEED, MAX_POLE_SPEED)), ACTIONS, c.asMap());
        this.c = c;
    }

    /** The constants of this cart-pole. */
    public Constants constants() {
        return c;
    }

    /**
     * {@code exp(-dt / 2 s)} (0.990 at dt 0.02): two seconds see both a fall (under a second) and
     * the cart's run toward a track end coming, whatever the step.
     */
    @Override
    public double discount() {
        return Math.exp(-c.dt / HORIZON_SECONDS);
    }

    /**
     * 15 × 15 × 81 × 65 = 1,184,625 cells, most on the pole: a θ cell of 0.078 rad puts five
     * across the up band, a θ̇ cell of 0.31 rad/s is about what one step of force changes at the
     * top; the cart's x (0.32 m) and ẋ (0.4 m/s) cells only have to see it drift to an end.
     */
    @Override
    public int[] oracleCells() {
        return new int[] {15, 15, 81, 65};
    }

    /** Five seconds of steps: a fall and a few swings, so most exploration stays near upright. */
    @Override
    public int episodeLength() {
        return (int) Math.ceil(EPISODE_SECONDS / c.dt);
    }

    /** Two: the noise on ẋ, then on θ̇. */
    @Override
    public int noiseCount() {
        return 2;
    }

    /** The force of {@code action}: −F, +F. */
    public double force(int action) {
        checkAction(action);
        return action == 0 ? -c.force : c.force;
    }

    /** Near upright, as the class says: x, ẋ, θ, θ̇ uniform in their start ranges, in that order. */
    @Override
    public void start(SplittableRandom rng, double[] state) {
        state[0] = uniform(rng, -0.5 * TRACK, 0.5 * TRACK);
        state[1] = uniform(rng, -0.5, 0.5);
        state[2] = uniform(rng, -0.15, 0.15);
        state[3] = uniform(rng, -0.5, 0.5);
    }

    @Override
    public double transition(double[] state, int action, double[] z, double[] next) {
        double f = force(action);
        double reward = Math.abs(state[2]) < UP_ANGLE && Math.abs(state[0]) < ON_TRACK * TRACK ? 1 : 0;
        double[] k1 = derivative(state, f);
        double[] k2 = derivative(offset(state, k1, c.dt / 2), f);
        double[] k3 = derivative(offset(state, k2, c.dt / 2), f);
        double[] k4 = derivative(offset(state, k3, c.dt), f);
        double[] s = new double[4];
        for (int i = 0; i < 4; i++) {
            s[i] = state[i] + c.dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
        }
        List<Variable> vars = variables();
        double x = s[0];
        double xDot = vars.get(1).fold(s[1] + c.noiseCart * z[0]);
        double th = vars.get(2).fold(s[2]);
        double thDot = s[3] + c.noisePole * z[1];
        if (x <= -TRACK && xDot < 0 || x >= TRACK && xDot > 0) {
            thDot += 3 * xDot * Math.cos(th) / (4 * c.halfLength);
            xDot = 0;
        }
        next[0] = vars.get(0).fold(x);
        next[1] = xDot;
        next[2] = th;
        next[3] = vars.get(3).fold(thDot);
        return reward;
    }

    /** d/dt of (x, ẋ, θ, θ̇) under force {@code f}. */
    double[] derivative(double[] s, double f) {
        double total = c.cartMass + c.poleMass;
        double ml = c.poleMass * c.halfLength;
        double sin = Math.sin(s[2]);
        double cos = Math.cos(s[2]);
        double p = (f - c.cartFriction * s[1] + ml * s[3] * s[3] * sin) / total;
        double thAcc = (GRAVITY * sin - p * cos - c.poleFriction * s[3] / ml)
                / (c.halfLength * (4.0 / 3.0 - c.poleMass * cos * cos / total));
        double xAcc = p - ml * thAcc * cos / total;
        return new double[] {s[1], xAcc, s[3], thAcc};
    }

    private static double[] offset(double[] s, double[] d, double h) {
        double[] out = new double[s.length];
        for (int i = 0; i < s.length; i++) {
            out[i] = s[i] + h * d[i];
        }
        return out;
    }
}
