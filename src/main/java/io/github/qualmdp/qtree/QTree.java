package io.github.qualmdp.qtree;

import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.TransitionSchema;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import java.util.Objects;

/**
 * The Q-tree (paper §4.1, step 2): an immutable binary tree over continuous variables whose
 * leaves are the q-states. A split sends {@code value <= threshold} to {@code le} and
 * {@code value > threshold} to {@code gt}; each leaf's {@link Box} is the region of its path,
 * clipped to the {@link #domain()} (see {@link Box} for the open/closed bounds).
 *
 * <p>Invariants, checked by the constructor: leaf ids are {@code 0..n-1} in tree order (depth
 * first, {@code le} before {@code gt}), leaf names are {@code q<id>}, leaf boxes equal their
 * paths' boxes. Use {@link #of} to build one from a tree whose leaves have arbitrary ids and
 * boxes. {@link #lookup(double[])} is total: a point outside the domain goes to the leaf whose
 * unclipped region holds it.
 */
public final class QTree {
    private final List<String> variables;
    private final Box domain;
    private final QNode root;
    private final List<QState> states;
    // flattened tree for lookup: node i is a split when leafId[i] < 0
    private final int[] var;
    private final double[] thr;
    private final int[] le;
    private final int[] gt;
    private final int[] leafId;
    private final int depth;
    private volatile SchemaMap schemaMap;

    private record SchemaMap(TransitionSchema schema, int[] index) {
    }

    /**
     * A Q-tree, checked.
     *
     * @param variables names of the variables a point is indexed by (base names, e.g. {@code x})
     * @param domain    finite closed bounds per variable
     * @param root      the tree; leaves must satisfy the invariants above
     */
    public QTree(List<String> variables, Box domain, QNode root) {
        this.variables = List.copyOf(variables);
        this.domain = Objects.requireNonNull(domain, "domain");
        this.root = Objects.requireNonNull(root, "root");
        if (this.variables.isEmpty()) {
            throw new IllegalArgumentException("a Q-tree needs at least one variable");
        }
        if (this.variables.stream().distinct().count() != this.variables.size()) {
            throw new IllegalArgumentException("duplicate Q-tree variables " + variables);
        }
        if (domain.dimensions() != this.variables.size()) {
            throw new IllegalArgumentException("domain has " + domain.dimensions() + " dimensions for "
                    + this.variables.size() + " variables");
        }
        Box.domain(domain.lo(), domain.hi());
        List<QState> leaves = new ArrayList<>();
        int[] nodes = {0};
        int d = check(root, pathBox(), leaves, nodes, 0);
        this.states = Collections.unmodifiableList(leaves);
        this.depth = d;
        int n = nodes[0];
        var = new int[n];
        thr = new double[n];
        le = new int[n];
        gt = new int[n];
        leafId = new int[n];
        flatten(root, new int[] {0});
    }

    private double[][] pathBox() {
        double[] lo = new double[variables.size()];
        double[] hi = new double[variables.size()];
        Arrays.fill(lo, Double.NEGATIVE_INFINITY);
        Arrays.fill(hi, Double.POSITIVE_INFINITY);
        return new double[][] {lo, hi};
    }

    private int check(QNode node, double[][] path, List<QState> leaves, int[] nodes, int level) {
        nodes[0]++;
        if (node instanceof QNode.Leaf l) {
            QState s = l.state();
            int id = leaves.size();
            if (s.id() != id) {
                throw new IllegalArgumentException("leaf " + s.name() + " has id " + s.id() + ", expected " + id
                        + " (tree order)");
            }
            if (!s.name().equals(QState.nameOf(id))) {
                throw new IllegalArgumentException("leaf " + id + " is named " + s.name() + ", expected "
                        + QState.nameOf(id));
            }
            Box expected = clip(path);
            if (!s.box().equals(expected)) {
                throw new IllegalArgumentException("leaf " + s.name() + " has box " + s.box() + ", its path gives "
                        + expected);
            }
            leaves.add(s);
            return level;
        }
        QNode.Split sp = (QNode.Split) node;
        if (sp.var() >= variables.size()) {
            throw new IllegalArgumentException("split on variable " + sp.var() + ", the Q-tree has "
                    + variables.size());
        }
        int v = sp.var();
        double oldHi = path[1][v];
        double oldLo = path[0][v];
        path[1][v] = Math.min(oldHi, sp.threshold());
        int a = check(sp.le(), path, leaves, nodes, level + 1);
        path[1][v] = oldHi;
        path[0][v] = Math.max(oldLo, sp.threshold());
        int b = check(sp.gt(), path, leaves, nodes, level + 1);
        path[0][v] = oldLo;
        return Math.max(a, b);
    }

