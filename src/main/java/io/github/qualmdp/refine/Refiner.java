package io.github.qualmdp.refine;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.learn.ModelKind;
import io.github.qualmdp.motion.MotionCheck;
import io.github.qualmdp.motion.MotionPrior;
import io.github.qualmdp.motion.OccupancyMap;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.QState;
import io.github.qualmdp.qtree.QTree;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.EnumMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.Set;

/**
 * Refines the q-states of a learned model on its exploration data (no oracle, no simulator): a
 * loop of rounds over the chosen {@link Criterion criteria}, each a {@link SplitCriterion} that
 * proposes splits with their evidence.
 *
 * <ol>
 * <li>The base Q-tree's slivers are undone ({@link RefineOptions#minLeafSteps()}).</li>
 * <li>{@link Criterion.Phase#STRUCTURE} rounds: every such criterion proposes; a q-state takes the
 * proposal of the first criterion in {@link Criterion}'s order of precedence (goals, walls, size
 * cap), and proposals are applied in that order, then by gain, up to
 * {@link RefineOptions#structureShare()} of the budget when {@link Criterion#REFERENCE} follows,
 * else the budget less {@link RefineOptions#solutionRounds()} rounds of {@link Criterion.Phase#SOLUTION}
 * splits when those follow.</li>
 * <li>One {@link Criterion.Phase#REFERENCE} round: the tree grows a split at a time (the reference
 * does not change), each the best of the phase's criteria in turn, up to the budget less those
 * rounds of solution splits when they follow.</li>
 * <li>{@link Criterion.Phase#SOLUTION} rounds: the model is learned and solved on the current
 * Q-tree ({@link Learner#fromQTree}, {@link ModelKind#REFINED}); every such criterion ranks its
 * proposals by gain, and the {@link RefineOptions#splitsPerRound()} splits of the round are taken
 * from those rankings in turn (one per q-state).</li>
 * </ol>
 * After every application of splits (and once on the base tree) the {@link Criterion.Phase#CLOSURE}
 * criteria split the boxes they find at fault (a box that holds both sides of an obstacle) until
 * none is left, within the phase's budget.
 * It stops when the budget is spent, no criterion proposes a split or after
 * {@link RefineOptions#maxRounds()} rounds. Every split keeps {@code minSamples} samples on each
 * side ({@link RefineOptions#minSamplesFor}). Only {@link QTree#split} and
 * {@link QTree#withoutThinSplits} change the tree, so the q-states stay boxes that tile the domain.
 * Deterministic; a refinement that changes nothing returns the base model itself.
 */
public final class Refiner {
    private Refiner() {
    }

    /**
     * The mean samples a cell of the reference grid holds when the models learn without the motion
     * prior: 50, about 16 a cell and action with three actions, where the prior's reference holds
     * {@value RefineOptions#REFERENCE_SAMPLES} a cell.
     */
    static final int UNPRIORED_REFERENCE_SAMPLES = 50;

    /**
     * The leaves a base tree over the q-state budget is merged back to: 1, its root, so that the
     * reference criteria build the whole partition. On the tuning systems (pendulum and double
     * integrator seeds 4-11) the root scored above keeping J48's top 16 or 48 splits (pendulum seeds
     * 4-6: 0.87/0.92/0.96 against 0.87/0.69/0.85 with 48); a robot's tree is far under the budget
     * and never merged.
     */
    static final int OVER_BUDGET_BASE_LEAVES = 1;

    /**
     * The most reward variables whose reference grid (on a log without a robot's motion) has the same
     * count of cells on every variable ({@link #evenCells}); a log of more keeps square cells. Both
     * were measured on held-out systems: with two variables even cells scored higher (pendulum
     * 101-200 0.826 against 0.768, mountain car 101-110 0.789 against 0.668, double integrator
     * even), with four lower (cart-pole 101-106 0.066 against 0.46: 4 cells on θ̇, not 12), so even
     * cells are used only where they were shown to help.
     */
    static final int EVEN_CELLS_MAX_VARIABLES = 2;

    /** Refines {@code base}, learned from {@code data}, re-learning with {@code base}'s options. */
    public static Refinement refine(LearnedModel base, TransitionDataset data, RefineOptions o) {
        return refine(base, data, o, base.options());
    }

