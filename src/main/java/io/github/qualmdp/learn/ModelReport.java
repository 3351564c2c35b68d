package io.github.qualmdp.learn;

import io.github.qualmdp.bn.Cpt;
import io.github.qualmdp.bn.Dbn;
import io.github.qualmdp.bn.DbnLearner;
import io.github.qualmdp.qtree.QState;
import io.github.qualmdp.qtree.QTree;
import io.github.qualmdp.qtree.QTreeText;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * The parts of a folder's {@code report.md} that need no simulator, in Markdown: the Q-tree, the
 * learned DBN structures in words, the policy in words (the action of each q-state), and the data
 * diagnostics ({@link Diagnostics}); and the whole report of {@code learn}. Holds no timings, so
 * equal inputs give equal bytes.
 */
public final class ModelReport {
    /** Most q-states listed one by one (policy, samples); larger models get a summary. */
    public static final int MAX_LISTED = 120;

    private ModelReport() {
    }

    /**
     * The report of {@code learn}: the log, the models' sizes, the Q-tree, the policy and structures
     * in words, and the diagnostics.
     *
     * @param log      the log as given
     * @param discount the discount the models were solved with
     * @param models   the qualitative model first, then the grid baseline if any
     * @param d        the qualitative model's diagnostics
     */
    public static String learn(String log, double discount, List<LearnedModel> models, Diagnostics d) {
        LearnedModel q = models.get(0);
        StringBuilder b = new StringBuilder();
        b.append("# qualmdp learn: ").append(log).append("\n\n");
        b.append("Learned from a log alone (no simulator, so no oracle and no score): ").append(d.rows())
                .append(" transitions, ").append(d.actions().size()).append(" actions (")
                .append(String.join(", ", d.actions())).append("), the reward taken as that of the state at ")
                .append(d.rewardFit().used().equals("t1") ? "t+1" : "t").append(", discount ").append(discount)
                .append(".\n\n");
        b.append("| model | q-states / cells | factored states | non-zero transitions | sweeps |\n");
        b.append("|---|---:|---:|---:|---:|\n");
        for (LearnedModel m : models) {
            b.append("| ").append(m.kind().label()).append(" | ").append(m.qStates()).append(" | ").append(m.states())
                    .append(" | ").append(m.nonZeros()).append(" | ").append(m.solution().iterations()).append(" |\n");
        }
        b.append('\n');
        b.append(qtree(q));
        b.append("## Policy (qualitative model)\n\n").append(policy(q)).append('\n');
        b.append(diagnostics(d));
        b.append("## Learned transition structures (qualitative model)\n\n").append(structures(q));
        for (LearnedModel m : models.subList(1, models.size())) {
            b.append("\n## Learned transition structures (").append(m.kind().label()).append(" model)\n\n")
                    .append(structures(m));
        }
        return b.toString();
    }

    /** The Q-tree section. */
    public static String qtree(LearnedModel m) {
        return "## Q-tree (qualitative model)\n\n" + treeBlock(m.abstraction().qtree(), "`qtree.txt` and `qtree.json`");
    }

    /**
     * A Q-tree as a fenced text block, or past {@value #MAX_LISTED} q-states one line that says
     * where the tree is ({@code where}): a smooth reward gives J48 thousands of leaves, and a
     * report of a pendulum's log was a megabyte of tree.
     */
    public static String treeBlock(QTree t, String where) {
        if (t.size() <= MAX_LISTED) {
            return "```\n" + QTreeText.format(t) + "```\n\n";
        }
        return t.size() + " q-states, more than the " + MAX_LISTED + " a report lists: the tree is in " + where
                + ".\n\n";
    }

    /** Each action's DBN in words: every t+1 node with its parents. */
    public static String structures(LearnedModel m) {
        StringBuilder b = new StringBuilder();
        for (DbnLearner.Learned l : m.dbns()) {
            Dbn d = l.dbn();
            b.append("- **").append(d.action()).append("**: ");
            List<String> parts = new ArrayList<>();
            for (int i = 0; i < d.sliceSize(); i++) {
                Cpt c = d.cptOf(i);
                List<String> ps = new ArrayList<>();
                for (int p : c.parents()) {
                    ps.add(d.nodes().get(p).name());
                }
                parts.add(d.nodes().get(c.node()).name() + " depends on "
                        + (ps.isEmpty() ? "nothing" : String.join(", ", ps)));
            }
            b.append(String.join("; ", parts)).append(".\n");
        }
        return b.toString();
    }

    /**
     * The policy in words ({@link PolicyExplanation}): for each q-state its box, its action over
     * the factored states that the solver kept, their values and its samples, q-states under one
     * split that take one action merged; a model of more than {@link #MAX_LISTED} rules gets a summary.
     */
    public static String policy(LearnedModel m) {
        ModelView view = ModelView.of(m);
        List<PolicyExplanation.Rule> rules = PolicyExplanation.rules(view);
        CompiledPolicy p = m.policy();
        List<String> names = p.actionNames();
        StringBuilder b = new StringBuilder();
        if (rules.size() > MAX_LISTED) {
            int[] total = new int[names.size()];
            for (int s = 0; s < p.states(); s++) {
                if (m.mdp().isIncluded(s)) {
                    total[p.actionOfState(s)]++;
                }
            }
            return b.append(m.abstraction().qtree().size()).append(" q-states in ").append(rules.size())
                    .append(" rules; actions over the kept factored states: ")
                    .append(counts(total, names, java.util.Arrays.stream(total).sum())).append(".\n").toString();
        }
        b.append("Each q-state's action over its factored states (q-state × the other factors) that the solver "
                + "kept, i.e. seen in the data or reachable from them, with their values and the q-state's samples; "
                + "q-states under one split of the Q-tree that take one action are one rule (`qualmdp explain` "
                + "prints the same):\n\n");
        return b.append(PolicyExplanation.text(view)).toString();
    }

