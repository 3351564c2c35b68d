package io.github.qualmdp.bn;

import java.util.Arrays;
import java.util.Objects;

/**
 * Settings of a {@link K2} search: the node {@code ordering} (a permutation of the data set's
 * variables, or null for their natural order), the most parents a node may take
 * ({@code maxParents}, u ≥ 0) and the {@link Score}. Defaults: natural order, u =
 * {@value #DEFAULT_MAX_PARENTS}, Cooper–Herskovits.
 */
public record K2Options(int[] ordering, int maxParents, Score score) {
    /** Default u. */
    public static final int DEFAULT_MAX_PARENTS = 3;

    public K2Options {
        if (ordering != null) {
            ordering = ordering.clone();
            boolean[] seen = new boolean[ordering.length];
            for (int v : ordering) {
                if (v < 0 || v >= ordering.length || seen[v]) {
                    throw new IllegalArgumentException("ordering " + Arrays.toString(ordering)
                            + ": expected a permutation of 0.." + (ordering.length - 1));
                }
                seen[v] = true;
            }
        }
        if (maxParents < 0) {
            throw new IllegalArgumentException("maxParents " + maxParents + ": expected >= 0");
        }
        Objects.requireNonNull(score, "score");
    }

    /** Natural order, u = {@value #DEFAULT_MAX_PARENTS}, Cooper–Herskovits. */
    public static K2Options defaults() {
        return new K2Options(null, DEFAULT_MAX_PARENTS, Score.cooperHerskovits());
    }

    /** The ordering (a copy), or null for the natural order. */
    @Override
    public int[] ordering() {
        return ordering == null ? null : ordering.clone();
    }

    /** The ordering for a data set of {@code width} variables: the given one or 0..width-1. */
    public int[] orderingFor(int width) {
        if (ordering == null) {
            int[] o = new int[width];
            for (int i = 0; i < width; i++) {
                o[i] = i;
            }
            return o;
        }
        if (ordering.length != width) {
            throw new IllegalArgumentException("ordering has " + ordering.length + " nodes, the data set "
                    + width + " variables");
        }
        return ordering.clone();
    }

    public K2Options withOrdering(int[] newOrdering) {
        return new K2Options(newOrdering, maxParents, score);
    }

    public K2Options withMaxParents(int newMaxParents) {
        return new K2Options(ordering, newMaxParents, score);
    }

    public K2Options withScore(Score newScore) {
        return new K2Options(ordering, maxParents, newScore);
    }

    /**
     * Reads an ordering written as comma-separated node indices ({@code "0,2,1"}); blank or
     * {@code "natural"} means null.
     *
     * @throws IllegalArgumentException naming the text
     */
    public static int[] parseOrdering(String text) {
        if (text == null || text.isBlank() || text.trim().equalsIgnoreCase("natural")) {
            return null;
        }
        String[] parts = text.split(",");
        int[] o = new int[parts.length];
        for (int i = 0; i < parts.length; i++) {
            try {
                o[i] = Integer.parseInt(parts[i].trim());
            } catch (NumberFormatException e) {
                throw new IllegalArgumentException("ordering '" + text + "': '" + parts[i].trim() + "' is not an index");
            }
        }
        return new K2Options(o, 0, Score.cooperHerskovits()).ordering();
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof K2Options k && Arrays.equals(k.ordering, ordering) && k.maxParents == maxParents
                && k.score.equals(score);
    }

    @Override
    public int hashCode() {
        return Objects.hash(Arrays.hashCode(ordering), maxParents, score);
    }

    @Override
    public String toString() {
        return "K2Options[ordering=" + (ordering == null ? "natural" : Arrays.toString(ordering))
                + ", maxParents=" + maxParents + ", score=" + score.label() + "]";
    }
}