    /**
     * Refines {@code base}, learned from {@code data}; every refined model is learned with
     * {@code learn} (e.g. the base options with a motion prior).
     */
    public static Refinement refine(LearnedModel base, TransitionDataset data, RefineOptions o, LearnOptions learn) {
        Objects.requireNonNull(base, "base");
        Objects.requireNonNull(data, "data");
        Objects.requireNonNull(o, "options");
        Objects.requireNonNull(learn, "learn");
        long r0 = System.nanoTime();
        long t0 = r0 - base.learnNanos();
        QTree base0 = base.abstraction().qtree();
        Samples smp = new Samples(data, base0);
        double step = smp.step();
        QTree qt = o.maxRounds() == 0 ? base0 : base0.withoutThinSplits(o.minLeafSteps() * step);
        if (qt != base0) {
            qt = qt.withStatistics(data);
        }
        // a base tree over the budget (a smooth reward: J48 fits its classes with hundreds of leaves)
        // is merged back, so that the refinement's criteria build the partition within the budget
        if (o.maxRounds() > 0 && qt.size() > o.maxQStates()) {
            qt = qt.truncated(OVER_BUDGET_BASE_LEAVES).withStatistics(data);
        }
        int merged = base0.size() - qt.size();
        if (o.maxRounds() == 0 || (merged == 0 && o.maxQStates() <= base0.size())) {
            String why = o.maxRounds() == 0 ? "max rounds (0)" : "q-state budget (" + o.maxQStates() + ")";
            LearnedModel m = learn.equals(base.options()) ? base
                    : Learner.fromQTree(ModelKind.REFINED, data, base0, base.rewardTree(), learn, t0);
            return new Refinement(m, 0, List.of(), 0, why, System.nanoTime() - r0, o);
        }
        // a log whose moves follow its state (a control task, not a robot among obstacles)
        boolean robotMotion = MotionCheck.test(data, base0.variables()).holds();
        Map<Criterion.Phase, List<SplitCriterion>> phases = criteria(o, learn, data, base0, smp, robotMotion);
        List<SplitCriterion> reference = phases.get(Criterion.Phase.REFERENCE);
        List<SplitCriterion> solved = phases.get(Criterion.Phase.SOLUTION);
        int laterBudget = solved.isEmpty() ? o.maxQStates()
                : Math.max(1, o.maxQStates() - o.solutionRounds() * o.splitsPerRound());
        int structureBudget = reference.isEmpty() ? laterBudget
                : Math.max(1, (int) Math.floor(o.structureShare() * o.maxQStates()));
        Growth g = new Growth(o, data, smp, phases.get(Criterion.Phase.CLOSURE), qt,
                o.minSamplesFor(data.size(), base0.domain().volume(), step, base0.variables().size()),
                o.minSideSteps() * step);
        g.closeBase(structureBudget);
        g.structure(phases.get(Criterion.Phase.STRUCTURE), structureBudget);
        g.reference(reference, laterBudget);
        if (g.round >= o.maxRounds()) {
            g.stop = "max rounds (" + o.maxRounds() + ")";
        }
        boolean changed = merged > 0 || !g.splits.isEmpty() || !learn.equals(base.options());
        LearnedModel cur = changed ? Learner.fromQTree(ModelKind.REFINED, data, g.qt, base.rewardTree(), learn, t0)
                : base;
        if (!solved.isEmpty()) {
            cur = g.solution(solved, cur, q -> Learner.fromQTree(ModelKind.REFINED, data, q, base.rewardTree(), learn,
                    t0));
        } else if (g.qt.size() >= o.maxQStates()) {
            g.stop = "q-state budget (" + o.maxQStates() + ")";
        }
        return new Refinement(cur, merged, g.splits, g.round, g.stop, System.nanoTime() - r0, o);
    }

