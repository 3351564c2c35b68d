package io.github.qualmdp.motion;

import io.github.qualmdp.bn.CountTable;
import io.github.qualmdp.bn.Cpt;
import io.github.qualmdp.bn.Dbn;
import io.github.qualmdp.bn.DbnLearner;
import io.github.qualmdp.data.DiscreteDataset;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.qtree.Abstraction;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.QTree;
import io.github.qualmdp.qtree.QualifiedDataset;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Predicate;

/**
 * A prior for the CPT of {@code Q_t1} learned from the robot's motion, mixed with the counts K2's
 * structure gives. For a parent configuration of {@code Q_t1} (its parents are all in the t
 * slice: {@code Q_t} and the discrete variables K2 chose), the log's positions at t with that
 * configuration (rows of any action, at most {@code positions} of them taken at an even stride)
 * are moved by the action's displacements (at most {@code displacements} of the moves that changed
 * the position, also at an even stride); a move whose straight path meets a cell of the
 * {@link OccupancyMap} that no position reached stays put, and the landing point, clipped to the
 * domain, falls in a q-state. A configuration that no row shows (a q-state with a discrete value
 * it cannot have, reachable only through the factored product) takes the positions of its
 * {@code Q_t} value alone, and a q-state that no position lies in (a cell the robot never entered)
 * takes points spread evenly over its box. The landing frequencies of a configuration's positions
 * are mixed with those of an even lattice over the free part of its q-state's box (the points that
 * the map does not take for an obstacle and whose nearest position of the q-state has the
 * configuration's discrete values), weighed as {@code lattice} positions. With those landing
 * frequencies {@code p} and the row's counts {@code N_k} (total {@code N}):
 * {@code P(k) = (N_k + κ p_k) / (N + κ)}.
 *
 * <p>Why: displacements are the same wherever the robot is, away from obstacles, so every sample
 * of an action tells how a move goes, while the counts of one cell or q-state are few (about 3 a
 * cell and action on a 50 cm grid from 5,000 transitions) and a configuration that the log never
 * shows would otherwise keep its value forever: a q-state never entered would be a trap that the
 * policy has to walk around (from 5,000 transitions a 25 cm cell holds about 3 positions on average,
 * so about one cell in twenty holds none). Near a wall the counts show the blocked moves and
 * the occupancy map stops the prior from leaking through it. Why the lattice: where the robot is in
 * its state decides which neighbour a move lands in, and a few positions (3 a 25 cm cell at 5,000
 * transitions) tell that split by chance, while a robot that follows a policy stands anywhere in
 * the state. {@code kappa} = 0 leaves K2's CPTs
 * unchanged. Defaults and their measurements: {@code docs/history.md}.
 *
 * @param kappa            pseudo-samples of the prior in every row (finite, ≥ 0)
 * @param visitsPerCell    mean visits of the moves' paths per cell of the occupancy map (> 0)
 * @param cellSteps        widest cell of the occupancy map, in steps (the longest mean displacement
 *                         of an action; > 0, {@code Double.POSITIVE_INFINITY} for none)
 * @param positions        most positions per configuration (≥ 1)
 * @param displacements    most displacements per action (≥ 1)
 * @param lattice          weight of the lattice over the state's free box, in positions (finite, ≥ 0;
 *                         0: the positions alone)
 */
