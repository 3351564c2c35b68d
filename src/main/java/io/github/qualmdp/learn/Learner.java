package io.github.qualmdp.learn;

import io.github.qualmdp.motion.MotionCheck;
import io.github.qualmdp.bn.DbnLearner;
import io.github.qualmdp.data.DiscreteVariable;
import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.mdp.FactoredMdp;
import io.github.qualmdp.mdp.FlatMdp;
import io.github.qualmdp.mdp.Solution;
import io.github.qualmdp.mdp.ValueIteration;
import io.github.qualmdp.qtree.Abstraction;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.Discretizer;
import io.github.qualmdp.qtree.QState;
import io.github.qualmdp.qtree.QTree;
import io.github.qualmdp.qtree.QualifiedDataset;
import io.github.qualmdp.qtree.RewardTree;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.stream.IntStream;

/**
 * The paper's seven steps end to end, and its baseline. {@link #qualitative} learns the reward
 * tree with J48 and uses its leaves as q-states; {@link #grid} uses a uniform grid of cells over
 * the reward variables instead, and everything after the partition is shared: the same
 * discretizers and discrete variables, qualification, K2 per action with the same options and
 * CPT prior, the same solver. The factored MDP keeps the factored states observed at t in the data
 * and every state reachable from them; its reward is the mean observed reward of each q-state
 * (a q-state without samples gets the reward most samples get, the background). Deterministic: the same data and options give the same model.
 */
public final class Learner {
    private Learner() {
    }

    /**
     * The qualitative MDP of {@code data} (the paper's method).
     *
     * @throws InvalidInputException when the options do not fit the log or a {@link Limits limit}
     *         is exceeded (checked before J48 for what the schema and options fix, before K2 for
     *         the q-states)
     */
    public static LearnedModel qualitative(TransitionDataset data, LearnOptions o) {
        return qualitative(data, data, o, Stages.NONE);
    }

    /**
     * The qualitative MDP of {@code data} whose reward function is learned from
     * {@code rewardSamples} (the rows whose state at t is the state each reward belongs to:
     * {@link RewardTime#rewardSamples}), each stage reported to {@code stages}.
     *
     * @throws InvalidInputException as {@link #qualitative(TransitionDataset, LearnOptions)}
     */
    public static LearnedModel qualitative(TransitionDataset data, TransitionDataset rewardSamples, LearnOptions o,
                                           Stages stages) {
        long t0 = System.nanoTime();
        checkInputs(data.schema(), o.rewardVariables(), o.maxRewardClasses(), o.discretize(), o.limits());
        requireRewardVaries(data);
        RewardTree rt;
        try (Stages.Stage st = stages.begin("reward tree (J48)", 0)) {
            rt = RewardTree.learn(Terminals.rewardSamples(rewardSamples, data), o.rewardVariables(),
                    o.maxRewardClasses(), o.j48(), o.domain());
        }
        return fromQTree(ModelKind.QUALITATIVE, data, rt.qtree(), rt, o, t0, stages);
    }

    /**
     * The baseline: a factored MDP on a uniform grid of {@code cell} over the reward variables.
     *
     * @throws InvalidInputException as {@link #qualitative}, and when the grid would have more
     *         cells than the q-state limit (checked before it is built)
     */
    public static LearnedModel grid(TransitionDataset data, double cell, LearnOptions o) {
        return grid(data, data, cell, o, Stages.NONE);
    }

    /**
     * The grid baseline of {@code data}, its cells' rewards from {@code rewardSamples} (see
     * {@link #qualitative(TransitionDataset, TransitionDataset, LearnOptions, Stages)}).
     */
    public static LearnedModel grid(TransitionDataset data, TransitionDataset rewardSamples, double cell,
                                    LearnOptions o, Stages stages) {
        long t0 = System.nanoTime();
        checkInputs(data.schema(), o.rewardVariables(), o.maxRewardClasses(), o.discretize(), o.limits());
        requireRewardVaries(data);
        List<String> vars = RewardTree.resolveVariables(data.schema(), o.rewardVariables());
        Box dom = o.domain() != null ? o.domain()
                : RewardTree.dataDomain(data, vars.stream().mapToInt(data.schema()::indexOf).toArray());
        checkGrid(vars, dom, cell, o.limits());
        GridLimits.requireGridFeasible(GridLimits.gridCells(dom.lo(), dom.hi(), cell), data.schema().actions().size(), cell);
        QTree g = QTree.uniformGrid(vars, dom.lo(), dom.hi(), cell).withStatistics(rewardSamples);
        return fromQTree(ModelKind.GRID, data, g, null, o, t0, stages);
    }