    private Box clip(double[][] path) {
        int k = variables.size();
        double[] lo = new double[k];
        double[] hi = new double[k];
        for (int v = 0; v < k; v++) {
            lo[v] = Math.max(path[0][v], domain.lo(v));
            hi[v] = Math.min(path[1][v], domain.hi(v));
        }
        return new Box(lo, hi);
    }

    private int flatten(QNode node, int[] next) {
        int i = next[0]++;
        if (node instanceof QNode.Leaf l) {
            leafId[i] = l.state().id();
            return i;
        }
        QNode.Split sp = (QNode.Split) node;
        leafId[i] = -1;
        var[i] = sp.var();
        thr[i] = sp.threshold();
        le[i] = flatten(sp.le(), next);
        gt[i] = flatten(sp.gt(), next);
        return i;
    }

    /**
     * A Q-tree with the structure of {@code shape}: leaf ids, names and boxes are recomputed in
     * tree order; each leaf keeps its reward and count.
     */
    public static QTree of(List<String> variables, Box domain, QNode shape) {
        QTree probe = new Builder(variables, domain).tree(shape);
        return probe;
    }

    /** Rebuilds leaves in tree order with fresh ids, names and boxes. */
    private static final class Builder {
        final List<String> variables;
        final Box domain;
        int next;

        Builder(List<String> variables, Box domain) {
            this.variables = List.copyOf(variables);
            this.domain = domain;
        }

        QTree tree(QNode shape) {
            int k = variables.size();
            double[] lo = new double[k];
            double[] hi = new double[k];
            Arrays.fill(lo, Double.NEGATIVE_INFINITY);
            Arrays.fill(hi, Double.POSITIVE_INFINITY);
            return new QTree(variables, domain, rebuild(shape, lo, hi));
        }

        QNode rebuild(QNode node, double[] lo, double[] hi) {
            if (node instanceof QNode.Leaf l) {
                int id = next++;
                double[] cl = new double[lo.length];
                double[] ch = new double[lo.length];
                for (int v = 0; v < lo.length; v++) {
                    cl[v] = Math.max(lo[v], domain.lo(v));
                    ch[v] = Math.min(hi[v], domain.hi(v));
                }
                return new QNode.Leaf(new QState(id, QState.nameOf(id), new Box(cl, ch), l.state().reward(),
                        l.state().count()));
            }
            QNode.Split sp = (QNode.Split) node;
            int v = sp.var();
            if (v >= lo.length) {
                throw new IllegalArgumentException("split on variable " + v + ", the Q-tree has " + lo.length);
            }
            double oldHi = hi[v];
            double oldLo = lo[v];
            hi[v] = Math.min(oldHi, sp.threshold());
            QNode a = rebuild(sp.le(), lo, hi);
            hi[v] = oldHi;
            lo[v] = Math.max(oldLo, sp.threshold());
            QNode b = rebuild(sp.gt(), lo, hi);
            lo[v] = oldLo;
            return new QNode.Split(v, sp.threshold(), a, b);
        }
    }

    /** A placeholder leaf for {@link #of}: its id, name and box are replaced. */
    public static QNode.Leaf leaf(double reward, int count) {
        return new QNode.Leaf(new QState(0, "q", new Box(new double[0], new double[0]), reward, count));
    }

    /**
     * A uniform grid as a Q-tree: on each variable the cell boundaries are the multiples
     * {@code k * cellSize} strictly inside {@code (lo, hi)} ({@link UniformGrid}). Rewards are NaN
     * and counts 0 until {@link #withStatistics}.
     */
    public static QTree uniformGrid(List<String> variables, double[] lo, double[] hi, double cellSize) {
        return UniformGrid.of(variables, lo, hi, cellSize);
    }

