package io.github.qualmdp.refine;

import io.github.qualmdp.motion.OccupancyMap;
import io.github.qualmdp.qtree.Box;

import java.util.Arrays;

/**
 * {@link Criterion#OBSTACLE}: q-states that an obstacle of the motion prior's {@link OccupancyMap}
 * crosses from side to side. Such a box joins space that, by its own model's prior, no move
 * connects: its counts and landing points mix the moves of both sides, and its one action serves
 * both (on a generated world at 5,000 transitions a box of five samples held a goal's side of a
 * wall and the far side, and took the action that was right only on the far side). {@link
 * Criterion#GAP} finds the same boxes from the gap in their own samples, which needs dozens of
 * them; the map is built from the paths of every move of the log.
 *
 * <p>Along each variable, the box's slices one map cell thick (cells whose centres lie inside the
 * box) are blocked when every cell across the box is an obstacle; the widest run of blocked slices
 * with an unblocked slice on each side is split at its middle, when each side keeps at least one
 * sample (so that it has a reward of its own). Gain: the run's width times the box's extent across
 * it, in cells (the obstacle's area inside the box). Results are kept per box, as a box's samples
 * and the map do not change during a refinement.
 */
final class MapObstacle extends PerBoxCriterion {
    /** Most map cells examined in one box; a larger box is not split by this criterion. */
    static final long MAX_CELLS = 1L << 22;

    private final OccupancyMap map;

    MapObstacle(OccupancyMap map) {
        super(Criterion.OBSTACLE);
        this.map = map;
    }

    /** The split of {@code box} (as a candidate of state −1), or null when no obstacle crosses it. */
    @Override
    Candidate split(Box box, int[] rows, Samples smp) {
        int k = box.dimensions();
        double h = map.cell();
        double[] lo = new double[k];
        for (int v = 0; v < k; v++) {
            lo[v] = map.domain().lo(v);
        }
        int[] first = new int[k];
        int[] count = new int[k];
        long cells = 1;
        for (int v = 0; v < k; v++) {
            // cells whose centre lo + (i + 1/2) h lies in (box.lo, box.hi]
            first[v] = (int) Math.floor((box.lo(v) - lo[v]) / h - 0.5) + 1;
            int last = (int) Math.floor((box.hi(v) - lo[v]) / h - 0.5);
            count[v] = last - first[v] + 1;
            if (count[v] < 1) {
                return null;
            }
            cells *= count[v];
        }
        if (cells > MAX_CELLS) {
            return null;
        }
        boolean[] obstacle = new boolean[(int) cells];
        double[] p = new double[k];
        int[] idx = new int[k];
        for (int c = 0; c < obstacle.length; c++) {
            for (int v = 0; v < k; v++) {
                p[v] = lo[v] + (first[v] + idx[v] + 0.5) * h;
            }
            obstacle[c] = !map.isFree(p);
            for (int v = k - 1; v >= 0; v--) {
                if (++idx[v] < count[v]) {
                    break;
                }
                idx[v] = 0;
            }
        }
        Candidate best = null;
        for (int v = 0; v < k; v++) {
            boolean[] blocked = blockedSlices(obstacle, count, v);
            long across = cells / count[v];
            int i = 0;
            while (i < count[v]) {
                if (!blocked[i]) {
                    i++;
                    continue;
                }
                int j = i;
                while (j + 1 < count[v] && blocked[j + 1]) {
                    j++;
                }
                if (i > 0 && j < count[v] - 1) {
                    double thr = lo[v] + (first[v] + (i + j + 1) / 2.0) * h;
                    double gain = (double) (j - i + 1) * across;
                    if (thr > box.lo(v) && thr < box.hi(v) && (best == null || gain > best.gain())
                            && bothSides(v, thr, rows, smp)) {
                        best = new Candidate(-1, v, thr, Criterion.OBSTACLE, gain);
                    }
                }
                i = j + 1;
            }
        }
        return best;
    }

    /** For each slice along {@code v}, whether every cell of it is an obstacle. */
    private static boolean[] blockedSlices(boolean[] obstacle, int[] count, int v) {
        int k = count.length;
        int stride = 1;
        for (int w = v + 1; w < k; w++) {
            stride *= count[w];
        }
        boolean[] blocked = new boolean[count[v]];
        Arrays.fill(blocked, true);
        for (int c = 0; c < obstacle.length; c++) {
            if (!obstacle[c]) {
                blocked[(c / stride) % count[v]] = false;
            }
        }
        return blocked;
    }

    /** Whether some of {@code rows} lie at t on each side of {@code thr} on {@code v}. */
    private static boolean bothSides(int v, double thr, int[] rows, Samples smp) {
        boolean le = false;
        boolean gt = false;
        for (int r : rows) {
            if (smp.t[v][r] <= thr) {
                le = true;
            } else {
                gt = true;
            }
        }
        return le && gt;
    }
}
