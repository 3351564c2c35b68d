package io.github.qualmdp.sim.control;

import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.sim.DynamicSystem;

import java.util.Collections;
import java.util.List;
import java.util.Objects;
import java.util.SortedMap;
import java.util.SplittableRandom;
import java.util.TreeMap;

/**
 * A control task behind the {@link DynamicSystem} seam: a family's dynamics with the constants one
 * seed drew ({@link ControlFamilies}), plus what a run needs around them, the grid its oracle
 * solves on, the length of an exploration episode and the parameters for a report.
 *
 * <p>A step is a pure function of the state, the action and {@link #noiseCount()} standard
 * normals ({@link #transition}); {@link #step} draws those normals from the generator by
 * Box–Muller, two uniforms each, so every step draws exactly {@code 2 * noiseCount()} uniforms
 * whatever the state, and an oracle can integrate over the noise itself. A periodic variable of
 * the next state is wrapped into [lo, hi) and a bounded one clipped into [lo, hi]
 * ({@link DynamicSystem.Variable#fold}). A start draws {@link #dimensions()} uniforms. Instances
 * are immutable and thread-safe.
 */
public abstract class ControlSystem implements DynamicSystem {
    private final String family;
    private final long seed;
    private final List<Variable> variables;
    private final TransitionSchema schema;
    private final SortedMap<String, Double> parameters;

    /**
     * A system of {@code family} drawn from {@code seed}, with its state variables, its action
     * names in index order and its parameters (name to value).
     */
    protected ControlSystem(String family, long seed, List<Variable> variables, List<String> actions,
                            SortedMap<String, Double> parameters) {
        this.family = Objects.requireNonNull(family, "family");
        this.seed = seed;
        this.variables = List.copyOf(variables);
        this.schema = new TransitionSchema(
                this.variables.stream().map(v -> StateVariable.numeric(v.name())).toList(), actions);
        this.parameters = Collections.unmodifiableSortedMap(new TreeMap<>(parameters));
    }

    /** {@code <family>-<seed>}, e.g. {@code pendulum-17}: a file-name-safe label. */
    @Override
    public final String name() {
        return family + "-" + seed;
    }

    /** The family's name, e.g. {@code pendulum}. */
    public final String family() {
        return family;
    }

    /** The seed the parameters were drawn from. */
    public final long seed() {
        return seed;
    }

    @Override
    public final List<Variable> variables() {
        return variables;
    }

    /** The state variables as numeric columns, in state order, and the action names. */
    @Override
    public final TransitionSchema schema() {
        return schema;
    }

    /** The parameters of this system (drawn, or derived from drawn ones), by name; unmodifiable. */
    public final SortedMap<String, Double> parameters() {
        return parameters;
    }

    /**
     * Cells per variable, in state order, of the grid on which value iteration on the true
     * dynamics is fine enough to serve as the oracle.
     */
    public abstract int[] oracleCells();

    /** The length in steps of an exploration episode (random actions from a start). */
    public abstract int episodeLength();

    /** The number of standard normals one step uses ({@link #transition}). */
    public abstract int noiseCount();

    /**
     * The step as a pure function: applies {@code action} in {@code state} with the standard
     * normals {@code z} (length {@link #noiseCount()}), writes the next state to {@code next} (not
     * aliasing {@code state}) and returns R(state, action).
     */
    public abstract double transition(double[] state, int action, double[] z, double[] next);

    /**
     * Draws {@link #noiseCount()} standard normals (two uniforms each, whatever the state) and
     * applies {@link #transition}.
     */
    @Override
    public final double step(double[] state, int action, SplittableRandom rng, double[] next) {
        double[] z = new double[noiseCount()];
        for (int i = 0; i < z.length; i++) {
            z[i] = standardNormal(rng);
        }
        return transition(state, action, z, next);
    }

    /**
     * A start uniform over the whole box of the variables, one uniform per variable in state
     * order; a family whose task needs other starts overrides this and says so.
     */
    @Override
    public void start(SplittableRandom rng, double[] state) {
        for (int i = 0; i < variables.size(); i++) {
            Variable v = variables.get(i);
            state[i] = v.fold(v.lo() + rng.nextDouble() * v.range());
        }
    }

    @Override
    public String toString() {
        return name() + parameters;
    }

    /** Throws unless {@code action} indexes an action of the schema. */
    protected final void checkAction(int action) {
        if (action < 0 || action >= schema.actions().size()) {
            throw new IllegalArgumentException(name() + ": action " + action + " is not one of "
                    + schema.actions());
        }
    }

    /** A standard normal by Box–Muller from exactly two uniforms of {@code rng}. */
    static double standardNormal(SplittableRandom rng) {
        double u1 = rng.nextDouble();
        double u2 = rng.nextDouble();
        return Math.sqrt(-2 * Math.log1p(-u1)) * Math.cos(2 * Math.PI * u2);
    }

    /**
     * An odd number of cells (so that the middle of the range is a cell centre) over
     * {@code range} with a cell no wider than {@code perStep}, the change one step makes, held
     * within [{@code min}, {@code max}] (both odd).
     */
    static int cellsFor(double range, double perStep, int min, int max) {
        double want = Math.ceil(range / perStep);
        int n = want >= max ? max : (int) want;
        n |= 1;
        return Math.max(min, Math.min(max, n));
    }

    /** A uniform draw from [lo, hi). */
    static double uniform(SplittableRandom rng, double lo, double hi) {
        return lo + rng.nextDouble() * (hi - lo);
    }

    /** Throws unless {@code v} is finite and within [lo, hi]. */
    static double require(String name, double v, double lo, double hi) {
        if (!(v >= lo && v <= hi)) {
            throw new IllegalArgumentException(name + " = " + v + " must be in [" + lo + ", " + hi + "]");
        }
        return v;
    }
}
