package io.github.qualmdp.export;

import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.learn.CompiledPolicy;
import io.github.qualmdp.qtree.Abstraction;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.Discretizer;
import io.github.qualmdp.qtree.QNode;
import io.github.qualmdp.qtree.QTree;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * A compiled policy as a program, apart from any language: what a generated file must do to
 * answer as {@code qualmdp act} does ({@link io.github.qualmdp.learn.PolicyQueries}). For each
 * state variable, in schema order, its {@link Input}: how it is checked and (when clipping) clipped.
 * Then the q-state is the leaf that the Q-tree's nested tests reach ({@code x[v] <= t} goes to
 * {@code le}), each other factor is a discretizer's bin (the number of cut points strictly below the
 * value) or a nominal value's index, the factored state is their mixed-radix index (q-state
 * slowest, the schema's order after it) and the action is {@code actions[table[index]]}.
 *
 * @param model   the model file's name, for the header
 * @param digest  the model file's SHA-256
 * @param version the qualmdp version that wrote the program
 * @param kind    the model's kind ({@code qualitative}, {@code grid}, {@code refined})
 * @param inputs  the state variables, in schema order
 * @param root    the Q-tree; a split's variable is an index into {@code inputs}
 * @param factors the schema index of each factor after the q-state, in factor order
 * @param radix   the cardinality of every factor, the q-state's first
 * @param table   the action index of every factored state (the fallback of undefined states applied)
 * @param actions the action names
 */
public record PolicyProgram(String model, String digest, String version, String kind, List<Input> inputs, QNode root,
        int[] factors, int[] radix, int[] table, List<String> actions) {
    /** How one state variable is taken in. */
    public enum Kind {
        /** Numeric, tested by the Q-tree: refused outside {@code [lo, hi]} (or clipped to it). */
        BOUNDED,
        /** Numeric, binned by cut points: refused when infinite (unless clipping, which keeps it: an outermost bin). */
        BINNED,
        /** Nominal: the index of one of {@code values}. */
        NOMINAL
    }

    /**
     * One state variable.
     *
     * @param name   its base name
     * @param kind   how it is checked and used
     * @param lo     lower bound ({@link Kind#BOUNDED}; else negative infinity)
     * @param hi     upper bound ({@link Kind#BOUNDED}; else positive infinity)
     * @param cuts   the discretizer's cut points ({@link Kind#BINNED}; else empty)
     * @param values the nominal values ({@link Kind#NOMINAL}; else empty)
     * @param periodLo the start of a periodic variable's period {@code [periodLo, periodHi)}, into
     *                 which a value is folded before anything else (as {@code act} does); NaN when
     *                 the variable is not periodic
     * @param periodHi the end of the period; NaN when not periodic
     */
    public record Input(String name, Kind kind, double lo, double hi, double[] cuts, List<String> values,
                        double periodLo, double periodHi) {
        public Input {
            Objects.requireNonNull(name, "name");
            Objects.requireNonNull(kind, "kind");
            cuts = cuts.clone();
            values = List.copyOf(values);
        }

        /** An input of a variable that is not periodic. */
        public Input(String name, Kind kind, double lo, double hi, double[] cuts, List<String> values) {
            this(name, kind, lo, hi, cuts, values, Double.NaN, Double.NaN);
        }

        /** Whether values are folded into {@code [periodLo, periodHi)} first. */
        public boolean periodic() {
            return !Double.isNaN(periodLo);
        }

        @Override
        public double[] cuts() {
            return cuts.clone();
        }
    }

    public PolicyProgram {
        inputs = List.copyOf(inputs);
        actions = List.copyOf(actions);
        factors = factors.clone();
        radix = radix.clone();
        table = table.clone();
        Objects.requireNonNull(root, "root");
    }

    @Override
    public int[] factors() {
        return factors.clone();
    }

    @Override
    public int[] radix() {
        return radix.clone();
    }

    @Override
    public int[] table() {
        return table.clone();
    }

    /** The program of {@code policy}, read from {@code model} whose SHA-256 is {@code digest}. */
    public static PolicyProgram of(CompiledPolicy policy, String model, String digest, String version, String kind) {
        Abstraction ab = policy.abstraction();
        TransitionSchema schema = ab.schema();
        QTree qt = ab.qtree();
        int[] idx = qt.schemaIndex(schema);
        Box d = qt.domain();
        List<Input> inputs = new ArrayList<>();
        for (int v = 0; v < schema.size(); v++) {
            StateVariable sv = schema.variable(v);
            int q = indexOf(idx, v);
            if (!sv.isNumeric()) {
                inputs.add(new Input(sv.name(), Kind.NOMINAL, Double.NEGATIVE_INFINITY, Double.POSITIVE_INFINITY,
                        new double[0], sv.values()));
            } else {
                double plo = sv.periodic() ? sv.range().lo() : Double.NaN;
                double phi = sv.periodic() ? sv.range().hi() : Double.NaN;
                if (q >= 0) {
                    inputs.add(new Input(sv.name(), Kind.BOUNDED, d.lo(q), d.hi(q), new double[0], List.of(), plo, phi));
                } else {
                    Discretizer disc = ab.discretizers().stream().filter(x -> x.variable().equals(sv.name()))
                            .findFirst().orElseThrow(() -> new IllegalStateException("no discretizer of " + sv.name()));
                    inputs.add(new Input(sv.name(), Kind.BINNED, Double.NEGATIVE_INFINITY, Double.POSITIVE_INFINITY,
                            disc.cuts(), List.of(), plo, phi));
                }
            }
        }
        List<Integer> factors = new ArrayList<>();
        for (int v = 0; v < schema.size(); v++) {
            if (indexOf(idx, v) < 0) {
                factors.add(v);
            }
        }
        int[] radix = ab.factors().stream().mapToInt(f -> f.cardinality()).toArray();
        int[] table = new int[policy.states()];
        for (int s = 0; s < table.length; s++) {
            table[s] = policy.actionOfState(s);
        }
        return new PolicyProgram(model, digest, version, kind, inputs, remap(qt.root(), idx),
                factors.stream().mapToInt(Integer::intValue).toArray(), radix, table, policy.actionNames());
    }

    private static int indexOf(int[] a, int v) {
        for (int i = 0; i < a.length; i++) {
            if (a[i] == v) {
                return i;
            }
        }
        return -1;
    }

    /** The Q-tree with each split's variable as a schema index. */
    private static QNode remap(QNode n, int[] idx) {
        if (n instanceof QNode.Split s) {
            return new QNode.Split(idx[s.var()], s.threshold(), remap(s.le(), idx), remap(s.gt(), idx));
        }
        return n;
    }

    /** Whether any input is periodic (the generated file then holds a fold function). */
    public boolean anyPeriodic() {
        return inputs.stream().anyMatch(Input::periodic);
    }
}
