/**
 * Refinement of q-states after a first solution (the paper's future work, §7): a refined model
 * splits the q-states of a learned qualitative MDP where the exploration data say it matters,
 * re-learns the DBNs and the policy, and repeats until a stopping rule holds. Uses the
 * exploration data and the current solution only (no oracle, no simulator). Every split keeps
 * the q-states boxes of {@code <=}/{@code >} constraints, so the refined model is an ordinary
 * {@link io.github.qualmdp.learn.LearnedModel} that {@code act}, {@code model.json} and the
 * exports read as any other; each split is recorded with the reason it was made
 * ({@link io.github.qualmdp.refine.Split}).
 */
package io.github.qualmdp.refine;