    /** A uniform grid with a cell size of its own on every variable ({@link UniformGrid}). */
    public static QTree uniformGrid(List<String> variables, double[] lo, double[] hi, double[] cellSizes) {
        return UniformGrid.of(variables, lo, hi, cellSizes);
    }

    /**
     * This tree with leaf {@code stateId} replaced by a split of {@code var} at {@code threshold};
     * the threshold must lie strictly inside the leaf's box on that variable. Ids are renumbered in
     * tree order: leaves before the split one keep theirs, the split leaf's {@code le} half takes
     * its id, the {@code gt} half the next, later leaves move up by one. Both halves keep the old
     * leaf's reward with count 0; call {@link #withStatistics} to recount.
     */
    public QTree split(int stateId, int var, double threshold) {
        QState s = state(stateId);
        if (var < 0 || var >= variables.size()) {
            throw new IllegalArgumentException("variable " + var + " out of range [0, " + variables.size() + ")");
        }
        if (!(threshold > s.box().lo(var) && threshold < s.box().hi(var))) {
            throw new IllegalArgumentException("threshold " + threshold + " is not strictly inside "
                    + s.name() + "'s interval [" + s.box().lo(var) + ", " + s.box().hi(var) + "] on "
                    + variables.get(var));
        }
        QNode replaced = replace(root, stateId, new QNode.Split(var, threshold, leaf(s.reward(), 0),
                leaf(s.reward(), 0)));
        return of(variables, domain, replaced);
    }

    private static QNode replace(QNode node, int id, QNode with) {
        if (node instanceof QNode.Leaf l) {
            return l.state().id() == id ? with : l;
        }
        QNode.Split sp = (QNode.Split) node;
        return new QNode.Split(sp.var(), sp.threshold(), replace(sp.le(), id, with), replace(sp.gt(), id, with));
    }

    /**
     * This tree without the splits that leave a side narrower than {@code minWidth} on their
     * variable (within the node's box, clipped to the domain): such a node is replaced by its wider
     * child's subtree, which then covers the node's whole box, unless the narrow side holds a
     * reward above the wider side's highest or below its lowest: a small goal or pit among the
     * background is kept, a sliver whose rewards its sibling also holds (a step of the staircase
     * J48 draws along a round region's edge) goes. Leaves keep their reward and count (call {@link #withStatistics} to recount);
     * the tree itself when no split goes.
     */
    public QTree withoutThinSplits(double minWidth) {
        if (!(minWidth > 0)) {
            return this;
        }
        double[] lo = domain.lo();
        double[] hi = domain.hi();
        QNode pruned = prune(root, lo, hi, minWidth);
        return pruned == root ? this : of(variables, domain, pruned);
    }

    /**
     * This tree cut back to at most {@code maxLeaves} leaves by merging subtrees (at least one leaf):
     * from the root down, the node that holds the most samples (leaf counts, as
     * {@link #withStatistics} leaves them; ties in tree order) is split as this tree splits it, as
     * long as the leaves stay within the limit; every node not split becomes one leaf. So the
     * splits kept are the tree's top ones where the data is. Leaves are placeholders (reward NaN,
     * count 0): call {@link #withStatistics}. The tree itself when it has at most {@code maxLeaves}.
     */
    public QTree truncated(int maxLeaves) {
        if (maxLeaves < 1) {
            throw new IllegalArgumentException("maxLeaves must be >= 1, got " + maxLeaves);
        }
        if (size() <= maxLeaves) {
            return this;
        }
        java.util.Map<QNode, Long> counts = new java.util.IdentityHashMap<>();
        count(root, counts);
        java.util.Set<QNode> split = java.util.Collections.newSetFromMap(new java.util.IdentityHashMap<>());
        java.util.Map<QNode, Integer> order = new java.util.IdentityHashMap<>();
        java.util.PriorityQueue<QNode> frontier = new java.util.PriorityQueue<>((a, b) -> {
            int c = Long.compare(counts.get(b), counts.get(a));
            return c != 0 ? c : Integer.compare(order.get(a), order.get(b));
        });
        order.put(root, 0);
        frontier.add(root);
        int leaves = 1;
        while (!frontier.isEmpty() && leaves < maxLeaves) {
            QNode n = frontier.poll();
            if (n instanceof QNode.Split sp) {
                split.add(sp);
                order.put(sp.le(), order.size());
                order.put(sp.gt(), order.size());
                frontier.add(sp.le());
                frontier.add(sp.gt());
                leaves++;
            }
        }
        return of(variables, domain, keep(root, split));
    }

