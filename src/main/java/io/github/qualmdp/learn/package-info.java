/**
 * The seven steps end to end, producing the qualitative factored MDP and its solution, and the paper's baseline: a factored MDP on a uniform grid learned from the same samples.
 */
package io.github.qualmdp.learn;