    /**
     * The criteria of {@code o}, each built once with what it reads (the reference model, the
     * motion prior's map), by phase; the closure criteria only where the log shows a robot's motion
     * ({@code robotMotion}): elsewhere they have no obstacles to find.
     */
    private static Map<Criterion.Phase, List<SplitCriterion>> criteria(RefineOptions o, LearnOptions learn,
                                                                       TransitionDataset data, QTree base0,
                                                                       Samples smp, boolean robotMotion) {
        double step = smp.step();
        double background = Learner.background(base0.states());
        double density = data.size() / base0.domain().volume();
        Map<Criterion.Phase, List<SplitCriterion>> phases = new EnumMap<>(Criterion.Phase.class);
        for (Criterion.Phase p : Criterion.Phase.values()) {
            phases.put(p, new ArrayList<>());
        }
        // learned once, shared by the criteria that read it; a cell derived from the density is never
        // finer than the q-state limit allows (a 100,000-row log over 100 m² would ask for 8,464
        // cells: 6.5 GB, where the limit's 4,096 fit)
        double cell = o.referenceCell(data.size(), step, base0.domain().volume());
        double[] cells = null;
        if (o.referenceSteps() == 0) {
            cell = Math.max(cell, Learner.finestCell(base0.domain(), learn.limits().qStates()));
            if (learn.motion() == null || !robotMotion) {
                // without the motion prior a cell's moves are its own samples alone: a reference of
                // a few samples a cell and action is noise, so it gets UNPRIORED_REFERENCE_SAMPLES a
                // cell; a log of up to EVEN_CELLS_MAX_VARIABLES variables that is not a robot's gets
                // as many cells on each whatever its units (a robot's area is in metres on both axes)
                long fit = Math.max(1, data.size() / UNPRIORED_REFERENCE_SAMPLES);
                if (robotMotion || base0.variables().size() > EVEN_CELLS_MAX_VARIABLES) {
                    cell = Math.max(cell, Learner.finestCell(base0.domain(), fit));
                } else {
                    cells = evenCells(base0.domain(), Math.min(learn.limits().qStates(), fit));
                }
            }
        }
        ReferenceValues ref = !o.criteria().stream().anyMatch(Criterion::readsReference) ? null
                : cells != null ? ReferenceValues.learn(data, cells, learn)
                : ReferenceValues.learn(data, cell, learn);
        // the motion prior's map (its default settings when the models have no prior), for the
        // criteria that read it
        OccupancyMap map = null;
        if (o.criteria().stream().anyMatch(Criterion::readsMap)) {
            MotionPrior mp = learn.motion() != null ? learn.motion() : MotionPrior.defaults();
            map = OccupancyMap.of(base0.domain(), smp.t, smp.t1, smp.action, mp.visitsPerCell(), mp.cellSteps());
        }
        Criterion.Context context = new Criterion.Context(o, step, smp.noise(), background, density, ref, map);
        for (Criterion c : Criterion.values()) {
            boolean closure = c.phase() == Criterion.Phase.CLOSURE;
            if (o.criteria().contains(c) && (robotMotion || !closure)) {
                phases.get(c.phase()).add(c.instance(context));
            }
        }
        return phases;
    }

    /**
     * The tree as the phases grow it: the current Q-tree, the splits made, the round and why the
     * growth stopped. Each phase runs its criteria within its budget, and every split is followed by
     * the closure criteria's.
     */
    private static final class Growth {
        private final RefineOptions o;
        private final TransitionDataset data;
        private final Samples smp;
        private final List<SplitCriterion> closure;
        private final int minSamples;
        private final double minSide;
        QTree qt;
        final List<Split> splits = new ArrayList<>();
        int round;
        String stop = "no criterion proposed a split";

        Growth(RefineOptions o, TransitionDataset data, Samples smp, List<SplitCriterion> closure, QTree qt,
               int minSamples, double minSide) {
            this.o = o;
            this.data = data;
            this.smp = smp;
            this.closure = closure;
            this.qt = qt;
            this.minSamples = minSamples;
            this.minSide = minSide;
        }

        /** The closure criteria on the base tree's boxes too: the first round when they split any. */
        void closeBase(int budget) {
            if (!closure.isEmpty() && round < o.maxRounds()) {
                int before = splits.size();
                qt = close(qt, closure, smp, budget, 1, splits, data);
                round = splits.size() > before ? 1 : 0;
            }
        }