    /**
     * Refuses a log whose every row has the same reward and no row ends its episode: no model can
     * tell one policy from another (every policy has the same value), so any policy it printed would
     * be a tie broken by chance.
     *
     * @throws InvalidInputException naming the reward
     */
    public static void requireRewardVaries(TransitionDataset data) {
        if (data.hasTerminals()) {
            return; // reaching a terminal state sooner or later is what tells policies apart
        }
        double[] r = data.rewards();
        for (int i = 1; i < r.length; i++) {
            if (Double.compare(r[i], r[0]) != 0) {
                return;
            }
        }
        if (r.length > 0) {
            throw new InvalidInputException("the reward is constant over the log (" + r[0] + " in all " + r.length
                    + " rows): every policy has the same value");
        }
    }

    /**
     * The grid baseline with a cell size of its own on every reward variable: {@code cells[v]} on the
     * v-th of {@link RewardTree#resolveVariables} (a system whose variables differ in range and
     * units, where one size in the log's units would give one cell on some variable).
     *
     * @throws InvalidInputException when the grid has more cells than the q-state limit or its
     *         transition table cannot be built
     */
    public static LearnedModel grid(TransitionDataset data, TransitionDataset rewardSamples, double[] cells,
                                    LearnOptions o, Stages stages) {
        long t0 = System.nanoTime();
        checkInputs(data.schema(), o.rewardVariables(), o.maxRewardClasses(), o.discretize(), o.limits());
        requireRewardVaries(data);
        List<String> vars = RewardTree.resolveVariables(data.schema(), o.rewardVariables());
        if (cells.length != vars.size()) {
            throw new IllegalArgumentException(cells.length + " cell sizes for the reward variables " + vars);
        }
        Box dom = o.domain() != null ? o.domain()
                : RewardTree.dataDomain(data, vars.stream().mapToInt(data.schema()::indexOf).toArray());
        long n = 1;
        for (int v = 0; v < cells.length; v++) {
            n = GridLimits.saturatedProduct(n, GridLimits.gridCells(dom.lo(v), dom.hi(v), cells[v]));
        }
        String sizes = java.util.Arrays.toString(cells);
        if (n > o.limits().qStates()) {
            throw Limits.exceeded("a grid of cells " + sizes + " over " + vars + " has " + GridLimits.count(n) + " cells",
                    o.limits().qStates(), "q-states", "qstates", null);
        }
        GridLimits.requireGridFeasible(n, data.schema().actions().size(), sizes);
        QTree g = QTree.uniformGrid(vars, dom.lo(), dom.hi(), cells).withStatistics(rewardSamples);
        return fromQTree(ModelKind.GRID, data, g, null, o, t0, stages);
    }

    /**
     * Cells of a uniform grid of {@code cell} over the box {@code lo..hi} (at least one a side),
     * computed without overflow ({@link Long#MAX_VALUE} when beyond); see {@link GridLimits}.
     */
    public static long gridCells(double[] lo, double[] hi, double cell) {
        return GridLimits.gridCells(lo, hi, cell);
    }

    /** The cells of the grid baseline of {@code cell} over {@code data} with options {@code o}. */
    public static long gridCells(TransitionDataset data, double cell, LearnOptions o) {
        return GridLimits.gridCells(data, cell, o);
    }

    /** {@link GridLimits#requireGridFeasible(long, int, double)}. */
    public static void requireGridFeasible(long cells, int actions, double cell) {
        GridLimits.requireGridFeasible(cells, actions, cell);
    }

    /** {@link GridLimits#checkGrid(List, Box, double, Limits)}. */
    public static void checkGrid(List<String> vars, Box domain, double cell, Limits limits) {
        GridLimits.checkGrid(vars, domain, cell, limits);
    }

    /**
     * The cells of {@link QTree#uniformGrid} on one variable, {@code lo..hi} cut at the multiples of
     * {@code cell} ({@link GridLimits#gridCells(double, double, double)}).
     */
    public static long gridCells(double lo, double hi, double cell) {
        return GridLimits.gridCells(lo, hi, cell);
    }

    /** {@link GridLimits#finestCell(Box, long)}. */
    public static double finestCell(Box domain, long maxCells) {
        return GridLimits.finestCell(domain, maxCells);
    }

    /** Steps 3–7 and the solution on a given partition; {@code t0} is when learning started. */
    public static LearnedModel fromQTree(ModelKind kind, TransitionDataset data, QTree qtree, RewardTree rt,
                                         LearnOptions o, long t0) {
        return fromQTree(kind, data, qtree, rt, o, t0, Stages.NONE);
    }

