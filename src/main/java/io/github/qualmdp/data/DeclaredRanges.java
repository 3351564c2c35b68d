package io.github.qualmdp.data;

import io.github.qualmdp.files.InvalidInputException;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * Declares the ranges of some numeric state variables of a log ({@code learn --bounds},
 * {@code --periodic}): the variables of the schema carry their {@link VariableRange}, a periodic
 * variable's values are wrapped into its period, and a bounded variable's values outside its bounds
 * are clipped to them. Clipped, not refused: bounds are the physical limits a user knows, and a value
 * a little beyond them is a sensor's noise whose state is the edge of the domain (the model clips a
 * state outside its domain the same way); the clipped values are counted in one note.
 */
public final class DeclaredRanges {
    private DeclaredRanges() {
    }

    /** The log with its declared ranges, and what applying them did (a note, or none). */
    public record Applied(TransitionDataset data, List<String> notes) {
        public Applied {
            notes = List.copyOf(notes);
        }
    }

    /**
     * {@code data} with the ranges {@code ranges} (variable name to range, in the order given)
     * declared on its variables; {@code data} itself when {@code ranges} is empty.
     *
     * @param flag names the option in errors ({@code --bounds/--periodic})
     * @throws InvalidInputException naming the flag when a name is not a numeric state variable
     */
    public static Applied apply(TransitionDataset data, Map<String, VariableRange> ranges, String source,
                                String flag) {
        if (ranges.isEmpty()) {
            return new Applied(data, List.of());
        }
        TransitionSchema s = data.schema();
        for (String name : ranges.keySet()) {
            int v = s.indexOf(name);
            if (v < 0) {
                throw new InvalidInputException(source + ": " + flag + ": '" + name + "' is not a state variable of "
                        + "the log (its state variables: " + String.join(", ", s.variables().stream()
                        .map(StateVariable::name).toList()) + ")");
            }
            if (!s.variable(v).isNumeric()) {
                throw new InvalidInputException(source + ": " + flag + ": '" + name + "' is nominal; only a numeric "
                        + "variable has bounds or a period");
            }
        }
        int k = s.size();
        List<StateVariable> vars = new ArrayList<>();
        double[][] t = new double[k][];
        double[][] t1 = new double[k][];
        List<String> notes = new ArrayList<>();
        for (int v = 0; v < k; v++) {
            StateVariable sv = s.variable(v);
            VariableRange r = ranges.get(sv.name());
            if (r == null) {
                vars.add(sv);
                t[v] = data.columnT(v);
                t1[v] = data.columnT1(v);
                continue;
            }
            vars.add(sv.withRange(r));
            long[] changed = new long[1];
            long[] first = {-1};
            t[v] = fold(data.columnT(v), r, changed, first);
            t1[v] = fold(data.columnT1(v), r, changed, first);
            if (!r.periodic() && changed[0] > 0) {
                notes.add(String.format(Locale.ROOT, "--bounds %s=%s: clipped %,d values outside the bounds, the "
                        + "first in transition %d (1 is the first)", sv.name(), r, changed[0], first[0] + 1));
            }
        }
        TransitionSchema ranged = new TransitionSchema(vars, s.actionName(), s.actions(), s.rewardName());
        return new Applied(data.withStates(ranged, t, t1), notes);
    }

    private static double[] fold(double[] col, VariableRange r, long[] changed, long[] first) {
        double[] out = new double[col.length];
        for (int i = 0; i < col.length; i++) {
            double x = col[i];
            if (r.contains(x)) {
                out[i] = x;
                continue;
            }
            out[i] = r.fold(x);
            changed[0]++;
            if (first[0] < 0 || i < first[0]) {
                first[0] = i;
            }
        }
        return out;
    }

    /** The ranges of the schema's variables that have one, by name, in schema order. */
    public static Map<String, VariableRange> of(TransitionSchema s) {
        Map<String, VariableRange> m = new LinkedHashMap<>();
        for (StateVariable v : s.variables()) {
            if (v.range() != null) {
                m.put(v.name(), v.range());
            }
        }
        return m;
    }
}
