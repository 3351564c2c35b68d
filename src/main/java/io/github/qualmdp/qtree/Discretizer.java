package io.github.qualmdp.qtree;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.files.Decimals;
import io.github.qualmdp.files.Quote;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;

/**
 * Step 3: the discretization of one continuous state variable that the Q-tree does not cover,
 * by increasing cut points {@code c0 < c1 < …}: bin 0 is {@code x <= c0}, bin i is
 * {@code c(i-1) < x <= ci}, the last bin {@code x > c(last)} (the Q-tree's {@code <=} rule).
 * Value names: {@code <=c0}, {@code (c0,c1]}, …, {@code >c(last)}; a single bin is {@code all}.
 *
 * <p>Textual form ({@link #parse}, the CLI's {@code --discretize}): {@code VAR=CUTS} where
 * {@code CUTS} is either a comma-separated list of cut points ({@code z=1.5,3}: three bins) or
 * {@code #N} for N equal-width bins over the variable's observed range at t and t+1
 * ({@code z=#4}: cuts at min + i * (max - min) / 4, i = 1..3).
 */
public final class Discretizer {
    private final String variable;
    private final double[] cuts;
    private final List<String> values;

    /** A discretizer of {@code variable} by strictly increasing, finite {@code cuts} (copied). */
    public Discretizer(String variable, double[] cuts) {
        this.variable = Objects.requireNonNull(variable, "variable");
        this.cuts = cuts.clone();
        for (int i = 0; i < cuts.length; i++) {
            if (!Double.isFinite(cuts[i])) {
                throw new IllegalArgumentException("cut point " + cuts[i] + " of " + variable + " is not finite");
            }
            if (i > 0 && !(cuts[i] > cuts[i - 1])) {
                throw new IllegalArgumentException("cut points of " + variable + " must increase strictly, got "
                        + Arrays.toString(cuts));
            }
        }
        List<String> v = new ArrayList<>();
        if (cuts.length == 0) {
            v.add("all");
        } else {
            v.add("<=" + cuts[0]);
            for (int i = 1; i < cuts.length; i++) {
                v.add("(" + cuts[i - 1] + "," + cuts[i] + "]");
            }
            v.add(">" + cuts[cuts.length - 1]);
        }
        this.values = List.copyOf(v);
    }

    /** {@code bins} equal-width bins over {@code [lo, hi]} (one bin when {@code hi <= lo}). */
    public static Discretizer equalWidth(String variable, int bins, double lo, double hi) {
        if (bins < 1) {
            throw new IllegalArgumentException("bins of " + variable + " must be at least 1, got " + bins);
        }
        if (!Double.isFinite(lo) || !Double.isFinite(hi)) {
            throw new IllegalArgumentException("range of " + variable + " must be finite, got " + lo + ".." + hi);
        }
        if (hi <= lo) {
            return new Discretizer(variable, new double[0]);
        }
        double[] c = new double[bins - 1];
        for (int i = 1; i < bins; i++) {
            c[i - 1] = lo + i * (hi - lo) / bins;
        }
        return new Discretizer(variable, Arrays.stream(c).distinct().toArray());
    }

    /**
     * A parsed {@code VAR=CUTS}: explicit cut points, or {@code bins > 0} for equal width.
     *
     * @param variable base name
     * @param cuts     cut points (empty when {@code bins > 0})
     * @param bins     equal-width bin count, or 0 for explicit cuts
     */
    public record Spec(String variable, List<Double> cuts, int bins) {
        public Spec {
            Objects.requireNonNull(variable, "variable");
            cuts = List.copyOf(cuts);
            if (bins < 0 || (bins > 0 && !cuts.isEmpty())) {
                throw new IllegalArgumentException("a discretizer spec has either cut points or a bin count");
            }
        }

        /** The discretizer, using the variable's declared range, else the data's range at t and t+1, for equal width. */
        public Discretizer resolve(TransitionDataset data) {
            if (bins == 0) {
                return new Discretizer(variable, cuts.stream().mapToDouble(Double::doubleValue).toArray());
            }
            int i = data.schema().indexOf(variable);
            if (i < 0) {
                throw new IllegalArgumentException("discretized variable '" + variable + "' is not a state variable");
            }
            io.github.qualmdp.data.VariableRange declared = data.schema().variable(i).range();
            if (declared != null) {
                return equalWidth(variable, bins, declared.lo(), declared.hi());
            }
            double lo = Double.POSITIVE_INFINITY;
            double hi = Double.NEGATIVE_INFINITY;
            for (double[] col : new double[][] {data.columnT(i), data.columnT1(i)}) {
                for (double x : col) {
                    lo = Math.min(lo, x);
                    hi = Math.max(hi, x);
                }
            }
            return equalWidth(variable, bins, lo, hi);
        }
    }

    /**
     * Parses {@code VAR=CUTS} (see the class comment).
     *
     * @throws IllegalArgumentException with a message that quotes {@code text}
     */
    public static Spec parse(String text) {
        String quoted = "discretizer '" + Quote.text(text, 60) + "'";
        int eq = text.indexOf('=');
        if (eq <= 0 || eq == text.length() - 1) {
            throw new IllegalArgumentException(quoted + ": expected VAR=c1,c2,… or VAR=#BINS");
        }
        String var = text.substring(0, eq).trim();
        String rhs = text.substring(eq + 1).trim();
        if (var.isEmpty()) {
            throw new IllegalArgumentException(quoted + ": expected VAR=c1,c2,… or VAR=#BINS");
        }
        if (rhs.startsWith("#")) {
            int bins = Decimals.parseCount(rhs.substring(1).trim());
            if (bins < 1) {
                throw new IllegalArgumentException(quoted + ": the bin count after # must be a whole number from 1 to "
                        + Integer.MAX_VALUE);
            }
            return new Spec(var, List.of(), bins);
        }
        List<Double> cuts = new ArrayList<>();
        for (String s : rhs.split(",", -1)) {
            double c = Decimals.parse(s.trim());
            if (Double.isNaN(c)) {
                throw new IllegalArgumentException(quoted + ": '" + Quote.text(s.trim(), 40) + "' is not a decimal number");
            }
            if (!Double.isFinite(c)) {
                throw new IllegalArgumentException(quoted + ": cut point " + Quote.text(s.trim(), 40) + " is not finite");
            }
            cuts.add(c);
        }
        for (int i = 1; i < cuts.size(); i++) {
            if (!(cuts.get(i) > cuts.get(i - 1))) {
                throw new IllegalArgumentException(quoted + ": cut points must increase strictly");
            }
        }
        return new Spec(var, cuts, 0);
    }

    public String variable() {
        return variable;
    }

    /** A copy of the cut points. */
    public double[] cuts() {
        return cuts.clone();
    }

    /** Number of bins ({@code cuts + 1}). */
    public int bins() {
        return cuts.length + 1;
    }

    /** The bin names, in bin order. */
    public List<String> values() {
        return values;
    }

    /** The bin of {@code x}: the number of cut points strictly below it (NaN: the last bin). */
    public int bin(double x) {
        int lo = 0;
        int hi = cuts.length;
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (x <= cuts[mid]) {
                hi = mid;
            } else {
                lo = mid + 1;
            }
        }
        return lo;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Discretizer d && variable.equals(d.variable) && Arrays.equals(cuts, d.cuts);
    }

    @Override
    public int hashCode() {
        return 31 * variable.hashCode() + Arrays.hashCode(cuts);
    }

    @Override
    public String toString() {
        return variable + "=" + Arrays.toString(cuts);
    }
}
