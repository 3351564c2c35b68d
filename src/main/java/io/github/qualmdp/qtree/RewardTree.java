package io.github.qualmdp.qtree;

import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.data.WekaSupport;

import java.util.ArrayList;
import java.util.List;

import weka.classifiers.trees.J48;
import weka.classifiers.trees.j48.C45Split;
import weka.classifiers.trees.j48.ClassifierSplitModel;
import weka.classifiers.trees.j48.ClassifierTree;
import weka.classifiers.trees.j48.Distribution;
import weka.core.Attribute;
import weka.core.DenseInstance;
import weka.core.Instance;
import weka.core.Instances;

/**
 * Step 1 and its conversion to step 2: a Weka J48 tree that predicts the reward class
 * ({@link RewardClasses}) from the reward variables at t, and the {@link QTree} with exactly
 * J48's structure and split points (read from J48's {@code m_root}, never from its text, which
 * rounds to 6 decimals). For every point the Q-tree's q-state has the class J48 predicts
 * ({@link #leafClass(int)} vs {@link #classify(double[])}).
 *
 * <p>A log with a single reward class gives a one-leaf tree without calling J48 (J48 cannot
 * learn a unary class).
 *
 * <p>A log of more rows than {@link J48Options#sampleLimit()} gives J48 a deterministic sample
 * stratified by reward class: every row of a class smaller than its share, and an equal share of
 * each larger class drawn without replacement in row order (seed {@value #SAMPLE_SEED}), each
 * sampled row weighted by its class's rows over its sampled rows, so that J48 counts every class as
 * in the whole log (its minimum leaf and split sizes included) while small reward regions keep all
 * their samples. The Q-tree's statistics and {@link #agreement()} are over every row.
 */
public final class RewardTree {
    /** Default limit on distinct reward classes before binning. */
    public static final int DEFAULT_MAX_CLASSES = 16;
    /** Seed of the sample J48 learns from on a large log. */
    public static final long SAMPLE_SEED = 1;

    private final List<String> variables;
    private final int[] schemaIndex;
    private final RewardClasses classes;
    private final J48Options options;
    private final Instances instances;
    private final ExposedJ48 j48;
    private final TransitionDataset data;
    private final QTree qtree;
    private final int[] leafClass;
    private final int sampleRows;
    private final double agreement;

    /** J48 with its tree in view. */
    static final class ExposedJ48 extends J48 {
        private static final long serialVersionUID = 1L;

        ClassifierTree root() {
            return m_root;
        }
    }

    private RewardTree(List<String> variables, int[] schemaIndex, RewardClasses classes, J48Options options,
                       Instances instances, ExposedJ48 j48, TransitionDataset data, Box domain, int[] rowClass) {
        this.variables = List.copyOf(variables);
        this.schemaIndex = schemaIndex;
        this.classes = classes;
        this.options = options;
        this.instances = instances;
        this.j48 = j48;
        this.data = data;
        List<Integer> cls = new ArrayList<>();
        QNode shape = j48 == null ? QTree.leaf(0, 0) : convert(j48.root(), cls);
        if (j48 == null) {
            cls.add(0);
        }
        this.leafClass = cls.stream().mapToInt(Integer::intValue).toArray();
        this.qtree = QTree.of(this.variables, domain, shape).withStatistics(data);
        this.sampleRows = instances.numInstances();
        double[][] cols = new double[schemaIndex.length][];
        for (int v = 0; v < cols.length; v++) {
            cols[v] = data.columnT(schemaIndex[v]);
        }
        long agree = 0;
        for (int r = 0; r < rowClass.length; r++) {
            if (leafClass[qtree.lookupColumns(cols, r)] == rowClass[r]) {
                agree++;
            }
        }
        this.agreement = rowClass.length == 0 ? 1 : agree / (double) rowClass.length;
    }

    /**
     * Learns the reward tree.
     *
     * @param data            the log
     * @param rewardVariables base names of the numeric state variables J48 may split on; empty means
     *                        every numeric state variable
     * @param maxClasses      limit on reward classes before binning (see {@link RewardClasses})
     * @param options         J48 settings
     * @throws IllegalArgumentException naming a reward variable that does not exist or is not numeric
     */
    public static RewardTree learn(TransitionDataset data, List<String> rewardVariables, int maxClasses,
                                   J48Options options) {
        return learn(data, rewardVariables, maxClasses, options, null);
    }

