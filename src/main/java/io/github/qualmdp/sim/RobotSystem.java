package io.github.qualmdp.sim;

import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.scenario.Area;

import java.util.List;
import java.util.Objects;
import java.util.SplittableRandom;

/**
 * The robot world of a scenario as a {@link DynamicSystem}: the state is the position
 * {@code (x, y)} over the scenario's area, the reward of a transition that of the position it
 * leaves, a start a free position drawn uniformly, and a step {@link World#move} (drawing u, zx,
 * zy from the generator, in that order). No state is terminal. It draws exactly what the robot
 * world's own code draws, so exploration and evaluation through the seam are the robot's, bit for
 * bit.
 */
public final class RobotSystem implements DynamicSystem {
    private final World world;
    private final List<Variable> variables;

    public RobotSystem(World world) {
        this.world = Objects.requireNonNull(world, "world");
        Area a = world.scenario().area();
        variables = List.of(Variable.bounded("x", a.xMin(), a.xMax()), Variable.bounded("y", a.yMin(), a.yMax()));
    }

    /** The robot world behind this system. */
    public World world() {
        return world;
    }

    @Override
    public String name() {
        return world.scenario().name();
    }

    @Override
    public List<Variable> variables() {
        return variables;
    }

    @Override
    public TransitionSchema schema() {
        return world.schema();
    }

    @Override
    public double discount() {
        return world.scenario().discount();
    }

    @Override
    public void start(SplittableRandom rng, double[] state) {
        world.randomFreePosition(rng, state);
    }

    @Override
    public double step(double[] state, int action, SplittableRandom rng, double[] next) {
        double r = world.reward(state[0], state[1]);
        world.move(state[0], state[1], action, rng, next);
        return r;
    }

    @Override
    public void observe(double[] state, double[] out) {
        world.observe(state[0], state[1], out);
    }
}
