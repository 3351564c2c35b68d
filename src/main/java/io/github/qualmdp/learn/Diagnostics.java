package io.github.qualmdp.learn;

import io.github.qualmdp.bn.CountTable;
import io.github.qualmdp.bn.Cpt;
import io.github.qualmdp.bn.Dbn;
import io.github.qualmdp.bn.DbnLearner;
import io.github.qualmdp.data.DiscreteDataset;
import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.Json;
import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.qtree.QState;
import io.github.qualmdp.qtree.QualifiedDataset;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.ObjectMapper;

/**
 * What the data says about a learned qualitative model ({@code diagnostics.json}, format
 * {@value #FORMAT}): the rows, which state the rewards belong to and how well J48 fits them at t
 * and at t+1, every state variable's range and most frequent (nominal) or median (numeric) value,
 * the samples of each q-state and action, the parent configurations of every DBN node that no
 * sample shows (their CPT rows come from the prior alone), and the data's coverage of the plane of
 * the first two numeric variables (reward variables first). Figures and the report of a folder
 * without a simulator are drawn from it; holds no times, so equal inputs give equal bytes.
 *
 * @param format     {@value #FORMAT}
 * @param rows       the log's rows
 * @param rewardFit  the reward's time and the J48 fit at t and t+1
 * @param actions    the action names, the order of {@link QStateSamples#perAction}
 * @param variables  every state variable, in schema order
 * @param qstates    per q-state (id order) its samples at t, per action
 * @param unseen     per action and t+1 node, the parent configurations without a sample
 * @param coverage   the samples at t over the plane, or null when the log has fewer than two
 *                   numeric state variables
 */
