package io.github.qualmdp.eval;

import io.github.qualmdp.sim.DynamicSystem;
import io.github.qualmdp.sim.RobotSystem;
import io.github.qualmdp.sim.World;

import java.util.Arrays;
import java.util.SplittableRandom;
import java.util.stream.IntStream;

/**
 * Scores controllers in a simulated {@link DynamicSystem} with common random numbers
 * (docs/architecture.md §2): every controller is run from the same start states, drawn from the system's start
 * distribution (the robot world's: uniform over the free area), and episode {@code i} draws its
 * dynamics from the same random stream whatever the controller does, so differences in return come
 * from the decisions alone. The return of an episode is {@code Σ γ^t r_t} over a horizon {@code H}
 * with {@code γ^H < 1e-3}, {@code r_t} the reward of step t, R(s_t, a_t) (the robot world's: that
 * of the position left); an episode that reaches a terminal state ends there (absorbing, no reward
 * after). Results depend only on the system, the options and the controller.
 */
public final class Evaluator {
    private final DynamicSystem system;
    private final double gamma;
    private final int horizon;
    private final double[][] starts;
    private final long[] episodeSeeds;

    /** Evaluation settings: the number of episodes and the seed of starts and streams. */
    public record Options(int episodes, long seed) {
        public Options {
            if (episodes < 1) {
                throw new IllegalArgumentException("episodes must be >= 1, got " + episodes);
            }
        }

        /** 1,000 episodes from seed 12345. */
        public static Options defaults() {
            return new Options(1000, 12345L);
        }
    }

    /** An evaluator in the robot world {@code world}. */
    public Evaluator(World world, double gamma, Options options) {
        this(new RobotSystem(world), gamma, options);
    }

    /** An evaluator in {@code system}: {@code options.episodes()} starts drawn from its start distribution. */
    public Evaluator(DynamicSystem system, double gamma, Options options) {
        this(system, gamma, options.episodes(), new SplittableRandom(options.seed()), null);
    }

    /**
     * Episode {@code i} starts at {@code given[i]}, or with {@code given} null at a start drawn
     * from a stream split off {@code master}; its dynamics stream's seed is {@code master}'s next.
     */
    private Evaluator(DynamicSystem system, double gamma, int episodes, SplittableRandom master, double[][] given) {
        io.github.qualmdp.mdp.Discount.check("discount", gamma);
        this.system = system;
        this.gamma = gamma;
        this.horizon = horizon(gamma);
        SplittableRandom startRng = given == null ? master.split() : null;
        int d = system.dimensions();
        starts = new double[episodes][];
        episodeSeeds = new long[episodes];
        for (int i = 0; i < episodes; i++) {
            if (given == null) {
                starts[i] = new double[d];
                system.start(startRng, starts[i]);
            } else {
                starts[i] = given[i].clone();
            }
            episodeSeeds[i] = master.nextLong();
        }
    }

    /**
     * An evaluator whose episode {@code i} starts at {@code starts[i]} (free positions, at least
     * one), its random stream drawn from {@code seed}.
     */
    public static Evaluator atStarts(World world, double gamma, double[][] starts, long seed) {
        if (starts.length == 0) {
            throw new IllegalArgumentException("no start");
        }
        for (int i = 0; i < starts.length; i++) {
            if (starts[i].length != 2 || !world.isFree(starts[i][0], starts[i][1])) {
                throw new IllegalArgumentException("start " + i + " is not a free position: "
                        + Arrays.toString(starts[i]));
            }
        }
        return new Evaluator(new RobotSystem(world), gamma, starts.length, new SplittableRandom(seed), starts);
    }

    /** The smallest H with {@code γ^H < 1e-3}. */
    public static int horizon(double gamma) {
        return (int) Math.floor(Math.log(1e-3) / Math.log(gamma)) + 1;
    }

    public int horizon() {
        return horizon;
    }

    public int episodes() {
        return starts.length;
    }

    /** Mean discounted return of {@code controller}, which must be safe to call from several threads. */
    public Returns evaluate(Controller controller) {
        return Returns.of(returns(controller));
    }

    /** The discounted return of every episode of {@code controller}, in episode order (thread-safe controller). */
    public double[] returns(Controller controller) {
        return IntStream.range(0, starts.length).parallel().mapToDouble(i -> episode(i, controller)).toArray();
    }

    /** Mean discounted return of the uniformly random controller (its own per-episode stream). */
    public Returns evaluateRandom() {
        int actions = system.schema().actions().size();
        double[] r = IntStream.range(0, starts.length).parallel().mapToDouble(i -> {
            SplittableRandom act = new SplittableRandom(episodeSeeds[i] ^ 0x9E3779B97F4A7C15L);
            return episode(i, s -> act.nextInt(actions));
        }).toArray();
        return Returns.of(r);
    }

    private double episode(int i, Controller controller) {
        SplittableRandom dyn = new SplittableRandom(episodeSeeds[i]);
        double[] state = starts[i].clone();
        double[] next = new double[state.length];
        double[] obs = new double[system.schema().size()];
        double ret = 0;
        double disc = 1;
        for (int t = 0; t < horizon && !system.terminal(state); t++) {
            system.observe(state, obs);
            ret += disc * system.step(state, controller.act(obs), dyn, next);
            double[] swap = state;
            state = next;
            next = swap;
            disc *= gamma;
        }
        return ret;
    }
}
