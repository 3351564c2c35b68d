package io.github.qualmdp.data;

import java.util.List;

/**
 * An immutable table of discrete data in integer columns: {@code column(v)[row]} is the value
 * index of variable {@code v} in that row, within {@code [0, cardinality)}. It is what K2 counts
 * from. The column arrays are shared, not copied: callers must not modify them.
 */
public record DiscreteDataset(List<DiscreteVariable> variables, int[][] columns) {
    public DiscreteDataset {
        variables = List.copyOf(variables);
        if (columns.length != variables.size()) {
            throw new IllegalArgumentException(columns.length + " columns for " + variables.size() + " variables");
        }
        int n = columns.length == 0 ? 0 : columns[0].length;
        for (int v = 0; v < columns.length; v++) {
            if (columns[v].length != n) {
                throw new IllegalArgumentException("column " + variables.get(v).name() + " has "
                        + columns[v].length + " rows, expected " + n);
            }
            int card = variables.get(v).cardinality();
            for (int x : columns[v]) {
                if (x < 0 || x >= card) {
                    throw new IllegalArgumentException("column " + variables.get(v).name() + " holds " + x
                            + ", outside [0, " + card + ")");
                }
            }
        }
    }

    public int rows() {
        return columns.length == 0 ? 0 : columns[0].length;
    }

    public int width() {
        return variables.size();
    }

    public int[] column(int v) {
        return columns[v];
    }

    public DiscreteVariable variable(int v) {
        return variables.get(v);
    }

    /** Index of the variable named {@code name}, or -1. */
    public int indexOf(String name) {
        for (int i = 0; i < variables.size(); i++) {
            if (variables.get(i).name().equals(name)) {
                return i;
            }
        }
        return -1;
    }
}
