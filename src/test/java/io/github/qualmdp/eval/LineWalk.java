package io.github.qualmdp.eval;

import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.sim.DynamicSystem;

import java.util.List;
import java.util.SplittableRandom;

/**
 * A test system with a closed-form optimum: a point on a line of length 10 (a ring when
 * {@code periodic}) moved by {@code left}/{@code right} one unit a step (plus uniform noise of
 * ±{@code noise}), the goal {@code [goalLo, goalHi)} terminal, reward −1 a step.
 */
record LineWalk(boolean periodic, double goalLo, double goalHi, double noise) implements DynamicSystem {
    @Override
    public String name() {
        return "line-walk";
    }

    @Override
    public List<Variable> variables() {
        return List.of(periodic ? Variable.periodic("x", 0, 10) : Variable.bounded("x", 0, 10));
    }

    @Override
    public TransitionSchema schema() {
        return new TransitionSchema(List.of(StateVariable.numeric("x")), List.of("left", "right"));
    }

    @Override
    public double discount() {
        return 0.9;
    }

    @Override
    public void start(SplittableRandom rng, double[] state) {
        state[0] = 10 * rng.nextDouble();
    }

    @Override
    public double step(double[] state, int action, SplittableRandom rng, double[] next) {
        double u = noise * (2 * rng.nextDouble() - 1);
        next[0] = variables().get(0).fold(state[0] + (action == 0 ? -1 : 1) + u);
        return -1;
    }

    @Override
    public boolean terminal(double[] state) {
        return state[0] >= goalLo && state[0] < goalHi;
    }

    @Override
    public boolean hasTerminalStates() {
        return true;
    }
}