    private static long count(QNode n, java.util.Map<QNode, Long> counts) {
        long c = n instanceof QNode.Leaf l ? l.state().count()
                : count(((QNode.Split) n).le(), counts) + count(((QNode.Split) n).gt(), counts);
        counts.put(n, c);
        return c;
    }

    private static QNode keep(QNode n, java.util.Set<QNode> split) {
        if (!split.contains(n)) {
            return leaf(Double.NaN, 0);
        }
        QNode.Split sp = (QNode.Split) n;
        return new QNode.Split(sp.var(), sp.threshold(), keep(sp.le(), split), keep(sp.gt(), split));
    }

    /** Whether every reward of {@code thin}'s leaves lies within the range of {@code kept}'s. */
    private static boolean within(QNode thin, QNode kept) {
        double[] t = rewardRange(thin);
        double[] k = rewardRange(kept);
        return t[0] >= k[0] && t[1] <= k[1];
    }

    /** The lowest and highest finite reward of the leaves under {@code node} (+inf, -inf when none). */
    private static double[] rewardRange(QNode node) {
        if (node instanceof QNode.Leaf l) {
            double r = l.state().reward();
            return Double.isFinite(r) ? new double[] {r, r}
                    : new double[] {Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY};
        }
        QNode.Split sp = (QNode.Split) node;
        double[] a = rewardRange(sp.le());
        double[] b = rewardRange(sp.gt());
        return new double[] {Math.min(a[0], b[0]), Math.max(a[1], b[1])};
    }

    private static QNode prune(QNode node, double[] lo, double[] hi, double minWidth) {
        if (node instanceof QNode.Leaf) {
            return node;
        }
        QNode.Split sp = (QNode.Split) node;
        int v = sp.var();
        double t = sp.threshold();
        double below = Math.min(t, hi[v]) - lo[v];
        double above = hi[v] - Math.max(t, lo[v]);
        if ((below < minWidth || above < minWidth)
                && within(below >= above ? sp.gt() : sp.le(), below >= above ? sp.le() : sp.gt())) {
            return prune(below >= above ? sp.le() : sp.gt(), lo, hi, minWidth);
        }
        double oldHi = hi[v];
        hi[v] = t;
        QNode a = prune(sp.le(), lo, hi, minWidth);
        hi[v] = oldHi;
        double oldLo = lo[v];
        lo[v] = t;
        QNode b = prune(sp.gt(), lo, hi, minWidth);
        lo[v] = oldLo;
        return a == sp.le() && b == sp.gt() ? sp : new QNode.Split(v, t, a, b);
    }

    /**
     * The same tree with each q-state's reward and count recomputed from {@code data}: a row counts
     * for the q-state of its state at t; reward is the mean reward of those rows (NaN when none).
     */
    public QTree withStatistics(TransitionDataset data) {
        int n = states.size();
        double[] sum = new double[n];
        int[] cnt = new int[n];
        int[] idx = schemaIndex(data.schema());
        double[][] cols = new double[idx.length][];
        for (int v = 0; v < idx.length; v++) {
            cols[v] = data.columnT(idx[v]);
        }
        double[] r = data.rewards();
        for (int row = 0; row < data.size(); row++) {
            int q = lookupColumns(cols, row);
            sum[q] += r[row];
            cnt[q]++;
        }
        return new QTree(variables, domain, restat(root, sum, cnt));
    }

