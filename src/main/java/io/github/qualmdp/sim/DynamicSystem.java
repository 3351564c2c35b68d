package io.github.qualmdp.sim;

import io.github.qualmdp.data.TransitionSchema;

import java.util.List;
import java.util.SplittableRandom;

/**
 * The seam every simulated system passes through (docs/architecture.md §2b): its state,
 * its actions, its dynamics, its reward, which states end an episode, where episodes start, and
 * the grid its oracle solves on. Exploration ({@link Explorer}), the oracle, the evaluation and
 * {@code compare --generated} take a system through this interface only; the robot world is one
 * implementation ({@link RobotSystem}); control tasks are others.
 *
 * <p>A state is the vector of the system's continuous {@link #variables()}, in their order. What a
 * policy sees is {@link #observe}: the state's values in {@link #schema()} order (the continuous
 * variables first, then any nominal sensor as its value's index). Every random draw of
 * {@link #start} and {@link #step} comes from the generator passed in, in a documented order, so a
 * system, a seed and a policy give the same trajectory. Implementations are immutable and
 * thread-safe.
 */
public interface DynamicSystem {
    /** The system's name (a file-name-safe label: the run folder and the oracle cache use it). */
    String name();

    /** The continuous state variables, with their bounds and periods, in state order. */
    List<Variable> variables();

    /** The observed schema: the variables of {@link #observe} and the action names. */
    TransitionSchema schema();

    /** The discount a run uses unless told otherwise (chosen for the system's time step). */
    double discount();

    /** Draws a start state of an episode from {@code rng} into {@code state}. */
    void start(SplittableRandom rng, double[] state);

    /**
     * One time step: applies {@code action} in {@code state}, draws any noise from {@code rng},
     * writes the next state to {@code next} (which may not alias {@code state}) and returns the
     * reward of the transition, R(state, action).
     */
    double step(double[] state, int action, SplittableRandom rng, double[] next);

    /** True when {@code state} ends the episode: it is absorbing, and no reward follows it. */
    default boolean terminal(double[] state) {
        return false;
    }

    /** True when no state of this system is terminal, so episodes end by their length alone. */
    default boolean hasTerminalStates() {
        return false;
    }

    /** The observation of {@code state} in {@link #schema()} order, written to {@code out}. */
    default void observe(double[] state, double[] out) {
        System.arraycopy(state, 0, out, 0, state.length);
    }

    /** Number of continuous state variables. */
    default int dimensions() {
        return variables().size();
    }

    /**
     * A continuous state variable: its name, the closed interval of its values and, for an angle,
     * its period ({@code periodic}: the values {@code lo} and {@code hi} are the same state and a
     * move past one re-enters at the other).
     */
    record Variable(String name, double lo, double hi, boolean periodic) {
        public Variable {
            if (name == null || name.isBlank()) {
                throw new IllegalArgumentException("a state variable needs a name");
            }
            if (!(lo < hi) || !Double.isFinite(lo) || !Double.isFinite(hi)) {
                throw new IllegalArgumentException("variable " + name + ": bounds [" + lo + ", " + hi
                        + "] must be finite with lo < hi");
            }
        }

        /** A bounded, non-periodic variable. */
        public static Variable bounded(String name, double lo, double hi) {
            return new Variable(name, lo, hi, false);
        }

        /** A periodic variable of period {@code hi - lo}. */
        public static Variable periodic(String name, double lo, double hi) {
            return new Variable(name, lo, hi, true);
        }

        /** {@code hi - lo}. */
        public double range() {
            return hi - lo;
        }

        /** {@code v} wrapped into [lo, hi) when periodic, else clipped to [lo, hi]. */
        public double fold(double v) {
            if (periodic) {
                double r = range();
                double w = v - r * Math.floor((v - lo) / r);
                return w >= hi ? lo : w;
            }
            return v < lo ? lo : v > hi ? hi : v;
        }
    }
}
