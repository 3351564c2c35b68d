package io.github.qualmdp.bn;

import java.util.Arrays;

/**
 * The result of a {@link K2} search: the ordering it followed, each node's parents in the order
 * the search added them (the order Weka's K2 reports too) and each node's log score under the
 * search's {@link Score}; the network's score is their sum.
 */
public record Structure(int[] ordering, int[][] parents, double[] nodeScores) {
    public Structure {
        ordering = ordering.clone();
        if (parents.length != ordering.length || nodeScores.length != ordering.length) {
            throw new IllegalArgumentException("ordering, parents and scores differ in length");
        }
        parents = Arrays.stream(parents).map(int[]::clone).toArray(int[][]::new);
        nodeScores = nodeScores.clone();
    }

    /** Number of nodes. */
    public int size() {
        return ordering.length;
    }

    @Override
    public int[] ordering() {
        return ordering.clone();
    }

    @Override
    public int[][] parents() {
        return Arrays.stream(parents).map(int[]::clone).toArray(int[][]::new);
    }

    @Override
    public double[] nodeScores() {
        return nodeScores.clone();
    }

    /** The parents of {@code node} in the order added (copy). */
    public int[] parentsOf(int node) {
        return parents[node].clone();
    }

    /** The parents of {@code node}, ascending (copy). */
    public int[] sortedParentsOf(int node) {
        int[] p = parents[node].clone();
        Arrays.sort(p);
        return p;
    }

    /** The log score of {@code node} given its parents. */
    public double nodeScore(int node) {
        return nodeScores[node];
    }

    /** The network's log score: the sum of the node scores, in node order. */
    public double totalScore() {
        double s = 0;
        for (double d : nodeScores) {
            s += d;
        }
        return s;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Structure s && Arrays.equals(s.ordering, ordering) && Arrays.deepEquals(s.parents, parents)
                && Arrays.equals(s.nodeScores, nodeScores);
    }

    @Override
    public int hashCode() {
        return 31 * Arrays.deepHashCode(parents) + Arrays.hashCode(nodeScores);
    }

    @Override
    public String toString() {
        return "Structure[parents=" + Arrays.deepToString(parents) + ", score=" + totalScore() + "]";
    }
}