    private static QNode restat(QNode node, double[] sum, int[] cnt) {
        if (node instanceof QNode.Leaf l) {
            QState s = l.state();
            int i = s.id();
            return new QNode.Leaf(new QState(i, s.name(), s.box(), cnt[i] == 0 ? Double.NaN : sum[i] / cnt[i], cnt[i]));
        }
        QNode.Split sp = (QNode.Split) node;
        return new QNode.Split(sp.var(), sp.threshold(), restat(sp.le(), sum, cnt), restat(sp.gt(), sum, cnt));
    }

    /** Variable names; a point's coordinates come in this order. */
    public List<String> variables() {
        return variables;
    }

    public Box domain() {
        return domain;
    }

    public QNode root() {
        return root;
    }

    /** The q-states in id order. */
    public List<QState> states() {
        return states;
    }

    /** Number of q-states. */
    public int size() {
        return states.size();
    }

    public QState state(int id) {
        if (id < 0 || id >= states.size()) {
            throw new IllegalArgumentException("q-state id " + id + " out of range [0, " + states.size() + ")");
        }
        return states.get(id);
    }

    /** Length of the longest root-to-leaf path, in splits. */
    public int depth() {
        return depth;
    }

    /** The id of the q-state of {@code point} (indexed as {@link #variables()}), in O(depth). */
    public int lookup(double[] point) {
        if (point.length != variables.size()) {
            throw new IllegalArgumentException("point has " + point.length + " coordinates, the Q-tree has "
                    + variables.size() + " variables");
        }
        int i = 0;
        while (leafId[i] < 0) {
            i = point[var[i]] <= thr[i] ? le[i] : gt[i];
        }
        return leafId[i];
    }

    /** The q-state of row {@code row}'s state at t (or at t+1 when {@code atT1}). */
    public int lookup(TransitionDataset data, int row, boolean atT1) {
        int[] idx = schemaIndex(data.schema());
        int i = 0;
        while (leafId[i] < 0) {
            int v = idx[var[i]];
            double x = atT1 ? data.valueT1(v, row) : data.valueT(v, row);
            i = x <= thr[i] ? le[i] : gt[i];
        }
        return leafId[i];
    }

    /** Lookup where {@code cols[v]} is the column of Q-tree variable v. */
    int lookupColumns(double[][] cols, int row) {
        int i = 0;
        while (leafId[i] < 0) {
            i = cols[var[i]][row] <= thr[i] ? le[i] : gt[i];
        }
        return leafId[i];
    }

    /**
     * Where each Q-tree variable sits in {@code schema}.
     *
     * @throws IllegalArgumentException when a variable is missing or not numeric
     */
    public int[] schemaIndex(TransitionSchema schema) {
        SchemaMap m = schemaMap;
        if (m != null && m.schema == schema) {
            return m.index;
        }
        int[] idx = new int[variables.size()];
        for (int v = 0; v < idx.length; v++) {
            idx[v] = schema.indexOf(variables.get(v));
            if (idx[v] < 0) {
                throw new IllegalArgumentException("the data have no state variable " + variables.get(v));
            }
            StateVariable sv = schema.variable(idx[v]);
            if (!sv.isNumeric()) {
                throw new IllegalArgumentException("state variable " + sv.name() + " is not numeric");
            }
        }
        schemaMap = new SchemaMap(schema, idx);
        return idx;
    }

    /** All split thresholds on variable {@code v}, sorted, without duplicates. */
    public double[] thresholds(int v) {
        return Arrays.stream(var.length == 0 ? new int[0] : indicesOfSplitsOn(v)).mapToDouble(i -> thr[i])
                .sorted().distinct().toArray();
    }

    private int[] indicesOfSplitsOn(int v) {
        return java.util.stream.IntStream.range(0, leafId.length).filter(i -> leafId[i] < 0 && var[i] == v)
                .toArray();
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof QTree t && variables.equals(t.variables) && domain.equals(t.domain)
                && root.equals(t.root);
    }

    @Override
    public int hashCode() {
        return Objects.hash(variables, domain, root);
    }

    @Override
    public String toString() {
        return "QTree" + variables + " with " + states.size() + " q-states, depth " + depth;
    }
}