public record MotionPrior(double kappa, double visitsPerCell, double cellSteps, int positions, int displacements,
                          double lattice) {
    public MotionPrior {
        if (!(kappa >= 0) || !Double.isFinite(kappa)) {
            throw new IllegalArgumentException("motion prior kappa must be finite and >= 0, got " + kappa);
        }
        if (!(visitsPerCell > 0) || !Double.isFinite(visitsPerCell)) {
            throw new IllegalArgumentException("motion prior visits per cell must be finite and > 0, got "
                    + visitsPerCell);
        }
        if (!(cellSteps > 0)) {
            throw new IllegalArgumentException("motion prior cell steps must be > 0, got " + cellSteps);
        }
        if (positions < 1 || displacements < 1) {
            throw new IllegalArgumentException("motion prior positions and displacements must be >= 1, got "
                    + positions + " and " + displacements);
        }
        if (!(lattice >= 0) || !Double.isFinite(lattice)) {
            throw new IllegalArgumentException("motion prior lattice weight must be finite and >= 0, got " + lattice);
        }
    }

    /** The prior from the positions alone (no lattice). */
    public MotionPrior(double kappa, double visitsPerCell, double cellSteps, int positions, int displacements) {
        this(kappa, visitsPerCell, cellSteps, positions, displacements, 0);
    }

    /**
     * κ = 32, 3 visits a cell, cells no wider than a sixth of a step, 32 positions, 64
     * displacements. Away from obstacles the prior is the robot's own motion, known from every
     * sample of the action, while a cell's counts are a handful, so it deserves far more weight
     * than a few pseudo-samples: on the tuning worlds the 25 cm grid scored best with κ = 32 of
     * {2, 8, 32, 128} (128 no better), and 32 against 2 also raised the 50 cm grid and the refined
     * model. 3 visits a cell was among the best of 2–6 with κ = 2. A cell wider than a wall is
     * visited by the paths beside the wall and lets the prior through it: from 5,000 transitions 3
     * visits make 13 cm cells, and a sixth of a step (the mean displacement of about 0.44 m that
     * slips leave of a 0.5 m move: 7 cm cells, under 2 visits) raised both models there, while
     * from 20,000 transitions (3 cm cells) the bound does not bind; 2 visits at every density cost
     * the refined model at 20,000 ({@code docs/history.md}).
     */
    public static MotionPrior defaults() {
        return new MotionPrior(32, 3, 1.0 / 6, 32, 64, LATTICE);
    }

    /**
     * The lattice's default weight, 32 positions, as many as a state's positions are taken: a 25 cm
     * cell at 5,000 transitions (3 positions) then takes almost all of its prior from the lattice,
     * a 50 cm cell (12) most of it, a refined q-state half. On the tuning worlds at 5,000
     * transitions 8 and 32 raised the refined model alike and 32 the grid a little more
     * ({@code docs/history.md}).
     */
    public static final double LATTICE = 32;

    /**
     * The settings as text, e.g.
     * {@code kappa=32.0,visitsPerCell=3.0,cellSteps=0.16666666666666666,positions=32,displacements=64,lattice=32.0}
     * (the lattice left out when its weight is 0).
     */
    public String label() {
        return "kappa=" + kappa + ",visitsPerCell=" + visitsPerCell + ",cellSteps=" + cellSteps
                + ",positions=" + positions
                + ",displacements=" + displacements
                + (lattice == 0 ? "" : ",lattice=" + lattice);
    }

    /** These settings with another κ. */
    public MotionPrior withKappa(double k) {
        return new MotionPrior(k, visitsPerCell, cellSteps, positions, displacements, lattice);
    }

    /** These settings with another lattice weight. */
    public MotionPrior withLattice(double w) {
        return new MotionPrior(kappa, visitsPerCell, cellSteps, positions, displacements, w);
    }

    /**
     * The DBNs {@code dbns} (one per action, in action order, learned on {@code qd}, the
     * qualification of {@code data} by {@code ab}) with the CPT of {@code Q_t1} mixed with this
     * prior; the DBNs themselves when κ = 0.
     */
    public List<DbnLearner.Learned> apply(List<DbnLearner.Learned> dbns, TransitionDataset data, Abstraction ab,
                                          QualifiedDataset qd) {
        if (kappa == 0) {
            return dbns;
        }
        Motion m = new Motion(data, ab.qtree(), visitsPerCell, cellSteps, displacements);
        return java.util.stream.IntStream.range(0, dbns.size()).parallel()
                .mapToObj(a -> smooth(dbns.get(a), a, m, qd)).toList();
    }

    private DbnLearner.Learned smooth(DbnLearner.Learned learned, int action, Motion m, QualifiedDataset qd) {
        Dbn dbn = learned.dbn();
        int slice = dbn.sliceSize();
        Cpt old = dbn.cptOf(0);
        int[] parents = old.parents();
        int[] pc = old.parentCardinalities();
        int r = old.cardinality();
        int rows = old.rows();
        for (int p : parents) {
            if (p >= slice) {
                return learned; // Q_t1 is first in its slice; a later-slice parent cannot occur
            }
        }
        int[][] members = members(qd, parents, pc, rows);
        int qDigit = digitOf(parents, 0);
        boolean discreteParents = parents.length > 1;
        int[][] byQ = byQ(qd, qDigit < 0 ? 0 : r);
        DiscreteDataset ds = qd.forAction(action);
        CountTable counts = CountTable.count(ds, slice, parents);
        Cpt.Builder table = Cpt.builder(old.node(), parents, pc, r);
        double[] row = new double[r];
        int[] digits = new int[parents.length];
        double[][] byQLanding = new double[byQ.length][];
        for (int j = 0; j < rows; j++) {
            double[] p;
            if (members[j].length > 0) {
                p = m.landing(action, members[j], positions, r);
                if (lattice > 0 && qDigit >= 0 && p != null) {
                    int q = digits[qDigit];
                    double[] pl = m.landingFromLattice(action, q, positions, r, point -> !discreteParents
                            || sameConfiguration(m.nearest(point, byQ[q]), qd, parents, qDigit, digits));
                    if (pl != null) {
                        double w = Math.min(positions, members[j].length);
                        for (int k = 0; k < r; k++) {
                            p[k] = (w * p[k] + lattice * pl[k]) / (w + lattice);
                        }
                    }
                }
            } else {
                int g = qDigit < 0 ? 0 : digits[qDigit];
                if (byQLanding[g] == null) {
                    byQLanding[g] = byQ[g].length > 0 || qDigit < 0
                            ? m.landing(action, byQ[g], positions, r)
                            : m.landingFromBox(action, g, positions, r);
                }
                p = byQLanding[g];
            }
            for (int i = parents.length - 1; i >= 0; i--) {
                if (++digits[i] < pc[i]) {
                    break;
                }
                digits[i] = 0;
            }
            if (p == null) {
                table.addRow(old, j);
            } else {
                table.addRow(mix(row, counts, j, p));
            }
        }
        List<Cpt> cpts = new ArrayList<>(dbn.cpts());
        cpts.set(0, table.build());
        return new DbnLearner.Learned(new Dbn(dbn.action(), dbn.nodes(), slice, cpts), learned.structure());
    }

    /*
     * The loops over the log's rows and over a row's values live in small methods of their own: the
     * compiler then compiles them alone, not smooth() with everything it calls inlined into one large
     * on-stack-replacement compilation (which cost more CPU than the prior itself in a default run).
     */

    /** The last index of {@code node} in {@code parents}, or -1. */
    private static int digitOf(int[] parents, int node) {
        int at = -1;
        for (int i = 0; i < parents.length; i++) {
            if (parents[i] == node) {
                at = i;
            }
        }
        return at;
    }

    /** Whether {@code row} has the values {@code digits} of every parent but {@code Q_t} (digit {@code qDigit}). */
    private static boolean sameConfiguration(int row, QualifiedDataset qd, int[] parents, int qDigit, int[] digits) {
        for (int i = 0; i < parents.length; i++) {
            if (i != qDigit && qd.valueT(parents[i], row) != digits[i]) {
                return false;
            }
        }
        return true;
    }

    /** The rows of the log (indices into {@code qd}) of each configuration of {@code parents}. */
    private static int[][] members(QualifiedDataset qd, int[] parents, int[] pc, int rows) {
        int n = qd.size();
        int[] config = new int[n];
        int[] perConfig = new int[rows];
        for (int row = 0; row < n; row++) {
            int j = 0;
            for (int i = 0; i < parents.length; i++) {
                j = j * pc[i] + qd.valueT(parents[i], row);
            }
            config[row] = j;
            perConfig[j]++;
        }
        int[][] members = new int[rows][];
        for (int j = 0; j < rows; j++) {
            members[j] = new int[perConfig[j]];
        }
        int[] fill = new int[rows];
        for (int row = 0; row < n; row++) {
            members[config[row]][fill[config[row]]++] = row;
        }
        return members;
    }

    /** {@code out} := (N_k + κ p_k) / (N + κ), normalized, N_k the counts of row {@code j}; returns {@code out}. */
    private double[] mix(double[] out, CountTable counts, int j, double[] p) {
        int r = out.length;
        long nij = counts.rowTotal(j);
        double sum = 0;
        for (int k = 0; k < r; k++) {
            double v = (counts.count(j, k) + kappa * p[k]) / (nij + kappa);
            out[k] = v;
            sum += v;
        }
        for (int k = 0; k < r; k++) {
            out[k] /= sum;
        }
        return out;
    }

    /** The rows of each value of {@code Q_t} ({@code q} values), or all rows as one group when {@code q} is 0. */
    private static int[][] byQ(QualifiedDataset qd, int q) {
        int n = qd.size();
        int groups = Math.max(1, q);
        int[] cnt = new int[groups];
        for (int row = 0; row < n; row++) {
            cnt[q == 0 ? 0 : qd.valueT(0, row)]++;
        }
        int[][] out = new int[groups][];
        for (int g = 0; g < groups; g++) {
            out[g] = new int[cnt[g]];
        }
        int[] fill = new int[groups];
        for (int row = 0; row < n; row++) {
            int g = q == 0 ? 0 : qd.valueT(0, row);
            out[g][fill[g]++] = row;
        }
        return out;
    }

    /** The log's positions, each action's displacements and the occupancy map, over a Q-tree. */
    private static final class Motion {
        final QTree qt;
        final double[][] t;
        final double[][][] disp; // [action][k][var]
        final OccupancyMap map;
        /** Per dimension, the declared range of a periodic variable (null elsewhere): moves wrap round it. */
        final io.github.qualmdp.data.VariableRange[] periodic;

        Motion(TransitionDataset data, QTree qt, double visitsPerCell, double cellSteps, int most) {
            this.qt = qt;
            int[] idx = qt.schemaIndex(data.schema());
            int k = idx.length;
            t = new double[k][];
            double[][] t1 = new double[k][];
            periodic = new io.github.qualmdp.data.VariableRange[k];
            for (int v = 0; v < k; v++) {
                t[v] = data.columnT(idx[v]);
                t1[v] = data.columnT1(idx[v]);
                io.github.qualmdp.data.StateVariable sv = data.schema().variable(idx[v]);
                if (sv.periodic()) {
                    periodic[v] = sv.range();
                    t1[v] = shortWay(sv, t[v], t1[v]);
                }
            }
            OccupancyMap visited = OccupancyMap.of(qt.domain(), t, t1, data.actions(), visitsPerCell, cellSteps);
            int actions = data.schema().actions().size();
            int[] act = data.actions();
            int n = data.size();
            disp = new double[actions][][];
            double reach = 0;
            for (int a = 0; a < actions; a++) {
                List<Integer> moved = new ArrayList<>();
                for (int row = 0; row < n; row++) {
                    if (act[row] != a) {
                        continue;
                    }
                    for (int v = 0; v < k; v++) {
                        if (t1[v][row] != t[v][row]) {
                            moved.add(row);
                            break;
                        }
                    }
                }
                int take = Math.min(most, moved.size());
                disp[a] = new double[take][k];
                for (int i = 0; i < take; i++) {
                    int row = moved.get((int) ((long) i * moved.size() / take));
                    double len = 0;
                    for (int v = 0; v < k; v++) {
                        disp[a][i][v] = t1[v][row] - t[v][row];
                        len += disp[a][i][v] * disp[a][i][v];
                    }
                    reach = Math.max(reach, Math.sqrt(len));
                }
            }
            map = visited.withReach(reach);
        }

        /**
         * The positions at t+1 of a periodic variable moved to the side of the positions at t that the
         * short way round reaches ({@code t + displacement}), so that a move across the period's ends is
         * a small step, not a jump by the period.
         */
        static double[] shortWay(io.github.qualmdp.data.StateVariable sv, double[] t, double[] t1) {
            double[] out = new double[t1.length];
            for (int r = 0; r < out.length; r++) {
                out[r] = t[r] + sv.displacement(t[r], t1[r]);
            }
            return out;
        }

        /** Landing frequencies over the q-states of moves of {@code action} from the positions of {@code rows}. */
        double[] landing(int action, int[] rows, int most, int states) {
            double[][] d = disp[action];
            if (d.length == 0 || rows.length == 0) {
                return null;
            }
            int take = Math.min(most, rows.length);
            int k = t.length;
            double[] from = new double[k];
            double[] to = new double[k];
            long[] hits = new long[states];
            for (int i = 0; i < take; i++) {
                int row = rows[(int) ((long) i * rows.length / take)];
                for (int v = 0; v < k; v++) {
                    from[v] = t[v][row];
                }
                land(from, d, to, hits);
            }
            return frequencies(hits, (double) take * d.length);
        }

        /**
         * Landing frequencies over the q-states of moves of {@code action} from the points of an even
         * lattice over q-state {@code q}'s box (as many a side as {@code most} allows, at least one:
         * the box's centre), for a q-state that no position of the log lies in.
         */
        double[] landingFromBox(int action, int q, int most, int states) {
            return lattice(action, q, most, states, point -> true);
        }

        /**
         * Landing frequencies over the q-states of moves of {@code action} from the points of the same
         * lattice over q-state {@code q}'s box that the map does not take for an obstacle and that
         * {@code keep} accepts; null when none is left.
         */
        double[] landingFromLattice(int action, int q, int most, int states,
                                    Predicate<double[]> keep) {
            return lattice(action, q, most, states, point -> map.isFree(point) && keep.test(point));
        }

        private double[] lattice(int action, int q, int most, int states, Predicate<double[]> keep) {
            double[][] d = disp[action];
            if (d.length == 0) {
                return null;
            }
            Box box = qt.state(q).box();
            int k = t.length;
            int side = Math.max(1, (int) Math.floor(Math.pow(most, 1.0 / k) + 1e-9));
            int points = (int) Math.pow(side, k);
            double[] from = new double[k];
            double[] to = new double[k];
            long[] hits = new long[states];
            int used = 0;
            for (int i = 0; i < points; i++) {
                int rest = i;
                for (int v = 0; v < k; v++) {
                    from[v] = box.lo(v) + (rest % side + 0.5) * (box.hi(v) - box.lo(v)) / side;
                    rest /= side;
                }
                if (keep.test(from)) {
                    used++;
                    land(from, d, to, hits);
                }
            }
            return used == 0 ? null : frequencies(hits, (double) used * d.length);
        }

        /** The row of {@code rows} (not empty) whose position is nearest {@code p}; the first of equals. */
        int nearest(double[] p, int[] rows) {
            int best = rows[0];
            double bestD = Double.POSITIVE_INFINITY;
            for (int row : rows) {
                double dd = 0;
                for (int v = 0; v < p.length; v++) {
                    double e = t[v][row] - p[v];
                    dd += e * e;
                }
                if (dd < bestD) {
                    bestD = dd;
                    best = row;
                }
            }
            return best;
        }

        private static double[] frequencies(long[] hits, double total) {
            double[] p = new double[hits.length];
            for (int q = 0; q < hits.length; q++) {
                p[q] = hits[q] / total;
            }
            return p;
        }

        /**
         * Adds to {@code hits} the q-state (below {@code hits.length}) where each displacement of
         * {@code d} lands from {@code from}: in a method of its own, the loop the JIT compiles hot (and
         * recompiles when a rare branch of {@code pathFree} is first taken) is this one alone.
         */
        private void land(double[] from, double[][] d, double[] to, long[] hits) {
            int k = from.length;
            for (double[] dv : d) {
                boolean wraps = false;
                for (int v = 0; v < k; v++) {
                    to[v] = periodic[v] != null ? from[v] + dv[v]
                            : Math.max(qt.domain().lo(v), Math.min(qt.domain().hi(v), from[v] + dv[v]));
                    wraps |= periodic[v] != null && !periodic[v].contains(to[v]);
                }
                // the path is walked the short way round; the landing point is then folded into the period
                boolean free = map.pathFree(from, to);
                if (wraps) {
                    for (int v = 0; v < k; v++) {
                        to[v] = periodic[v] != null ? periodic[v].fold(to[v]) : to[v];
                    }
                }
                int q = free ? qt.lookup(to) : qt.lookup(from);
                if (q < hits.length) {
                    hits[q]++;
                }
            }
        }
    }
}
