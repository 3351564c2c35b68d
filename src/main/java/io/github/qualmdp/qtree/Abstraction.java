package io.github.qualmdp.qtree;

import io.github.qualmdp.data.DiscreteVariable;
import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.TransitionSchema;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;

/**
 * Steps 3 and 4: the qualitative state space of a log's schema, as factors
 * {@code Q, d1, d2, …}. Factor 0 is {@code Q}, whose values are the Q-tree's q-state names; then,
 * in schema order, every state variable that is not a Q-tree variable: a numeric one through its
 * {@link Discretizer} (values = bin names), a nominal one as it is (its own values).
 */
public final class Abstraction {
    /** Name of the q-state factor. */
    public static final String Q = "Q";
    /** Equal-width bins used by {@link #build} for a numeric variable given no discretizer. */
    public static final int DEFAULT_BINS = 4;

    private final TransitionSchema schema;
    private final QTree qtree;
    private final List<Discretizer> discretizers;
    private final List<DiscreteVariable> factors;
    private final int[] qIndex;
    // for factor f >= 1: schema index and discretizer (null for nominal)
    private final int[] factorSchema;
    private final Discretizer[] factorDisc;

    /**
     * The abstraction of {@code schema}.
     *
     * @param discretizers one per numeric state variable outside the Q-tree, any order
     * @throws IllegalArgumentException when a Q-tree variable is missing or nominal, a discretizer
     *         names an unknown, nominal or Q-tree variable or comes twice, a numeric variable lacks
     *         one, or a state variable is named {@code Q}
     */
    public Abstraction(TransitionSchema schema, QTree qtree, List<Discretizer> discretizers) {
        this.schema = Objects.requireNonNull(schema, "schema");
        this.qtree = Objects.requireNonNull(qtree, "qtree");
        this.qIndex = qtree.schemaIndex(schema);
        Map<String, Discretizer> byVar = new HashMap<>();
        for (Discretizer d : discretizers) {
            int i = schema.indexOf(d.variable());
            if (i < 0) {
                throw new IllegalArgumentException("discretized variable '" + d.variable() + "' is not a state variable");
            }
            if (!schema.variable(i).isNumeric()) {
                throw new IllegalArgumentException("discretized variable '" + d.variable()
                        + "' is nominal: discrete variables stay as they are");
            }
            if (qtree.variables().contains(d.variable())) {
                throw new IllegalArgumentException("discretized variable '" + d.variable()
                        + "' is a reward variable: the Q-tree covers it");
            }
            if (byVar.put(d.variable(), d) != null) {
                throw new IllegalArgumentException("variable '" + d.variable() + "' discretized twice");
            }
        }
        List<DiscreteVariable> f = new ArrayList<>();
        f.add(new DiscreteVariable(Q, qtree.states().stream().map(QState::name).toList()));
        List<Integer> fs = new ArrayList<>();
        List<Discretizer> fd = new ArrayList<>();
        List<Discretizer> ordered = new ArrayList<>();
        for (int i = 0; i < schema.size(); i++) {
            StateVariable v = schema.variable(i);
            if (v.name().equals(Q)) {
                throw new IllegalArgumentException("state variable named '" + Q + "' clashes with the q-state factor");
            }
            if (qtree.variables().contains(v.name())) {
                continue;
            }
            if (v.isNumeric()) {
                Discretizer d = byVar.get(v.name());
                if (d == null) {
                    throw new IllegalArgumentException("numeric variable '" + v.name()
                            + "' is neither a reward variable nor discretized");
                }
                f.add(new DiscreteVariable(v.name(), d.values()));
                fd.add(d);
                ordered.add(d);
            } else {
                f.add(new DiscreteVariable(v.name(), v.values()));
                fd.add(null);
            }
            fs.add(i);
        }
        this.discretizers = List.copyOf(ordered);
        this.factors = List.copyOf(f);
        this.factorSchema = fs.stream().mapToInt(Integer::intValue).toArray();
        this.factorDisc = fd.toArray(new Discretizer[0]);
    }

