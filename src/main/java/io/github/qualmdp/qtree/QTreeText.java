package io.github.qualmdp.qtree;

/**
 * The Q-tree as readable text ({@code qtree.txt}), in J48's indented style but with
 * full-precision thresholds ({@code Double.toString}, which reads back exactly):
 * <pre>
 * x &lt;= 4.990000000000001
 * |   y &lt;= 2.5: q0 reward=10.0 count=123 box x [0.0, 4.990000000000001] y [0.0, 2.5]
 * |   y &gt; 2.5: q1 …
 * x &gt; 4.990000000000001: q2 …
 * </pre>
 * Variables appear by base name (a Q-tree applies to the state at t and at t+1). Box intervals
 * print as {@code [lo, hi]} when closed below (at the domain's bound) and {@code (lo, hi]} otherwise.
 */
public final class QTreeText {
    private QTreeText() {
    }

    /** The text, ending with a summary line. */
    public static String format(QTree tree) {
        StringBuilder b = new StringBuilder();
        node(tree, tree.root(), 0, b);
        b.append('\n').append("Number of q-states: ").append(tree.size()).append('\n');
        b.append("Depth: ").append(tree.depth()).append('\n');
        b.append("Domain:");
        for (int v = 0; v < tree.variables().size(); v++) {
            b.append(' ').append(tree.variables().get(v)).append(" [").append(tree.domain().lo(v)).append(", ")
                    .append(tree.domain().hi(v)).append(']');
        }
        return b.append('\n').toString();
    }

    private static void node(QTree tree, QNode n, int level, StringBuilder b) {
        if (n instanceof QNode.Leaf l) {
            b.append(leaf(tree, l.state())).append('\n');
            return;
        }
        QNode.Split s = (QNode.Split) n;
        String name = tree.variables().get(s.var());
        for (int side = 0; side < 2; side++) {
            QNode kid = side == 0 ? s.le() : s.gt();
            b.append("|   ".repeat(level)).append(name).append(side == 0 ? " <= " : " > ").append(s.threshold());
            if (kid instanceof QNode.Leaf) {
                b.append(": ");
                node(tree, kid, level + 1, b);
            } else {
                b.append('\n');
                node(tree, kid, level + 1, b);
            }
        }
    }

    /** One leaf: {@code q3 reward=… count=… box x (…, …] y […, …]}. */
    public static String leaf(QTree tree, QState s) {
        StringBuilder b = new StringBuilder();
        b.append(s.name()).append(" reward=").append(s.reward()).append(" count=").append(s.count()).append(" box");
        for (int v = 0; v < tree.variables().size(); v++) {
            boolean closed = s.box().lo(v) == tree.domain().lo(v);
            b.append(' ').append(tree.variables().get(v)).append(' ').append(closed ? '[' : '(')
                    .append(s.box().lo(v)).append(", ").append(s.box().hi(v)).append(']');
        }
        return b.toString();
    }
}