    /** As {@link #learn(TransitionDataset, List, int, J48Options)}, with the Q-tree's domain given (null: from the data). */
    public static RewardTree learn(TransitionDataset data, List<String> rewardVariables, int maxClasses,
                                   J48Options options, Box domain) {
        List<String> vars = resolveVariables(data.schema(), rewardVariables);
        int[] idx = vars.stream().mapToInt(data.schema()::indexOf).toArray();
        RewardClasses classes = RewardClasses.of(data.rewards(), maxClasses);
        double[] rw = data.rewards();
        int[] rowClass = new int[rw.length];
        for (int r = 0; r < rw.length; r++) {
            rowClass[r] = classes.classOf(rw[r]);
        }
        Instances inst = instances(data, vars, idx, classes, rowClass, options.sampleLimit());
        Box dom = domain != null ? domain : dataDomain(data, idx);
        if (dom.dimensions() != vars.size()) {
            throw new IllegalArgumentException("domain has " + dom.dimensions() + " dimensions for reward variables "
                    + vars);
        }
        ExposedJ48 j48 = null;
        if (classes.size() > 1) {
            j48 = new ExposedJ48();
            options.configure(j48);
            try {
                j48.buildClassifier(inst);
            } catch (Exception e) {
                throw new IllegalStateException("J48 failed: " + e.getMessage(), e);
            }
        }
        return new RewardTree(vars, idx, classes, options, inst, j48, data, dom, rowClass);
    }

    /** The reward variables: the given names checked, or every numeric state variable. */
    public static List<String> resolveVariables(TransitionSchema schema, List<String> names) {
        List<String> vars = new ArrayList<>();
        if (names == null || names.isEmpty()) {
            for (StateVariable v : schema.variables()) {
                if (v.isNumeric()) {
                    vars.add(v.name());
                }
            }
            if (vars.isEmpty()) {
                throw new IllegalArgumentException("the data have no numeric state variable to learn the reward from");
            }
            return vars;
        }
        for (String n : names) {
            int i = schema.indexOf(n);
            if (i < 0) {
                List<String> known = schema.variables().stream().map(StateVariable::name).toList();
                throw new IllegalArgumentException("reward variable '" + n + "' is not a state variable of the data "
                        + known);
            }
            if (!schema.variable(i).isNumeric()) {
                throw new IllegalArgumentException("reward variable '" + n + "' is not numeric");
            }
            if (vars.contains(n)) {
                throw new IllegalArgumentException("reward variable '" + n + "' named twice");
            }
            vars.add(n);
        }
        return vars;
    }

    /** The bounding box of the variables' values at t and at t+1; a variable's declared range instead where it has one. */
    public static Box dataDomain(TransitionDataset data, int[] schemaIndex) {
        double[] lo = new double[schemaIndex.length];
        double[] hi = new double[schemaIndex.length];
        for (int v = 0; v < schemaIndex.length; v++) {
            io.github.qualmdp.data.VariableRange declared = data.schema().variable(schemaIndex[v]).range();
            if (declared != null) {
                lo[v] = declared.lo();
                hi[v] = declared.hi();
                continue;
            }
            double a = Double.POSITIVE_INFINITY;
            double b = Double.NEGATIVE_INFINITY;
            for (double[] col : new double[][] {data.columnT(schemaIndex[v]), data.columnT1(schemaIndex[v])}) {
                for (double x : col) {
                    a = Math.min(a, x);
                    b = Math.max(b, x);
                }
            }
            lo[v] = a;
            hi[v] = b;
        }
        return Box.domain(lo, hi);
    }

    /**
     * J48's training set: the reward variables at t and the nominal reward class (last, class index
     * set), of every row or of the weighted stratified sample when the log has more than {@code limit}
     * rows ({@code limit} 0: every row).
     */
    static Instances instances(TransitionDataset data, List<String> vars, int[] idx, RewardClasses classes,
                               int[] rowClass, int limit) {
        WekaSupport.init();
        ArrayList<Attribute> atts = new ArrayList<>();
        for (String v : vars) {
            atts.add(new Attribute(v + StateVariable.AT_T));
        }
        atts.add(new Attribute(data.schema().rewardName(), new ArrayList<>(classes.names())));
        int n = data.size();
        int k = classes.size();
        long[] count = new long[k];
        for (int c : rowClass) {
            count[c]++;
        }
        long[] take = limit == 0 || n <= limit ? count : shares(count, limit);
        long total = 0;
        for (long t : take) {
            total += t;
        }
        Instances inst = new Instances("reward", atts, (int) total);
        inst.setClassIndex(vars.size());
        double[] weight = new double[k];
        for (int c = 0; c < k; c++) {
            weight[c] = take[c] == count[c] ? 1.0 : count[c] / (double) take[c];
        }
        long[] seen = new long[k];
        long[] taken = new long[k];
        java.util.SplittableRandom rnd = new java.util.SplittableRandom(SAMPLE_SEED);
        for (int row = 0; row < n; row++) {
            int c = rowClass[row];
            long left = count[c] - seen[c]++;
            long need = take[c] - taken[c];
            // selection sampling: each row of class c is taken with probability need / left
            if (need == 0 || need < left && rnd.nextLong(left) >= need) {
                continue;
            }
            taken[c]++;
            double[] vals = new double[vars.size() + 1];
            for (int v = 0; v < idx.length; v++) {
                vals[v] = data.valueT(idx[v], row);
            }
            vals[vars.size()] = c;
            inst.add(new DenseInstance(weight[c], vals));
        }
        return inst;
    }

