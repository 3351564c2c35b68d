package io.github.qualmdp.sim;

import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionSchema;

import java.util.List;
import java.util.SplittableRandom;

/** A test fixture: a damped pendulum driven by three torques (0 = upright); its motion follows its state. */
public record TestPendulum() implements DynamicSystem {
    @Override
    public String name() {
        return "pendulum";
    }

    @Override
    public List<Variable> variables() {
        return List.of(Variable.periodic("theta", -Math.PI, Math.PI), Variable.bounded("theta_dot", -8, 8));
    }

    @Override
    public TransitionSchema schema() {
        return new TransitionSchema(List.of(StateVariable.numeric("theta"), StateVariable.numeric("theta_dot")),
                List.of("left", "none", "right"));
    }

    @Override
    public double discount() {
        return 0.99;
    }

    @Override
    public void start(SplittableRandom rng, double[] s) {
        s[0] = -Math.PI + 2 * Math.PI * rng.nextDouble();
        s[1] = -8 + 16 * rng.nextDouble();
    }

    @Override
    public double step(double[] s, int a, SplittableRandom rng, double[] next) {
        double u = 2.0 * (a - 1);
        double w = Math.max(-8, Math.min(8, s[1] + 0.05 * (9.8 * Math.sin(s[0]) - 0.1 * s[1] + u
                + 0.1 * rng.nextGaussian())));
        next[0] = variables().get(0).fold(s[0] + 0.05 * w);
        next[1] = w;
        return -(s[0] * s[0] + 0.1 * s[1] * s[1]);
    }
}
