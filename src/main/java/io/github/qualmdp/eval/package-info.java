/**
 * Measuring policies: the oracle on a fine grid of the true dynamics, rollouts with common random numbers, returns and normalized scores, and the comparison table (the paper's Table 1).
 */
package io.github.qualmdp.eval;
