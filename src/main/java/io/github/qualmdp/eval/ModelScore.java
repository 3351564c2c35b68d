package io.github.qualmdp.eval;

/**
 * One learned model measured: its size (q-states or cells, factored states kept by the solver,
 * non-zero transitions), learning and solving times in seconds (solving: the median of repeated
 * solves, flattening included), its returns in the simulator and its normalized score.
 */
public record ModelScore(String model, int qStates, int states, long nonZeros, double learnSeconds,
                         double solveSeconds, Returns returns, double score) {
}
