package io.github.qualmdp.mdp;

import java.util.List;

/**
 * A way of solving a {@link FactoredMdp}: its values and their greedy policy as a {@link Solution},
 * under {@link ValueIterationOptions} (γ, ε, the iteration cap and, for value iteration, the sweep
 * and the threads). The three solvers of this package are its implementations, and they agree: the
 * same semantics (R the reward of the state being left), the same stopping rule for the two value
 * iterations and the same tie-break (lowest action index within 1e-12·max(1,|Q|) of the best).
 *
 * <ul>
 * <li>{@link #VALUE_ITERATION}: {@link ValueIteration} on the stacked CSR form
 *     ({@link FlatMdp#fromFactored}), the pipeline's solver;</li>
 * <li>{@link #FACTORED_VALUE_ITERATION}: {@link FactoredValueIteration}, through the DBN factors
 *     without a flat matrix, an independent check for small models;</li>
 * <li>{@link #POLICY_ITERATION}: {@link PolicyIteration} on the flat form, the exact reference.</li>
 * </ul>
 *
 * <p>A caller that needs the flat matrix itself (its non-zeros, or an oracle grid built row by row)
 * calls {@link ValueIteration#solve(FlatMdp, ValueIterationOptions)} directly.
 */
public interface Solver {
    /** Flat value iteration: {@link ValueIteration} on {@link FlatMdp#fromFactored}. */
    Solver VALUE_ITERATION = new Named("flat value iteration",
            (mdp, options) -> ValueIteration.solve(FlatMdp.fromFactored(mdp), options));

    /** Value iteration through the DBN factors: {@link FactoredValueIteration}. */
    Solver FACTORED_VALUE_ITERATION = new Named("factored value iteration", FactoredValueIteration::solve);

    /** Policy iteration on the flat form: {@link PolicyIteration} on {@link FlatMdp#fromFactored}. */
    Solver POLICY_ITERATION = new Named("policy iteration",
            (mdp, options) -> PolicyIteration.solve(FlatMdp.fromFactored(mdp), options));

    /** The three solvers, in the order above. */
    List<Solver> ALL = List.of(VALUE_ITERATION, FACTORED_VALUE_ITERATION, POLICY_ITERATION);

    /** A short readable name ("flat value iteration"). */
    String name();

    /** Solves {@code mdp} with {@code options}. */
    Solution solve(FactoredMdp mdp, ValueIterationOptions options);

    /** The implementation of the constants: a name and a solving function. */
    record Named(String name, Function function) implements Solver {
        /** The solving function of a {@link Named} solver. */
        @FunctionalInterface
        public interface Function {
            /** Solves {@code mdp} with {@code options}. */
            Solution apply(FactoredMdp mdp, ValueIterationOptions options);
        }

        @Override
        public Solution solve(FactoredMdp mdp, ValueIterationOptions options) {
            return function.apply(mdp, options);
        }

        @Override
        public String toString() {
            return name;
        }
    }
}