    /** {@link #fromQTree(ModelKind, TransitionDataset, QTree, RewardTree, LearnOptions, long)}, K2 and the solve reported to {@code stages}. */
    public static LearnedModel fromQTree(ModelKind kind, TransitionDataset data, QTree qtree, RewardTree rt,
                                         LearnOptions o, long t0, Stages stages) {
        Abstraction ab = Abstraction.build(data, qtree, o.discretize());
        checkAbstraction(ab, o.limits());
        QualifiedDataset qd = ab.qualify(data);
        // the motion prior assumes a robot's motion: used only where the data shows it holds
        MotionCheck motionCheck = o.motion() == null ? null : MotionCheck.test(data, qtree.variables());
        if (motionCheck != null && !motionCheck.holds()) {
            o = o.withMotion(null);
        }
        boolean[] terminal = Terminals.of(data, qd, qtree.size());
        // the motion prior completes Q_t1's CPT from Q_t, and a terminal q-state is absorbing in it,
        // so Q_t stays its parent
        DbnLearner learner = new DbnLearner(o.k2(), o.prior(), o.motion() != null || terminal != null);
        List<String> actions = data.schema().actions();
        List<DbnLearner.Learned> dbns;
        try (Stages.Stage st = stages.begin("K2 (" + kind.label() + ", " + actions.size() + " actions)",
                actions.size())) {
            java.util.concurrent.atomic.AtomicInteger done = new java.util.concurrent.atomic.AtomicInteger();
            dbns = IntStream.range(0, actions.size()).parallel()
                    .mapToObj(a -> {
                        DbnLearner.Learned l = learner.learnDetailed(actions.get(a), qd.forAction(a));
                        synchronized (st) {
                            st.progress(done.incrementAndGet());
                        }
                        return l;
                    }).toList();
        } catch (IllegalArgumentException e) {
            Throwable root = e;
            while (root.getCause() != null) {
                root = root.getCause();
            }
            // K2 refuses a count table over its cap: the size of the model asked for, not a fault of ours
            if (root.getMessage() != null && root.getMessage().startsWith("K2: ")) {
                throw new InvalidInputException(root.getMessage() + " (--max-parents; or fewer q-states, "
                        + "fewer discretizer bins)", e);
            }
            throw e;
        }
        if (o.motion() != null) {
            try (Stages.Stage st = stages.begin("motion prior (" + kind.label() + ")", 0)) {
                dbns = o.motion().apply(dbns, data, ab, qd);
            }
        }
        if (terminal != null) {
            dbns = Terminals.absorbing(dbns, terminal);
        }
        List<QState> qs = qtree.states();
        double background = background(qs);
        double[] rq = new double[qs.size()];
        for (int i = 0; i < rq.length; i++) {
            double r = qs.get(i).reward();
            rq[i] = terminal != null && terminal[i] ? 0 : Double.isFinite(r) ? r : background;
        }
        List<io.github.qualmdp.bn.Dbn> nets = new ArrayList<>();
        dbns.forEach(l -> nets.add(l.dbn()));
        FactoredMdp full = FactoredMdp.withFactorReward(ab.factors(), nets, 0, rq);
        FactoredMdp mdp = full.restrictedToReachable(observed(full, qd));
        long learnNanos = System.nanoTime() - t0;
        long s0 = System.nanoTime();
        FlatMdp flat;
        Solution sol;
        try (Stages.Stage st = stages.begin("solve (" + kind.label() + ", " + mdp.includedCount() + " states)", 0)) {
            flat = FlatMdp.fromFactored(mdp);
            sol = ValueIteration.solve(flat, o.solver());
        }
        long solveNanos = System.nanoTime() - s0;
        CompiledPolicy policy = new CompiledPolicy(ab, actions, sol.policy());
        return new LearnedModel(kind, ab, rt, dbns, mdp, flat.nonZeros(), sol, policy, o, learnNanos, solveNanos,
                motionCheck);
    }

    /**
     * The reward that most samples get: the median of the q-states' finite rewards weighted by their
     * samples (0 when none has any). A q-state without samples takes it: it is the background of the
     * area, where a step may cost, which 0 would turn into a goal.
     */
    public static double background(List<QState> qs) {
        List<QState> seen = qs.stream().filter(q -> q.count() > 0 && Double.isFinite(q.reward()))
                .sorted(java.util.Comparator.comparingDouble(QState::reward)).toList();
        long total = seen.stream().mapToLong(QState::count).sum();
        long half = 0;
        for (QState q : seen) {
            half += q.count();
            if (2 * half >= total) {
                return q.reward();
            }
        }
        return 0;
    }

    /** Solves the model's MDP again, flattening included: the time to compare solvers by. */
    public static long timeSolve(LearnedModel m) {
        long s0 = System.nanoTime();
        FlatMdp flat = FlatMdp.fromFactored(m.mdp());
        ValueIteration.solve(flat, m.options().solver());
        return System.nanoTime() - s0;
    }

