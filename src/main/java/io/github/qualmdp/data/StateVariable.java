package io.github.qualmdp.data;

import java.util.List;
import java.util.Objects;

/**
 * One state variable of a transition log, by its base name ({@code x}, {@code boundX}); the log
 * holds it twice, as {@code name_t} and {@code name_t1}. A variable is numeric (continuous) when
 * {@code values} is empty, nominal (discrete) otherwise; a nominal value is stored as its index.
 * A numeric variable may carry the {@link VariableRange} its user declared (bounds, or a period);
 * null when none was: its domain is then what the log shows.
 */
public record StateVariable(String name, List<String> values, VariableRange range) {
    /** Suffix of the attribute that holds the value at time t. */
    public static final String AT_T = "_t";
    /** Suffix of the attribute that holds the value at time t+1. */
    public static final String AT_T1 = "_t1";

    public StateVariable {
        Objects.requireNonNull(name, "name");
        if (name.isBlank()) {
            throw new IllegalArgumentException("state variable name is blank");
        }
        values = List.copyOf(values);
        if (values.stream().distinct().count() != values.size()) {
            throw new IllegalArgumentException("state variable " + name + " has duplicate values " + values);
        }
        if (range != null && !values.isEmpty()) {
            throw new IllegalArgumentException("state variable " + name + " is nominal: it has no bounds or period");
        }
    }

    /** A variable without a declared range. */
    public StateVariable(String name, List<String> values) {
        this(name, values, null);
    }

    /** This variable with the declared range {@code r} (null: none). */
    public StateVariable withRange(VariableRange r) {
        return new StateVariable(name, values, r);
    }

    /** Whether the variable is periodic (an angle). */
    public boolean periodic() {
        return range != null && range.periodic();
    }

    /**
     * The displacement from {@code from} to {@code to}: the short way round on a periodic variable,
     * else {@code to - from}.
     */
    public double displacement(double from, double to) {
        return periodic() ? range.displacement(from, to) : to - from;
    }

    /**
     * The variables for a message: {@code x, y (numeric), boundX {none, low, high}}, never the
     * record's own {@code StateVariable[name=x, values=[]]}.
     */
    public static String describe(List<StateVariable> variables) {
        StringBuilder b = new StringBuilder();
        for (StateVariable v : variables) {
            if (b.length() > 0) {
                b.append(", ");
            }
            b.append(v.name()).append(v.values().isEmpty() ? " (numeric)" : " {" + String.join(", ", v.values()) + "}");
        }
        return b.toString();
    }

    /** A continuous variable. */
    public static StateVariable numeric(String name) {
        return new StateVariable(name, List.of());
    }

    /** A discrete variable with the given values, in order. */
    public static StateVariable nominal(String name, List<String> values) {
        if (values.isEmpty()) {
            throw new IllegalArgumentException("nominal variable " + name + " has no values");
        }
        return new StateVariable(name, values);
    }

    public boolean isNumeric() {
        return values.isEmpty();
    }

    /** {@code name_t}. */
    public String atT() {
        return name + AT_T;
    }

    /** {@code name_t1}. */
    public String atT1() {
        return name + AT_T1;
    }
}
