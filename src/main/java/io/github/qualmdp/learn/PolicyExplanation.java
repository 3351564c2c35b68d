package io.github.qualmdp.learn;

import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.QNode;
import io.github.qualmdp.qtree.QState;
import io.github.qualmdp.qtree.QTree;

import java.util.ArrayList;
import java.util.List;

/**
 * The policy as rules a person reads ({@code qualmdp explain}, and the policy section of
 * {@code report.md}): one line per q-state, its box and mean reward, its action, the values and the
 * samples behind it. A q-state's action is counted over its factored states that the solver kept (seen in the data
 * or reachable from them), its value ranges over the same states, its samples are those that fell
 * in its box. Where every q-state under one split of the Q-tree takes one action in all its kept
 * states, they are one rule: their union is the split's box, so the merged line is exact. Equal
 * models give equal text.
 */
public final class PolicyExplanation {
    private final ModelView view;
    private final QTree tree;
    private final int per;

    private PolicyExplanation(ModelView view) {
        this.view = view;
        this.tree = view.policy().abstraction().qtree();
        this.per = view.policy().states() / tree.size();
    }

    /** One rule: the q-states it covers (ids {@code first..last}) and its line of text. */
    public record Rule(int first, int last, String text) {
    }

    /** The rules of {@code view}'s policy, in the Q-tree's order. */
    public static List<Rule> rules(ModelView view) {
        PolicyExplanation e = new PolicyExplanation(view);
        List<Rule> out = new ArrayList<>();
        Box d = e.tree.domain();
        e.walk(e.tree.root(), d.lo(), d.hi(), out);
        return out;
    }

    /** The rules as Markdown list items, one a line. */
    public static String text(ModelView view) {
        StringBuilder b = new StringBuilder();
        for (Rule r : rules(view)) {
            b.append("- ").append(r.text()).append('\n');
        }
        return b.toString();
    }

    /** The single action all kept states of the subtree take, -1 when none or several, -2 when none is kept. */
    private int uniform(QNode n) {
        if (n instanceof QNode.Leaf l) {
            int a = -2;
            for (int s = l.state().id() * per; s < (l.state().id() + 1) * per; s++) {
                if (view.policy().solverAction(s) >= 0) {
                    int x = view.policy().actionOfState(s);
                    if (a >= 0 && a != x) {
                        return -1;
                    }
                    a = x;
                }
            }
            return a;
        }
        QNode.Split s = (QNode.Split) n;
        int a = uniform(s.le());
        return a >= 0 && a == uniform(s.gt()) ? a : -1;
    }

    private void walk(QNode n, double[] lo, double[] hi, List<Rule> out) {
        if (n instanceof QNode.Split s && uniform(n) < 0) {
            double[] h = hi.clone();
            h[s.var()] = Math.min(h[s.var()], s.threshold());
            walk(s.le(), lo, h, out);
            double[] l = lo.clone();
            l[s.var()] = Math.max(l[s.var()], s.threshold());
            walk(s.gt(), l, hi, out);
            return;
        }
        List<QState> leaves = new ArrayList<>();
        leaves(n, leaves);
        out.add(rule(leaves, new Box(lo, hi)));
    }

    private static void leaves(QNode n, List<QState> out) {
        if (n instanceof QNode.Leaf l) {
            out.add(l.state());
        } else {
            QNode.Split s = (QNode.Split) n;
            leaves(s.le(), out);
            leaves(s.gt(), out);
        }
    }

    /** The q-states' mean rewards: one value, a range, or n/a where no sample fell. */
    private static String rewards(List<QState> qs) {
        double lo = Double.POSITIVE_INFINITY;
        double hi = Double.NEGATIVE_INFINITY;
        boolean none = false;
        for (QState q : qs) {
            if (Double.isNaN(q.reward())) {
                none = true;
            } else {
                lo = Math.min(lo, q.reward());
                hi = Math.max(hi, q.reward());
            }
        }
        if (lo > hi) {
            return "n/a";
        }
        String r = ModelReport.num(lo).equals(ModelReport.num(hi)) ? ModelReport.num(lo)
                : ModelReport.num(lo) + " to " + ModelReport.num(hi);
        return none ? r + ", n/a where no sample fell" : r;
    }

    private Rule rule(List<QState> qs, Box box) {
        List<String> names = view.policy().actionNames();
        int[] n = new int[names.size()];
        int kept = 0;
        int samples = 0;
        double min = Double.POSITIVE_INFINITY;
        double max = Double.NEGATIVE_INFINITY;
        for (QState q : qs) {
            samples += q.count();
            for (int s = q.id() * per; s < (q.id() + 1) * per; s++) {
                if (view.policy().solverAction(s) >= 0) {
                    n[view.policy().actionOfState(s)]++;
                    kept++;
                    min = Math.min(min, view.valueOfState(s));
                    max = Math.max(max, view.valueOfState(s));
                }
            }
        }
        QState first = qs.get(0);
        QState last = qs.get(qs.size() - 1);
        StringBuilder b = new StringBuilder(first.name());
        if (qs.size() > 1) {
            b.append(qs.size() == 2 ? ", " : " to ").append(last.name());
        }
        b.append(" (").append(ModelReport.box(tree, box)).append("; reward ").append(rewards(qs)).append("): ");
        if (kept == 0) {
            b.append("no factored state kept (no sample reaches it)");
        } else {
            b.append(ModelReport.counts(n, names, kept)).append("; value ").append(ModelReport.num(min));
            if (!ModelReport.num(max).equals(ModelReport.num(min))) {
                b.append(" to ").append(ModelReport.num(max));
            }
        }
        b.append("; ").append(samples).append(samples == 1 ? " sample" : " samples");
        return new Rule(first.id(), last.id(), b.toString());
    }
}