    /**
     * The abstraction with discretizers from {@code specs} resolved on {@code data}; a numeric
     * variable outside the Q-tree without a spec gets {@link #DEFAULT_BINS} equal-width bins.
     */
    public static Abstraction build(TransitionDataset data, QTree qtree, List<Discretizer.Spec> specs) {
        TransitionSchema s = data.schema();
        List<Discretizer> ds = new ArrayList<>();
        List<String> named = new ArrayList<>();
        for (Discretizer.Spec spec : specs) {
            int i = s.indexOf(spec.variable());
            if (i < 0) {
                throw new IllegalArgumentException("discretized variable '" + spec.variable()
                        + "' is not a state variable");
            }
            ds.add(spec.resolve(data));
            named.add(spec.variable());
        }
        for (StateVariable v : s.variables()) {
            if (v.isNumeric() && !qtree.variables().contains(v.name()) && !named.contains(v.name())) {
                ds.add(new Discretizer.Spec(v.name(), List.of(), DEFAULT_BINS).resolve(data));
            }
        }
        return new Abstraction(s, qtree, ds);
    }

    public TransitionSchema schema() {
        return schema;
    }

    public QTree qtree() {
        return qtree;
    }

    /** The discretizers, in schema order of their variables. */
    public List<Discretizer> discretizers() {
        return discretizers;
    }

    /** The factors {@code Q, d1, …} (base names). */
    public List<DiscreteVariable> factors() {
        return factors;
    }

    /** The factor values of one state, given in schema order (nominal values as their index). */
    public int[] qualify(double[] stateValues) {
        if (stateValues.length != schema.size()) {
            throw new IllegalArgumentException("state has " + stateValues.length + " values, schema has "
                    + schema.size());
        }
        int[] out = new int[factors.size()];
        double[] p = new double[qIndex.length];
        for (int v = 0; v < qIndex.length; v++) {
            p[v] = stateValues[qIndex[v]];
        }
        out[0] = qtree.lookup(p);
        for (int f = 1; f < out.length; f++) {
            out[f] = value(f, stateValues[factorSchema[f - 1]]);
        }
        return out;
    }

    private int value(int f, double x) {
        Discretizer d = factorDisc[f - 1];
        if (d != null) {
            return d.bin(x);
        }
        int k = (int) x;
        if (k != x || k < 0 || k >= factors.get(f).cardinality()) {
            throw new IllegalArgumentException("value " + x + " of " + factors.get(f).name() + " is not a value index");
        }
        return k;
    }

    /** Steps 4 to 6: every transition of {@code data} in factor values. */
    public QualifiedDataset qualify(TransitionDataset data) {
        if (!data.schema().variables().equals(schema.variables())) {
            throw new IllegalArgumentException("the data's state variables "
                    + io.github.qualmdp.data.StateVariable.describe(data.schema().variables())
                    + " differ from the abstraction's " + io.github.qualmdp.data.StateVariable.describe(schema.variables()));
        }
        int n = data.size();
        int w = factors.size();
        int[][] t = new int[w][n];
        int[][] t1 = new int[w][n];
        double[][] ct = new double[qIndex.length][];
        double[][] ct1 = new double[qIndex.length][];
        for (int v = 0; v < qIndex.length; v++) {
            ct[v] = data.columnT(qIndex[v]);
            ct1[v] = data.columnT1(qIndex[v]);
        }
        for (int r = 0; r < n; r++) {
            t[0][r] = qtree.lookupColumns(ct, r);
            t1[0][r] = qtree.lookupColumns(ct1, r);
        }
        for (int f = 1; f < w; f++) {
            double[] a = data.columnT(factorSchema[f - 1]);
            double[] b = data.columnT1(factorSchema[f - 1]);
            for (int r = 0; r < n; r++) {
                t[f][r] = value(f, a[r]);
                t1[f][r] = value(f, b[r]);
            }
        }
        return new QualifiedDataset(factors, data.schema().actionName(), data.schema().actions(), t,
                data.actions().clone(), t1);
    }
}