        /** Rounds of the structure criteria: the first proposal per q-state, by criterion, then gain. */
        void structure(List<SplitCriterion> structure, int budget) {
            while (!structure.isEmpty() && round < o.maxRounds()) {
                if (qt.size() >= budget) {
                    stop = "q-state budget (" + budget + ")";
                    break;
                }
                List<Candidate> cs = firstPerState(structure, Round.of(qt, null, smp, minSamples, minSide));
                if (cs.isEmpty()) {
                    stop = "every box within its size limits (or too few samples to split it)";
                    break;
                }
                cs.sort(Comparator.comparingInt((Candidate c) -> c.criterion().ordinal())
                        .thenComparing(Candidate.BY_GAIN));
                round++;
                qt = apply(qt, cs.subList(0, Math.min(cs.size(), budget - qt.size())), round, splits)
                        .withStatistics(data);
                qt = close(qt, closure, smp, budget, round, splits, data);
            }
        }

        /** One round: the tree grows a split at a time on the fixed reference, its criteria in turn. */
        void reference(List<SplitCriterion> reference, int budget) {
            if (reference.isEmpty() || round >= o.maxRounds()) {
                return;
            }
            round++;
            for (int turn = 0; ; turn++) {
                if (qt.size() >= budget) {
                    stop = "q-state budget (" + budget + ")";
                    break;
                }
                Candidate best = bestInTurn(reference, turn, Round.of(qt, null, smp, minSamples, minSide));
                if (best == null) {
                    stop = "no split keeps more of the reference's policy or values";
                    break;
                }
                qt = apply(qt, List.of(best), round, splits).withStatistics(data);
                qt = close(qt, closure, smp, budget, round, splits, data);
            }
        }

        /**
         * Rounds of the solution criteria, each on the model {@code learn} makes of the tree so far
         * (starting from {@code cur}); returns the last model.
         */
        LearnedModel solution(List<SplitCriterion> solved, LearnedModel cur,
                              java.util.function.Function<QTree, LearnedModel> learn) {
            stop = "max rounds (" + o.maxRounds() + ")";
            while (round < o.maxRounds()) {
                if (qt.size() >= o.maxQStates()) {
                    stop = "q-state budget (" + o.maxQStates() + ")";
                    break;
                }
                Round r = Round.of(qt, cur, smp, minSamples, minSide);
                List<List<Candidate>> ranked = new ArrayList<>();
                for (SplitCriterion c : solved) {
                    List<Candidate> cs = new ArrayList<>(c.propose(r));
                    cs.sort(Candidate.BY_GAIN);
                    ranked.add(cs);
                }
                List<Candidate> chosen = inTurn(ranked, Math.min(o.splitsPerRound(), o.maxQStates() - qt.size()));
                if (chosen.isEmpty()) {
                    stop = "no split admissible with " + minSamples + " samples on each side (or none gains more than "
                            + o.minGain() + ")";
                    break;
                }
                round++;
                qt = apply(qt, chosen, round, splits).withStatistics(data);
                qt = close(qt, closure, smp, o.maxQStates(), round, splits, data);
                cur = learn.apply(qt);
            }
            return cur;
        }
    }

    /**
     * {@code qt} with the {@link Criterion.Phase#CLOSURE} criteria's splits applied (the first
     * criterion's proposal per q-state, best gain first) until none proposes one or {@code budget}
     * q-states are reached; recorded in {@code log} with {@code round}.
     */
    static QTree close(QTree qt, List<SplitCriterion> closure, Samples smp, int budget, int round, List<Split> log,
                       TransitionDataset data) {
        if (closure.isEmpty()) {
            return qt;
        }
        while (qt.size() < budget) {
            List<Candidate> cs = firstPerState(closure, Round.of(qt, null, smp, 1, 0));
            if (cs.isEmpty()) {
                break;
            }
            cs.sort(Candidate.BY_GAIN);
            qt = apply(qt, cs.subList(0, Math.min(cs.size(), budget - qt.size())), round, log).withStatistics(data);
        }
        return qt;
    }