public record Diagnostics(String format, int rows, RewardTime.Fit rewardFit, List<String> actions,
                          List<Variable> variables, List<QStateSamples> qstates, List<Unseen> unseen,
                          Coverage coverage) {
    /** The format tag. */
    public static final String FORMAT = "qualmdp-diagnostics/1";
    /** Cells of the coverage raster along each axis. */
    public static final int COVERAGE_CELLS = 40;

    public Diagnostics {
        Objects.requireNonNull(format, "format");
        Objects.requireNonNull(rewardFit, "rewardFit");
        actions = List.copyOf(actions);
        variables = List.copyOf(variables);
        qstates = List.copyOf(qstates);
        unseen = List.copyOf(unseen);
    }

    /**
     * A state variable: name, whether numeric, observed range (at t and t+1), and the value that
     * stands for it where a figure fixes it: the median (numeric) or the most frequent value
     * (nominal: its index, with its name in {@code label}).
     */
    public record Variable(String name, boolean numeric, double min, double max, double typical, String label) {
    }

    /** A q-state's samples at t: in all and per action (the order of {@link Diagnostics#actions}). */
    public record QStateSamples(String name, int samples, int[] perAction) {
        public QStateSamples {
            perAction = perAction.clone();
        }

        @Override
        public int[] perAction() {
            return perAction.clone();
        }
    }

    /** Of the DBN of {@code action}, node {@code node}'s parent configurations and how many no sample shows. */
    public record Unseen(String action, String node, List<String> parents, int configurations, int unseen) {
        public Unseen {
            parents = List.copyOf(parents);
        }
    }

    /**
     * Samples at t over the plane of variables {@code x} and {@code y} (their observed ranges cut
     * into {@code counts.length} by {@code counts[0].length} equal cells; {@code counts[i][j]} is
     * column i from the left, row j from the bottom).
     */
    public record Coverage(String x, String y, double xMin, double xMax, double yMin, double yMax, int[][] counts) {
        public Coverage {
            Objects.requireNonNull(x, "x");
            Objects.requireNonNull(y, "y");
            counts = Arrays.stream(counts).map(int[]::clone).toArray(int[][]::new);
        }

        /** The largest count of a cell. */
        public int max() {
            int m = 0;
            for (int[] c : counts) {
                for (int v : c) {
                    m = Math.max(m, v);
                }
            }
            return m;
        }

        /** Cells with no sample. */
        public int empty() {
            int n = 0;
            for (int[] c : counts) {
                for (int v : c) {
                    n += v == 0 ? 1 : 0;
                }
            }
            return n;
        }
    }

    /** The diagnostics of the qualitative model {@code m} learned from {@code data}. */
    public static Diagnostics of(TransitionDataset data, LearnedModel m, RewardTime.Fit fit) {
        TransitionSchema schema = data.schema();
        List<Variable> vars = new ArrayList<>();
        for (int v = 0; v < schema.size(); v++) {
            vars.add(variable(data, v));
        }
        QualifiedDataset qd = m.abstraction().qualify(data);
        List<QState> qs = m.abstraction().qtree().states();
        int na = schema.actions().size();
        int[][] per = new int[qs.size()][na];
        for (int r = 0; r < qd.size(); r++) {
            per[qd.valueT(0, r)][qd.action(r)]++;
        }
        List<QStateSamples> samples = new ArrayList<>();
        for (int i = 0; i < qs.size(); i++) {
            samples.add(new QStateSamples(qs.get(i).name(), Arrays.stream(per[i]).sum(), per[i]));
        }
        List<Unseen> unseen = new ArrayList<>();
        for (int a = 0; a < na; a++) {
            DbnLearner.Learned l = m.dbns().get(a);
            Dbn d = l.dbn();
            DiscreteDataset ds = qd.forAction(a);
            for (int i = 0; i < d.sliceSize(); i++) {
                Cpt c = d.cptOf(i);
                CountTable t = CountTable.count(ds, c.node(), c.parents());
                int none = 0;
                for (int row = 0; row < t.rows(); row++) {
                    none += t.rowTotal(row) == 0 ? 1 : 0;
                }
                List<String> ps = new ArrayList<>();
                for (int p : c.parents()) {
                    ps.add(d.nodes().get(p).name());
                }
                unseen.add(new Unseen(d.action(), d.nodes().get(c.node()).name(), ps, t.rows(), none));
            }
        }
        return new Diagnostics(FORMAT, data.size(), fit, schema.actions(), vars, samples, unseen,
                coverage(data, m));
    }

    private static Variable variable(TransitionDataset data, int v) {
        StateVariable sv = data.schema().variable(v);
        double[] t = data.columnT(v);
        double[] t1 = data.columnT1(v);
        double lo = Double.POSITIVE_INFINITY;
        double hi = Double.NEGATIVE_INFINITY;
        for (int r = 0; r < t.length; r++) {
            lo = Math.min(lo, Math.min(t[r], t1[r]));
            hi = Math.max(hi, Math.max(t[r], t1[r]));
        }
        if (t.length == 0) {
            lo = 0;
            hi = 0;
        }
        if (sv.isNumeric()) {
            double[] s = t.clone();
            Arrays.sort(s);
            double median = s.length == 0 ? 0 : s[s.length / 2];
            return new Variable(sv.name(), true, lo, hi, median, null);
        }
        int[] counts = new int[sv.values().size()];
        for (double x : t) {
            counts[(int) x]++;
        }
        int best = 0;
        for (int k = 1; k < counts.length; k++) {
            if (counts[k] > counts[best]) {
                best = k;
            }
        }
        return new Variable(sv.name(), false, lo, hi, best, sv.values().get(best));
    }

    /** The two variables of the plane: the first two numeric ones, the model's reward variables first. */
    public static List<String> planeVariables(TransitionSchema schema, List<String> rewardVariables) {
        List<String> out = new ArrayList<>();
        for (String r : rewardVariables) {
            int i = schema.indexOf(r);
            if (i >= 0 && schema.variable(i).isNumeric() && out.size() < 2) {
                out.add(r);
            }
        }
        for (int v = 0; v < schema.size() && out.size() < 2; v++) {
            StateVariable sv = schema.variable(v);
            if (sv.isNumeric() && !out.contains(sv.name())) {
                out.add(sv.name());
            }
        }
        return out.size() == 2 ? out : List.of();
    }

    private static Coverage coverage(TransitionDataset data, LearnedModel m) {
        List<String> axes = planeVariables(data.schema(), m.abstraction().qtree().variables());
        if (axes.isEmpty()) {
            return null;
        }
        int ix = data.schema().indexOf(axes.get(0));
        int iy = data.schema().indexOf(axes.get(1));
        double[] xs = data.columnT(ix);
        double[] ys = data.columnT(iy);
        double[] rx = range(xs);
        double[] ry = range(ys);
        int n = COVERAGE_CELLS;
        int[][] counts = new int[n][n];
        for (int r = 0; r < xs.length; r++) {
            counts[cell(xs[r], rx, n)][cell(ys[r], ry, n)]++;
        }
        return new Coverage(axes.get(0), axes.get(1), rx[0], rx[1], ry[0], ry[1], counts);
    }

    private static double[] range(double[] v) {
        double lo = Double.POSITIVE_INFINITY;
        double hi = Double.NEGATIVE_INFINITY;
        for (double x : v) {
            lo = Math.min(lo, x);
            hi = Math.max(hi, x);
        }
        if (!(lo <= hi)) {
            return new double[] {0, 1};
        }
        return hi > lo ? new double[] {lo, hi} : new double[] {lo - 0.5, hi + 0.5};
    }

    private static int cell(double x, double[] r, int n) {
        int i = (int) Math.floor((x - r[0]) / (r[1] - r[0]) * n);
        return Math.max(0, Math.min(n - 1, i));
    }

    /** The variable named {@code name}, or null. */
    public Variable variable(String name) {
        for (Variable v : variables) {
            if (v.name().equals(name)) {
                return v;
            }
        }
        return null;
    }

    /** The q-state and action pairs without a sample. */
    public int emptyPairs() {
        int n = 0;
        for (QStateSamples q : qstates) {
            for (int c : q.perAction()) {
                n += c == 0 ? 1 : 0;
            }
        }
        return n;
    }

    // ------------------------------------------------------------------------------------ files

    private static final ObjectMapper MAPPER = Json.MAPPER;

    /** Writes these diagnostics to {@code file} atomically. */
    public void write(Path file, boolean force) {
        OutputFiles.writeString(file, force, json());
    }

    /** The JSON text of these diagnostics. */
    public String json() {
        try {
            return MAPPER.writeValueAsString(this) + "\n";
        } catch (JsonProcessingException e) {
            throw new IllegalStateException(e);
        }
    }

    /**
     * Reads a {@code diagnostics.json}.
     *
     * @throws InvalidInputException naming the file when it is not one
     */
    public static Diagnostics read(Path file) {
        Diagnostics d;
        try {
            if (Files.size(file) > 64L << 20) {
                throw new InvalidInputException(file + ": larger than 64 MiB, not a " + FORMAT + " file");
            }
            d = Json.strictPrimitives(Diagnostics.class).readValue(file.toFile());
        } catch (IOException | RuntimeException e) {
            if (e instanceof InvalidInputException ie) {
                throw ie;
            }
            throw new InvalidInputException(file + ": not a " + FORMAT + " file ("
                    + io.github.qualmdp.files.Quote.oneLine(String.valueOf(e.getMessage())) + ")", e);
        }
        if (d == null || !FORMAT.equals(d.format())) {
            throw new InvalidInputException(file + ": format is not " + FORMAT);
        }
        Coverage c = d.coverage();
        if (c != null && (c.counts().length == 0 || !(c.xMax() > c.xMin()) || !(c.yMax() > c.yMin())
                || Arrays.stream(c.counts()).anyMatch(col -> col == null || col.length != c.counts()[0].length))) {
            throw new InvalidInputException(file + ": $.coverage: expected a rectangular raster over a range");
        }
        return d;
    }
}