    static String counts(int[] n, List<String> names, int kept) {
        List<Integer> order = new ArrayList<>();
        for (int a = 0; a < n.length; a++) {
            if (n[a] > 0) {
                order.add(a);
            }
        }
        order.sort((x, y) -> n[y] != n[x] ? Integer.compare(n[y], n[x]) : Integer.compare(x, y));
        if (order.size() == 1) {
            return "**" + names.get(order.get(0)) + "**" + (kept > 1 ? " (all " + kept + ")" : "");
        }
        List<String> parts = new ArrayList<>();
        for (int a : order) {
            parts.add((parts.isEmpty() ? "**" + names.get(a) + "**" : names.get(a)) + " in " + n[a]);
        }
        return String.join(", ", parts) + " of " + kept;
    }

    /** A q-state's box as constraints, e.g. {@code x <= 2.5, 3 < y <= 7} ({@code everywhere} for the whole domain). */
    public static String box(QTree t, QState q) {
        return box(t, q.box());
    }

    /** A box of {@code t}'s variables as constraints ({@code everywhere} for the whole domain). */
    public static String box(QTree t, io.github.qualmdp.qtree.Box box) {
        List<String> parts = new ArrayList<>();
        for (int v = 0; v < t.variables().size(); v++) {
            double lo = box.lo(v);
            double hi = box.hi(v);
            boolean hasLo = lo > t.domain().lo(v);
            boolean hasHi = hi < t.domain().hi(v);
            String name = t.variables().get(v);
            if (hasLo && hasHi) {
                parts.add(num(lo) + " < " + name + " <= " + num(hi));
            } else if (hasLo) {
                parts.add(name + " > " + num(lo));
            } else if (hasHi) {
                parts.add(name + " <= " + num(hi));
            }
        }
        return parts.isEmpty() ? "everywhere" : String.join(", ", parts);
    }

    static String num(double v) {
        return String.format(Locale.ROOT, "%.4g", v).replaceAll("(\\.\\d*?)0+$", "$1").replaceAll("\\.$", "");
    }

    /** The data section: the reward's time and its check, samples per q-state and action, what no sample shows. */
    public static String diagnostics(Diagnostics d) {
        StringBuilder b = new StringBuilder("## Data diagnostics\n\n");
        RewardTime.Fit f = d.rewardFit();
        b.append(String.format(Locale.ROOT, "Reward time: the reward is taken as that of the state at %s. J48 on the "
                        + "rewards as those of the states at t: %d leaves, %.1f%% of rows right; at t+1: %d leaves, "
                        + "%.1f%%.", f.used().equals("t1") ? "t+1" : "t", f.atT().leaves(), 100 * f.atT().accuracy(),
                f.atT1().leaves(), 100 * f.atT1().accuracy()));
        b.append(f.warning() == null ? " Nothing suggests the other time.\n\n" : "\n\n**Warning:** " + f.warning() + ".\n\n");
        b.append("Variables: ");
        List<String> vs = new ArrayList<>();
        for (Diagnostics.Variable v : d.variables()) {
            vs.add(v.numeric() ? String.format(Locale.ROOT, "%s in [%s, %s] (median %s)", v.name(), num(v.min()),
                    num(v.max()), num(v.typical())) : v.name() + " (most often " + v.label() + ")");
        }
        b.append(String.join("; ", vs)).append(".\n\n");
        b.append("### Samples per q-state and action\n\n");
        if (d.qstates().size() <= MAX_LISTED) {
            b.append("| q-state | samples | ").append(String.join(" | ", d.actions())).append(" |\n|---|---:|");
            b.append("---:|".repeat(d.actions().size())).append('\n');
            for (Diagnostics.QStateSamples q : d.qstates()) {
                b.append("| ").append(q.name()).append(" | ").append(q.samples());
                for (int c : q.perAction()) {
                    b.append(" | ").append(c);
                }
                b.append(" |\n");
            }
            b.append('\n');
        }
        int pairs = d.qstates().size() * d.actions().size();
        b.append(d.emptyPairs()).append(" of ").append(pairs).append(" q-state and action pairs have no sample");
        b.append(d.emptyPairs() == 0 ? ".\n\n" : ": their transitions come from the CPT prior alone (an unseen "
                + "configuration keeps the node's value by default).\n\n");
        b.append("### Unseen configurations\n\nParent configurations of each DBN node that no sample of its action "
                + "shows:\n\n");
        for (Diagnostics.Unseen u : d.unseen()) {
            b.append("- ").append(u.action()).append(", ").append(u.node()).append(" given ")
                    .append(u.parents().isEmpty() ? "nothing" : String.join(", ", u.parents())).append(": ")
                    .append(u.unseen()).append(" of ").append(u.configurations()).append('\n');
        }
        b.append('\n');
        Diagnostics.Coverage c = d.coverage();
        if (c != null) {
            int cells = c.counts().length * c.counts()[0].length;
            b.append(String.format(Locale.ROOT, "Coverage: %d of %d cells of a %d x %d raster over %s in [%s, %s] "
                            + "and %s in [%s, %s] hold no sample at t; the fullest holds %d (coverage.png).\n\n",
                    c.empty(), cells, c.counts().length, c.counts()[0].length, c.x(), num(c.xMin()), num(c.xMax()),
                    c.y(), num(c.yMin()), num(c.yMax()), c.max()));
        }
        return b.toString();
    }
}
