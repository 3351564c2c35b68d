/**
 * The seven steps end to end, producing the qualitative factored MDP and its solution, and the paper's baseline: a factored MDP on a uniform grid learned from the same samples.
 * Also the model file ({@code model.json}, written and read back with every member checked), the
 * size {@link io.github.qualmdp.learn.Limits limits} checked before learning, and policy queries
 * ({@link io.github.qualmdp.learn.PolicyQueries}: continuous states in, actions out).
 */
package io.github.qualmdp.learn;