    /**
     * The best proposal of criterion {@code turn} modulo their number, or when it has none of the
     * next one that has; null when none proposes a split.
     */
    static Candidate bestInTurn(List<SplitCriterion> criteria, int turn, Round round) {
        for (int i = 0; i < criteria.size(); i++) {
            Optional<Candidate> best = criteria.get((turn + i) % criteria.size()).propose(round).stream()
                    .min(Candidate.BY_GAIN);
            if (best.isPresent()) {
                return best.get();
            }
        }
        return null;
    }

    /** Each q-state's proposal from the first of {@code criteria} (in their order) that makes one. */
    static List<Candidate> firstPerState(List<SplitCriterion> criteria, Round round) {
        Candidate[] best = new Candidate[round.qtree().size()];
        for (SplitCriterion c : criteria) {
            for (Candidate cd : c.propose(round)) {
                if (best[cd.state()] == null) {
                    best[cd.state()] = cd;
                }
            }
        }
        List<Candidate> out = new ArrayList<>();
        for (Candidate c : best) {
            if (c != null) {
                out.add(c);
            }
        }
        return out;
    }

    /**
     * {@code qt} with every candidate applied (one per q-state; ids of {@code qt}), highest id first
     * so that the lower ids stay valid; each split recorded in {@code log} with {@code round}.
     */
    static QTree apply(QTree qt, List<Candidate> chosen, int round, List<Split> log) {
        List<Candidate> byId = new ArrayList<>(chosen);
        byId.sort(Comparator.comparingInt(Candidate::state).reversed());
        Set<Integer> seen = new HashSet<>();
        QTree t = qt;
        for (Candidate c : byId) {
            if (!seen.add(c.state())) {
                throw new IllegalArgumentException("two splits of q-state " + c.state() + " in one round");
            }
            t = t.split(c.state(), c.var(), c.threshold());
        }
        for (Candidate c : chosen) {
            log.add(new Split(QState.nameOf(c.state()), qt.variables().get(c.var()), c.threshold(), c.criterion(),
                    c.gain(), round));
        }
        return t;
    }

    /**
     * Up to {@code room} candidates, one per q-state, taken from the ranked lists in turn (the first
     * list first); when a list runs out the others fill the room.
     */
    static List<Candidate> inTurn(List<List<Candidate>> lists, int room) {
        List<Candidate> chosen = new ArrayList<>();
        Set<Integer> used = new HashSet<>();
        int[] next = new int[lists.size()];
        boolean progress = true;
        while (chosen.size() < room && progress) {
            progress = false;
            for (int k = 0; k < lists.size() && chosen.size() < room; k++) {
                List<Candidate> l = lists.get(k);
                while (next[k] < l.size()) {
                    Candidate c = l.get(next[k]++);
                    if (used.add(c.state())) {
                        chosen.add(c);
                        progress = true;
                        break;
                    }
                }
            }
        }
        return chosen;
    }

    /**
     * Cell sizes of a grid over {@code domain} with the same number of cells on every variable that
     * spans a range, at most {@code maxCells} in all as {@link Learner#gridCells(double, double, double)}
     * counts them (a grid's cuts sit at multiples of its cell, so a side can hold one cell more
     * than its range over the cell): a variable's range over the largest such count. On a pendulum
     * (θ over 2π, θ̇ over 16 rad/s) a square cell of the same count gives θ 12 cells and θ̇ 30, too
     * coarse where the pole balances (pendulum seeds 1-20: refined 0.79 with square cells, 0.84
     * with even ones; docs/history.md).
     */
    static double[] evenCells(Box domain, long maxCells) {
        int spanned = 0;
        for (int v = 0; v < domain.dimensions(); v++) {
            spanned += domain.hi(v) > domain.lo(v) ? 1 : 0;
        }
        long side = Math.max(1, (long) Math.floor(Math.pow(maxCells, 1.0 / Math.max(1, spanned)) + 1e-9));
        while (true) {
            double[] cells = new double[domain.dimensions()];
            double n = 1;
            for (int v = 0; v < cells.length; v++) {
                double w = domain.hi(v) - domain.lo(v);
                // a hair over range / side, so that rounding never adds a cut
                cells[v] = w > 0 ? Math.nextUp(w / side) : 1;
                n *= Learner.gridCells(domain.lo(v), domain.hi(v), cells[v]);
            }
            if (n <= maxCells || side == 1) {
                return cells;
            }
            side--;
        }
    }
}