    /**
     * Rows to take of each class, {@code limit} in all: a class smaller than an equal share of
     * what is left is taken whole, the larger ones share the rest equally (the first classes in
     * index order get the remainder).
     */
    static long[] shares(long[] count, int limit) {
        int k = count.length;
        Integer[] order = new Integer[k];
        for (int c = 0; c < k; c++) {
            order[c] = c;
        }
        java.util.Arrays.sort(order, (a, b) -> count[a] != count[b] ? Long.compare(count[a], count[b]) : a - b);
        long[] take = new long[k];
        long left = limit;
        int i = 0;
        for (; i < k; i++) {
            int c = order[i];
            if (count[c] * (k - i) > left) {
                break;
            }
            take[c] = count[c];
            left -= count[c];
        }
        int big = k - i;
        if (big > 0) {
            int[] rest = new int[big];
            for (int j = 0; j < big; j++) {
                rest[j] = order[i + j];
            }
            java.util.Arrays.sort(rest);
            for (int j = 0; j < big; j++) {
                take[rest[j]] = left / big + (j < left % big ? 1 : 0);
            }
        }
        return take;
    }

    private static QNode convert(ClassifierTree tree, List<Integer> cls) {
        if (tree.isLeaf()) {
            cls.add(tree.getLocalModel().distribution().maxClass());
            return QTree.leaf(0, 0);
        }
        ClassifierSplitModel model = tree.getLocalModel();
        if (!(model instanceof C45Split split) || model.numSubsets() != 2) {
            throw new IllegalStateException("unexpected J48 split model " + model.getClass().getName());
        }
        ClassifierTree[] sons = tree.getSons();
        QNode[] kids = new QNode[2];
        for (int s = 0; s < 2; s++) {
            Distribution d = sons[s].isLeaf() ? sons[s].getLocalModel().distribution() : null;
            if (d != null && d.total() <= 0) {
                // an empty son: J48 predicts from the parent's distribution of that subset
                cls.add(model.distribution().maxClass(s));
                kids[s] = QTree.leaf(0, 0);
            } else {
                kids[s] = convert(sons[s], cls);
            }
        }
        return new QNode.Split(split.attIndex(), split.splitPoint(), kids[0], kids[1]);
    }

    /** The reward variables (base names), the Q-tree's variable order. */
    public List<String> variables() {
        return variables;
    }

    /** Where each reward variable sits in the data's schema. */
    public int[] schemaIndex() {
        return schemaIndex.clone();
    }

    public RewardClasses classes() {
        return classes;
    }

    public J48Options options() {
        return options;
    }

    /** The Q-tree over the domain given to {@link #learn}, with statistics from the training log. */
    public QTree qtree() {
        return qtree;
    }

    /** The reward class J48 predicts in q-state {@code id}. */
    public int leafClass(int id) {
        return leafClass[id];
    }

    /**
     * J48's training set (reward variables at t, nominal reward class; on a large log the weighted
     * sample): the content of {@code reward.arff}.
     */
    public Instances instances() {
        return instances;
    }

    /** Rows J48 learned from (all of the log's, or the sample's). */
    public int sampleRows() {
        return sampleRows;
    }

    /** True when J48 learned from a sample of the log. */
    public boolean sampled() {
        return sampleRows < data.size();
    }

    /** Share of all the log's rows whose reward class is the one the tree gives their position at t. */
    public double agreement() {
        return agreement;
    }

    /** One line: the rows J48 learned from and the tree's agreement with every row. */
    public String summary() {
        return String.format(java.util.Locale.ROOT, "reward tree: J48 on %s, agrees with %.4f%% of all %,d rows",
                sampled() ? String.format(java.util.Locale.ROOT, "a stratified sample of %,d rows", sampleRows)
                        : "every row", 100 * agreement, data.size());
    }

    /** The trained J48, or null when the log held a single reward class. */
    public J48 j48() {
        return j48;
    }

    /** J48's predicted class for {@code point} (indexed as {@link #variables()}); 0 without J48. */
    public int classify(double[] point) {
        if (j48 == null) {
            return 0;
        }
        double[] vals = new double[point.length + 1];
        System.arraycopy(point, 0, vals, 0, point.length);
        vals[point.length] = weka.core.Utils.missingValue();
        Instance in = new DenseInstance(1.0, vals);
        in.setDataset(instances);
        try {
            return (int) j48.classifyInstance(in);
        } catch (Exception e) {
            throw new IllegalStateException("J48 failed to classify: " + e.getMessage(), e);
        }
    }

    /** The training log. */
    TransitionDataset data() {
        return data;
    }
}
