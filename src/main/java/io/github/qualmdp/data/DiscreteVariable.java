package io.github.qualmdp.data;

import java.util.List;
import java.util.Objects;

/**
 * A discrete variable with named values: a node of a Bayesian network, a column of a qualified
 * data set ({@code Q_t}, {@code boundX_t1}) or a factor of a factored MDP. A value is its index.
 */
public record DiscreteVariable(String name, List<String> values) {
    public DiscreteVariable {
        Objects.requireNonNull(name, "name");
        values = List.copyOf(values);
        if (values.isEmpty()) {
            throw new IllegalArgumentException("discrete variable " + name + " has no values");
        }
        if (values.stream().distinct().count() != values.size()) {
            throw new IllegalArgumentException("discrete variable " + name + " has duplicate values " + values);
        }
    }

    /** Number of values. */
    public int cardinality() {
        return values.size();
    }

    /** Index of {@code value}, or -1. */
    public int indexOf(String value) {
        return values.indexOf(value);
    }

    /** The same values under another name. */
    public DiscreteVariable renamed(String newName) {
        return new DiscreteVariable(newName, values);
    }
}
