/**
 * Factored and flat (sparse) MDPs, value iteration (Jacobi and Gauss-Seidel) and policy iteration, and the policies they return.
 *
 * <p>{@link io.github.qualmdp.mdp.FactoredMdp} holds the learned model (factors, one DBN per
 * action, a reward per state); {@link io.github.qualmdp.mdp.FlatMdp} its stacked-CSR form (or an
 * oracle grid built row by row). Flat state index: mixed radix over the factors, last factor
 * fastest. Semantics: V(s) = R(s) + γ max<sub>a</sub> Σ P(s'|s,a) V(s') with R the reward of the
 * state being left. Solvers: {@link io.github.qualmdp.mdp.ValueIteration} (flat, threaded Jacobi
 * or Gauss–Seidel), {@link io.github.qualmdp.mdp.FactoredValueIteration} (through the DBN
 * factors, no flat matrix) and {@link io.github.qualmdp.mdp.PolicyIteration}, the three behind one
 * interface, {@link io.github.qualmdp.mdp.Solver}; all return a
 * {@link io.github.qualmdp.mdp.Solution} with the same tie-break (lowest action index within
 * 1e-12·max(1,|Q|) of the best).
 */
package io.github.qualmdp.mdp;
