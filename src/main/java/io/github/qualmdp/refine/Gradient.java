package io.github.qualmdp.refine;

import io.github.qualmdp.data.VariableRange;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.QTree;

import java.util.ArrayList;
import java.util.List;

/**
 * {@link Criterion#GRADIENT}: an adaptive quadtree on the value. Each q-state's value is the mean
 * of the current solution's V over its samples at t; a q-state whose value differs most from a
 * neighbour's (a box sharing a face of positive length that at least a third of
 * {@code minSamples} samples move between, so not across a wall, where V jumps and no halving
 * helps), times its longer side, is halved at the midpoint of that side. Spends resolution where V
 * changes. Gain: that value difference times the side's length (value × m).
 */
final class Gradient implements SplitCriterion {
    @Override
    public Criterion kind() {
        return Criterion.GRADIENT;
    }

    @Override
    public List<Candidate> propose(Round round) {
        return gradientCandidates(round);
    }

    /**
     * The {@link Criterion#GRADIENT} candidates: every q-state with samples whose mean value differs
     * from a neighbour's (a face-sharing box with at least a third of {@code minSamples} samples
     * moving between the two, see {@link #moves}: V jumps across a wall, which no halving fixes), halved at the midpoint of its longer side when both halves
     * keep {@code minSamples} samples and {@code minSideSteps} steps of width; gain = the largest
     * difference times that side's length.
     */
    static List<Candidate> gradientCandidates(Round round) {
        LearnedModel m = round.model();
        Samples smp = round.samples();
        QTree qt = m.abstraction().qtree();
        int[] state = round.stateOfRow();
        int q = qt.size();
        double[] sum = new double[q];
        int[] cnt = new int[q];
        double[] p = new double[smp.schemaSize];
        for (int r = 0; r < state.length; r++) {
            smp.stateT(r, p);
            sum[state[r]] += m.solution().value(m.policy().stateOf(p));
            cnt[state[r]]++;
        }
        double[] mean = new double[q];
        for (int s = 0; s < q; s++) {
            mean[s] = cnt[s] == 0 ? Double.NaN : sum[s] / cnt[s];
        }
        double minSide = round.minSide();
        int[][] moves = moves(qt, smp, state);
        int minMoves = Math.max(1, (int) Math.ceil(round.minSamples() / 3.0));
        List<Candidate> out = new ArrayList<>();
        for (int s = 0; s < q; s++) {
            if (cnt[s] < 2 * round.minSamples()) {
                continue;
            }
            Box b = qt.state(s).box();
            double spread = 0;
            for (int t = 0; t < q; t++) {
                if (t != s && moves[s][t] >= minMoves && !Double.isNaN(mean[t]) && adjacent(b, qt.state(t).box(), smp.periodic)) {
                    spread = Math.max(spread, Math.abs(mean[s] - mean[t]));
                }
            }
            if (!(spread > 0)) {
                continue;
            }
            int v = Thresholds.longestSide(b);
            double w = b.hi(v) - b.lo(v);
            double mid = b.lo(v) + w / 2;
            if (!round.admissible(s, v, mid, true)) {
                continue;
            }
            double gain = spread * w;
            out.add(new Candidate(s, v, mid, Criterion.GRADIENT, gain));
        }
        return out;
    }

    /**
     * {@code [s][t]}: the samples that moved between q-states {@code s} and {@code t} of {@code qt}
     * (either way; {@code state}: each row's q-state at t). A blocked move stays in its q-state, so
     * boxes on the two sides of a wall count only the moves round its end.
     */
    static int[][] moves(QTree qt, Samples smp, int[] state) {
        int q = qt.size();
        int[][] moves = new int[q][q];
        double[] x = new double[smp.t.length];
        for (int r = 0; r < state.length; r++) {
            if (smp.blocked[r]) {
                continue;
            }
            for (int v = 0; v < x.length; v++) {
                x[v] = smp.t1[v][r];
            }
            int to = qt.lookup(x);
            if (to != state[r]) {
                moves[state[r]][to]++;
                moves[to][state[r]]++;
            }
        }
        return moves;
    }

    /** Whether boxes {@code a} and {@code b} share a face of positive size (touch on one variable, overlap on the others). */
    static boolean adjacent(Box a, Box b) {
        return adjacent(a, b, new VariableRange[a.dimensions()]);
    }

    /**
     * {@link #adjacent(Box, Box)} where dimension d is periodic when {@code periodic[d]} is not null:
     * a box that ends at the period's upper end touches one that starts at its lower end (the two
     * ends are the same state).
     */
    static boolean adjacent(Box a, Box b, VariableRange[] periodic) {
        int touch = 0;
        for (int d = 0; d < a.dimensions(); d++) {
            VariableRange p = periodic[d];
            boolean round = p != null && p.periodic() && (a.hi(d) == p.hi() && b.lo(d) == p.lo() || b.hi(d) == p.hi() && a.lo(d) == p.lo());
            if (a.hi(d) == b.lo(d) || b.hi(d) == a.lo(d) || round) {
                touch++;
            } else if (!(Math.min(a.hi(d), b.hi(d)) > Math.max(a.lo(d), b.lo(d)))) {
                return false;
            }
        }
        return touch == 1;
    }
}
