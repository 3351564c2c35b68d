package io.github.qualmdp.learn;

import io.github.qualmdp.bn.DbnLearner;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.mdp.FactoredMdp;
import io.github.qualmdp.mdp.FlatMdp;
import io.github.qualmdp.mdp.Solution;
import io.github.qualmdp.mdp.ValueIteration;
import io.github.qualmdp.qtree.Abstraction;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.QState;
import io.github.qualmdp.qtree.QTree;
import io.github.qualmdp.qtree.QualifiedDataset;
import io.github.qualmdp.qtree.RewardTree;

import java.util.ArrayList;
import java.util.List;
import java.util.stream.IntStream;

/**
 * The paper's seven steps end to end, and its baseline. {@link #qualitative} learns the reward
 * tree with J48 and uses its leaves as q-states; {@link #grid} uses a uniform grid of cells over
 * the reward variables instead, and everything after the partition is shared: the same
 * discretizers and discrete variables, qualification, K2 per action with the same options and
 * CPT prior, the same solver. The factored MDP keeps the factored states observed at t in the data
 * and every state reachable from them; its reward is the mean observed reward of each q-state
 * (a q-state without samples gets 0). Deterministic: the same data and options give the same model.
 */
public final class Learner {
    private Learner() {
    }

    /** The qualitative MDP of {@code data} (the paper's method). */
    public static LearnedModel qualitative(TransitionDataset data, LearnOptions o) {
        long t0 = System.nanoTime();
        RewardTree rt = RewardTree.learn(data, o.rewardVariables(), o.maxRewardClasses(), o.j48(), o.domain());
        return fromQTree(ModelKind.QUALITATIVE, data, rt.qtree(), rt, o, t0);
    }

    /** The baseline: a factored MDP on a uniform grid of {@code cell} over the reward variables. */
    public static LearnedModel grid(TransitionDataset data, double cell, LearnOptions o) {
        long t0 = System.nanoTime();
        List<String> vars = RewardTree.resolveVariables(data.schema(), o.rewardVariables());
        Box dom = o.domain() != null ? o.domain()
                : RewardTree.dataDomain(data, vars.stream().mapToInt(data.schema()::indexOf).toArray());
        requireGridFeasible(gridCells(dom.lo(), dom.hi(), cell), data.schema().actions().size(), cell);
        QTree g = QTree.uniformGrid(vars, dom.lo(), dom.hi(), cell).withStatistics(data);
        return fromQTree(ModelKind.GRID, data, g, null, o, t0);
    }

    /**
     * Cells of a uniform grid of {@code cell} over the box {@code lo..hi} (at least one a side),
     * computed without overflow ({@link Long#MAX_VALUE} when beyond).
     */
    public static long gridCells(double[] lo, double[] hi, double cell) {
        double n = 1;
        for (int v = 0; v < lo.length; v++) {
            n *= Math.max(1, Math.ceil((hi[v] - lo[v]) / cell));
        }
        return n >= Long.MAX_VALUE || Double.isNaN(n) ? Long.MAX_VALUE : (long) n;
    }

    /** The cells of the grid baseline of {@code cell} over {@code data} with options {@code o}. */
    public static long gridCells(TransitionDataset data, double cell, LearnOptions o) {
        List<String> vars = RewardTree.resolveVariables(data.schema(), o.rewardVariables());
        Box dom = o.domain() != null ? o.domain()
                : RewardTree.dataDomain(data, vars.stream().mapToInt(data.schema()::indexOf).toArray());
        return gridCells(dom.lo(), dom.hi(), cell);
    }

    /**
     * Refuses a grid baseline that cannot be learned: its cell variable's transition table (cells x
     * cells per action, a count and a probability each) would pass Java's array limit (bad input:
     * exit 2), or would not fit in the heap that is left.
     *
     * @throws io.github.qualmdp.files.InvalidInputException naming the cells and the remedy
     * @throws io.github.qualmdp.mdp.ModelTooLargeException when the tables would not fit in the heap
     */
    public static void requireGridFeasible(long cells, int actions, double cell) {
        double entries = (double) cells * cells;
        if (entries > Integer.MAX_VALUE - 8) {
            throw new io.github.qualmdp.files.InvalidInputException(String.format(java.util.Locale.ROOT,
                    "grid baseline: --grid-cell %s gives %.3g cells, whose transition table (cells x cells) is "
                            + "beyond any memory; use a coarser --grid-cell", cell, (double) cells));
        }
        io.github.qualmdp.mdp.ModelTooLargeException.requireFits("grid baseline of " + cells + " cells of " + cell
                + " m (use a coarser --grid-cell)", (long) (12 * entries * Math.max(1, actions)));
    }

    /** Steps 3–7 and the solution on a given partition; {@code t0} is when learning started. */
    public static LearnedModel fromQTree(ModelKind kind, TransitionDataset data, QTree qtree, RewardTree rt,
                                         LearnOptions o, long t0) {
        Abstraction ab = Abstraction.build(data, qtree, o.discretize());
        QualifiedDataset qd = ab.qualify(data);
        DbnLearner learner = new DbnLearner(o.k2(), o.prior());
        List<String> actions = data.schema().actions();
        List<DbnLearner.Learned> dbns = IntStream.range(0, actions.size()).parallel()
                .mapToObj(a -> learner.learnDetailed(actions.get(a), qd.forAction(a))).toList();
        List<QState> qs = qtree.states();
        double[] rq = new double[qs.size()];
        for (int i = 0; i < rq.length; i++) {
            double r = qs.get(i).reward();
            rq[i] = Double.isFinite(r) ? r : 0;
        }
        List<io.github.qualmdp.bn.Dbn> nets = new ArrayList<>();
        dbns.forEach(l -> nets.add(l.dbn()));
        FactoredMdp full = FactoredMdp.withFactorReward(ab.factors(), nets, 0, rq);
        FactoredMdp mdp = full.restrictedToReachable(observed(full, qd));
        long learnNanos = System.nanoTime() - t0;
        long s0 = System.nanoTime();
        FlatMdp flat = FlatMdp.fromFactored(mdp);
        Solution sol = ValueIteration.solve(flat, o.solver());
        long solveNanos = System.nanoTime() - s0;
        CompiledPolicy policy = new CompiledPolicy(ab, actions, sol.policy());
        return new LearnedModel(kind, ab, rt, dbns, mdp, flat.nonZeros(), sol, policy, o, learnNanos, solveNanos);
    }

    /** Solves the model's MDP again, flattening included: the time to compare solvers by. */
    public static long timeSolve(LearnedModel m) {
        long s0 = System.nanoTime();
        FlatMdp flat = FlatMdp.fromFactored(m.mdp());
        ValueIteration.solve(flat, m.options().solver());
        return System.nanoTime() - s0;
    }

    /** The factored states seen at t in the data. */
    static boolean[] observed(FactoredMdp mdp, QualifiedDataset qd) {
        boolean[] seen = new boolean[mdp.stateCount()];
        int w = qd.factors().size();
        int[] v = new int[w];
        for (int r = 0; r < qd.size(); r++) {
            for (int f = 0; f < w; f++) {
                v[f] = qd.valueT(f, r);
            }
            seen[mdp.stateIndex(v)] = true;
        }
        return seen;
    }

}
