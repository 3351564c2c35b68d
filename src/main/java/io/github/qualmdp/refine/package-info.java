/**
 * Refinement of q-states (the paper's future work, §7): a refined model splits the q-states of a
 * learned qualitative MDP where the exploration data say it matters and re-learns the DBNs and the
 * policy. {@link io.github.qualmdp.refine.Refiner} is a loop of phases (structure, reference,
 * solution, closure) over {@link io.github.qualmdp.refine.Criterion criteria}, each one class that
 * proposes splits with their evidence. Uses the exploration data only (a finer grid learned from
 * them as the reference, the motion prior's map of the free space they show, the refined model's
 * own solution in the solution rounds; no oracle, no simulator). Every split keeps the q-states boxes of {@code <=}/{@code >} constraints, so the
 * refined model is an ordinary {@link io.github.qualmdp.learn.LearnedModel} that {@code act},
 * {@code model.json} and the exports read as any other; each split is recorded with the reason it
 * was made ({@link io.github.qualmdp.refine.Split}).
 */
package io.github.qualmdp.refine;