    /**
     * Checks what the log's schema and the options fix before any learning: the reward variables,
     * each discretizer (a numeric state variable outside the reward variables, named once, with
     * at most {@link Limits#values()} bins), the nominal values of every state variable, the
     * reward-class limit, and the factored states that the factors other than {@code Q} give.
     *
     * @throws InvalidInputException one line naming the option or the limit (and how to raise it)
     */
    public static void checkInputs(TransitionSchema schema, List<String> rewardVariables, int rewardClasses,
                                   List<Discretizer.Spec> specs, Limits limits) {
        List<String> rewardVars;
        try {
            rewardVars = RewardTree.resolveVariables(schema, rewardVariables);
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException("--reward-vars: " + e.getMessage());
        }
        if (rewardClasses > limits.rewardClasses()) {
            throw Limits.exceeded("--reward-classes " + rewardClasses + " asks for " + rewardClasses + " classes",
                    limits.rewardClasses(), "reward classes", "reward-classes");
        }
        Map<String, Discretizer.Spec> byVar = new HashMap<>();
        for (Discretizer.Spec d : specs) {
            String text = "--discretize " + specText(d);
            int i = schema.indexOf(d.variable());
            if (i < 0) {
                throw new InvalidInputException(text + ": '" + d.variable() + "' is not a state variable of the log "
                        + "(its state variables: " + String.join(", ", schema.variables().stream()
                        .map(StateVariable::name).toList()) + ")");
            }
            if (!schema.variable(i).isNumeric()) {
                throw new InvalidInputException(text + ": '" + d.variable() + "' is nominal; discrete variables stay "
                        + "as they are");
            }
            if (rewardVars.contains(d.variable())) {
                throw new InvalidInputException(text + ": '" + d.variable() + "' is a reward variable, which the "
                        + "Q-tree covers (every numeric variable is one unless --reward-vars names the others)");
            }
            if (byVar.put(d.variable(), d) != null) {
                throw new InvalidInputException(text + ": '" + d.variable() + "' is discretized twice");
            }
            long bins = d.bins() > 0 ? d.bins() : d.cuts().size() + 1L;
            if (bins > limits.values()) {
                throw Limits.exceeded(text + " asks for " + bins + " bins", limits.values(), "values of a factor",
                        "values");
            }
        }
        long states = 1;
        for (StateVariable v : schema.variables()) {
            long values;
            if (!v.isNumeric()) {
                values = v.values().size();
                if (values > limits.values()) {
                    throw Limits.exceeded("state variable '" + v.name() + "' has " + values + " nominal values",
                            limits.values(), "values of a factor", "values");
                }
            } else if (rewardVars.contains(v.name())) {
                continue;
            } else {
                Discretizer.Spec d = byVar.get(v.name());
                values = d == null ? Abstraction.DEFAULT_BINS : d.bins() > 0 ? d.bins() : d.cuts().size() + 1L;
            }
            states = GridLimits.saturatedProduct(states, values);
        }
        if (states > limits.factoredStates()) {
            throw Limits.exceeded("the factors other than Q already give " + GridLimits.count(states) + " factored states",
                    limits.factoredStates(), "factored states", "factored-states");
        }
    }

    /**
     * Checks an abstraction against the limits before its DBNs are learned: its q-states and its
     * factored states (the product of its factors' cardinalities).
     *
     * @throws InvalidInputException naming the limit and how to raise it
     */
    public static void checkAbstraction(Abstraction ab, Limits limits) {
        int q = ab.qtree().size();
        if (q > limits.qStates()) {
            throw Limits.exceeded("the Q-tree has " + q + " q-states", limits.qStates(), "q-states", "qstates");
        }
        long states = 1;
        for (DiscreteVariable f : ab.factors()) {
            states = GridLimits.saturatedProduct(states, f.cardinality());
        }
        if (states > limits.factoredStates()) {
            throw Limits.exceeded("the factors " + ab.factors().stream().map(f -> f.name() + "(" + f.cardinality()
                    + ")").toList() + " give " + GridLimits.count(states) + " factored states", limits.factoredStates(),
                    "factored states", "factored-states");
        }
    }

    /**
     * {@link #checkInputs} and {@link #checkGrid} for {@link #grid}{@code (data, cell, o)}, before
     * any learning: what a command calls to refuse a request before it writes anything.
     */
    public static void checkGrid(TransitionDataset data, double cell, LearnOptions o) {
        checkInputs(data.schema(), o.rewardVariables(), o.maxRewardClasses(), o.discretize(), o.limits());
        List<String> vars = RewardTree.resolveVariables(data.schema(), o.rewardVariables());
        Box dom = o.domain() != null ? o.domain()
                : RewardTree.dataDomain(data, vars.stream().mapToInt(data.schema()::indexOf).toArray());
        checkGrid(vars, dom, cell, o.limits());
    }

    private static String specText(Discretizer.Spec d) {
        if (d.bins() > 0) {
            return d.variable() + "=#" + d.bins();
        }
        return d.variable() + "=" + String.join(",", d.cuts().stream().map(String::valueOf).toList());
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
