package io.github.qualmdp.motion;

import io.github.qualmdp.qtree.Box;

import java.util.BitSet;

/**
 * The free space a log shows: a uniform grid over a box whose cells are visited when the straight
 * path of some move of the log passes through them (a move that changed the position travelled
 * that path, so it is free) or some position lies in them. A move that did not change the position
 * was blocked by an obstacle within one step along its path, so the first unvisited cell on that
 * path is where it met the obstacle. In a region of unvisited cells (connected along the axes) of
 * at least {@value #MIN_OBSTACLE_CELLS} cells, the cells within one step (counted along the axes
 * through the region) of such a meeting cell are taken for an obstacle, and a move whose straight
 * path meets one is blocked. The cell side is chosen from the data so that the paths visit a cell
 * {@code visitsPerCell} times on average: a free cell is then left empty by chance with
 * probability about {@code exp(-visitsPerCell)}, a region of several such cells far more rarely,
 * while the cells inside a wall are never visited (moves into it are blocked and travel nothing).
 *
 * <p>Why only within a step: where the robot went rarely (beside a door, behind an obstacle),
 * cells that chance left empty join a wall's region, and the region as a whole would block moves
 * a metre from the wall (on a generated world at 5,000 transitions, inside a goal beside a wall's
 * end). No blocked move says anything about space further than a step from where it stopped.
 * Immutable.
 */
public final class OccupancyMap {
    /** Most cells a map may have; beyond it, cells are made larger. */
    static final long MAX_CELLS = 1L << 24;

    /**
     * A dimension narrower than this fraction of the widest is flat: it gets one cell and no say in
     * the cell's side (a millionth: far below any sensor's resolution over an area, far above the
     * rounding of a constant).
     */
    static final double FLAT = 1e-6;

    private final Box domain;
    private final double cell;
    private final int[] count;
    private final BitSet obstacle;
    /** Cells within {@code reach} of an obstacle cell (null: not computed). */
    private final BitSet near;
    private final double reach;

    private OccupancyMap(Box domain, double cell, int[] count, BitSet obstacle, BitSet near, double reach) {
        this.domain = domain;
        this.cell = cell;
        this.count = count;
        this.obstacle = obstacle;
        this.near = near;
        this.reach = reach;
    }

    /**
     * The map of the moves from {@code t[v][r]} to {@code t1[v][r]} (one column per dimension of
     * {@code domain}) made by actions {@code action[r]}, with cells that the paths visit
     * {@code visitsPerCell} times on average, but no wider than {@code cellSteps} steps (the
     * longest of the actions' mean displacements over the moves that changed the position;
     * {@code Double.POSITIVE_INFINITY}: no such bound). A dimension of the domain narrower than
     * {@value #FLAT} of the widest gets one cell, and the side comes from the others.
     */
    public static OccupancyMap of(Box domain, double[][] t, double[][] t1, int[] action, double visitsPerCell,
                                  double cellSteps) {
        int k = domain.dimensions();
        if (t.length != k || t1.length != k) {
            throw new IllegalArgumentException("positions have " + t.length + " columns for a " + k + "-d domain");
        }
        if (!(visitsPerCell > 0) || !Double.isFinite(visitsPerCell)) {
            throw new IllegalArgumentException("visitsPerCell must be finite and > 0, got " + visitsPerCell);
        }
        if (!(cellSteps > 0)) {
            throw new IllegalArgumentException("cellSteps must be > 0, got " + cellSteps);
        }
        int n = t.length == 0 ? 0 : t[0].length;
        // the cell's side comes from the dimensions the log spans: one it barely moves along (a robot
        // on a rail, a variable the log holds constant) would shrink the volume towards 0 and the
        // cells with it; such a dimension gets one cell
        double widest = 0;
        for (int v = 0; v < k; v++) {
            widest = Math.max(widest, domain.hi(v) - domain.lo(v));
        }
        int spanned = 0;
        double volume = 1;
        for (int v = 0; v < k; v++) {
            double w = domain.hi(v) - domain.lo(v);
            if (w > FLAT * widest) {
                spanned++;
                volume *= w;
            }
        }
        double length = 0;
        for (int r = 0; r < n; r++) {
            double l = 0;
            for (int v = 0; v < k; v++) {
                l += (t1[v][r] - t[v][r]) * (t1[v][r] - t[v][r]);
            }
            length += Math.sqrt(l);
        }
        // a path of length L visits about L / h cells of side h: n paths, volume / h^k cells
        double perCellFactor = Math.max(length, 1e-12) / volume;
        double h = spanned <= 1 ? volume / Math.max(1, n) * visitsPerCell
                : Math.pow(visitsPerCell / Math.max(perCellFactor, 1e-300), 1.0 / (spanned - 1));
        if (!(h > 0) || !Double.isFinite(h)) {
            h = Math.pow(volume, 1.0 / Math.max(1, spanned));
        }
        Displacements moves = Displacements.of(t, t1, action);
        if (moves.step() > 0 && cellSteps * moves.step() < h) {
            h = cellSteps * moves.step();
        }
        if (!(h >= Double.MIN_NORMAL)) {
            // a log of tiny magnitudes (1e-300) underflows the volume to 0 and h with it, and a
            // subnormal h never grows by 1.25: start the coarsening from the smallest normal side
            h = Double.MIN_NORMAL;
        }
        int[] cnt = counts(domain, h);
        while (cells(cnt) > MAX_CELLS) {
            h *= 1.25;
            cnt = counts(domain, h);
        }
        BitSet visited = visitedCells(domain, h, cnt, t, t1);
        BitSet met = metCells(domain, h, cnt, t, action, moves, visited);
        int depth = Math.max(1, (int) Math.ceil(moves.step() / h - 1e-9));
        return new OccupancyMap(domain, h, cnt, obstacles(visited, met, depth, cnt), null, 0);
    }

    /** The cells of side {@code h} that some move's segment, from {@code t} to {@code t1}, passes through (sampled at h / 2). */
    private static BitSet visitedCells(Box domain, double h, int[] cnt, double[][] t, double[][] t1) {
        int k = t.length;
        int n = k == 0 ? 0 : t[0].length;
        BitSet visited = new BitSet();
        double[] a = new double[k];
        double[] b = new double[k];
        double[] p = new double[k];
        for (int r = 0; r < n; r++) {
            double l = 0;
            for (int v = 0; v < k; v++) {
                a[v] = t[v][r];
                b[v] = t1[v][r];
                l += (b[v] - a[v]) * (b[v] - a[v]);
            }
            int steps = Math.max(1, (int) Math.ceil(Math.sqrt(l) / (h / 2)));
            for (int i = 0; i <= steps; i++) {
                double f = (double) i / steps;
                for (int v = 0; v < k; v++) {
                    p[v] = a[v] + f * (b[v] - a[v]);
                }
                visited.set(index(domain, h, cnt, p));
            }
        }
        return visited;
    }

    /**
     * Each action's mean displacement over the moves that changed the position ({@code mean},
     * zero for an action without one), the longest of them ({@code step}), and which rows did not
     * change the position ({@code blocked}).
     */
    private record Displacements(double[][] mean, double step, boolean[] blocked) {
        static Displacements of(double[][] t, double[][] t1, int[] action) {
            int k = t.length;
            int n = action.length;
            int actions = 0;
            for (int a : action) {
                actions = Math.max(actions, a + 1);
            }
            double[][] mean = new double[actions][k];
            int[] moved = new int[actions];
            boolean[] blocked = new boolean[n];
            for (int r = 0; r < n; r++) {
                boolean same = true;
                for (int v = 0; v < k; v++) {
                    same &= t1[v][r] == t[v][r];
                }
                blocked[r] = same;
                if (!same) {
                    moved[action[r]]++;
                    for (int v = 0; v < k; v++) {
                        mean[action[r]][v] += t1[v][r] - t[v][r];
                    }
                }
            }
            double step = 0;
            for (int a = 0; a < actions; a++) {
                double len = 0;
                for (int v = 0; v < k; v++) {
                    mean[a][v] = moved[a] == 0 ? 0 : mean[a][v] / moved[a];
                    len += mean[a][v] * mean[a][v];
                }
                step = Math.max(step, Math.sqrt(len));
            }
            return new Displacements(mean, step, blocked);
        }
    }

    /**
     * Where blocked moves met unvisited space: the first unvisited cell (the start cell excluded)
     * on the path that each blocked move would have travelled, from its position along its
     * action's mean displacement, clipped to the domain.
     */
    private static BitSet metCells(Box domain, double h, int[] cnt, double[][] t, int[] action, Displacements moves,
                                   BitSet visited) {
        int k = t.length;
        int n = action.length;
        double[][] mean = moves.mean();
        boolean[] blocked = moves.blocked();
        BitSet met = new BitSet();
        double[] a = new double[k];
        double[] b = new double[k];
        double[] p = new double[k];
        for (int r = 0; r < n; r++) {
            if (!blocked[r]) {
                continue;
            }
            double l = 0;
            for (int v = 0; v < k; v++) {
                a[v] = t[v][r];
                b[v] = Math.max(domain.lo(v), Math.min(domain.hi(v), a[v] + mean[action[r]][v]));
                l += (b[v] - a[v]) * (b[v] - a[v]);
            }
            int start = index(domain, h, cnt, a);
            int steps = Math.max(1, (int) Math.ceil(Math.sqrt(l) / (h / 2)));
            for (int i = 1; i <= steps; i++) {
                double f = (double) i / steps;
                for (int v = 0; v < k; v++) {
                    p[v] = a[v] + f * (b[v] - a[v]);
                }
                int c = index(domain, h, cnt, p);
                if (c != start && !visited.get(c)) {
                    met.set(c);
                    break;
                }
            }
        }
        return met;
    }

    /**
     * In each region of unvisited cells (neighbours along an axis) of at least
     * {@value #MIN_OBSTACLE_CELLS} cells, the cells at most {@code depth} neighbour steps through
     * the region from a cell of {@code met}: a wall's inside is one long region that blocked moves
     * run into, the cells that chance leaves empty are few and in the open, where no move is
     * blocked, and those that join a wall's region lie beyond its depth.
     */
    private static BitSet obstacles(BitSet visited, BitSet met, int depth, int[] cnt) {
        int total = (int) cells(cnt);
        BitSet empty = new BitSet(total);
        empty.set(0, total);
        empty.andNot(visited);
        int[] stride = strides(cnt);
        BitSet seen = new BitSet(total);
        BitSet out = new BitSet(total);
        int[] queue = new int[Math.max(1, empty.cardinality())];
        int[] near = new int[queue.length];
        for (int i = empty.nextSetBit(0); i >= 0; i = empty.nextSetBit(i + 1)) {
            if (seen.get(i)) {
                continue;
            }
            int tail = region(i, empty, seen, stride, cnt, queue);
            if (tail < MIN_OBSTACLE_CELLS) {
                continue;
            }
            // breadth first, a layer a neighbour step, from the region's meeting cells: an empty
            // neighbour of a region's cell is in the region
            int end = 0;
            for (int q = 0; q < tail; q++) {
                if (met.get(queue[q])) {
                    near[end++] = queue[q];
                    out.set(queue[q]);
                }
            }
            int head = 0;
            for (int layer = 0; layer < depth && head < end; layer++) {
                int layerEnd = end;
                while (head < layerEnd) {
                    end = spread(near[head++], empty, out, stride, cnt, near, end);
                }
            }
        }
        return out;
    }

    /**
     * Fills {@code queue} with the region of {@code empty} cells (neighbours along an axis) that
     * holds cell {@code i}, marks them in {@code seen}, and returns their number.
     */
    private static int region(int i, BitSet empty, BitSet seen, int[] stride, int[] cnt, int[] queue) {
        int head = 0;
        int tail = 0;
        queue[tail++] = i;
        seen.set(i);
        while (head < tail) {
            tail = spread(queue[head++], empty, seen, stride, cnt, queue, tail);
        }
        return tail;
    }

    /**
     * Appends to {@code queue} (from {@code tail}) the neighbours of cell {@code c} along an axis
     * that are {@code empty} and not yet in {@code mark}, marks them, and returns the new tail.
     */
    private static int spread(int c, BitSet empty, BitSet mark, int[] stride, int[] cnt, int[] queue, int tail) {
        for (int v = 0; v < cnt.length; v++) {
            int coord = (c / stride[v]) % cnt[v];
            if (coord > 0 && empty.get(c - stride[v]) && !mark.get(c - stride[v])) {
                mark.set(c - stride[v]);
                queue[tail++] = c - stride[v];
            }
            if (coord + 1 < cnt[v] && empty.get(c + stride[v]) && !mark.get(c + stride[v])) {
                mark.set(c + stride[v]);
                queue[tail++] = c + stride[v];
            }
        }
        return tail;
    }

    /** The fewest cells of a region of unvisited cells taken for an obstacle. */
    static final int MIN_OBSTACLE_CELLS = 6;

    private static int[] strides(int[] cnt) {
        int[] stride = new int[cnt.length];
        int st = 1;
        for (int v = cnt.length - 1; v >= 0; v--) {
            stride[v] = st;
            st *= cnt[v];
        }
        return stride;
    }

    /**
     * This map with the cells marked that lie within {@code reach} (in each coordinate) of an
     * obstacle cell, so that {@link #pathFree} answers at once for a segment no longer than
     * {@code reach} that starts away from them.
     */
    public OccupancyMap withReach(double reach) {
        if (!(reach >= 0) || !Double.isFinite(reach)) {
            throw new IllegalArgumentException("reach must be finite and >= 0, got " + reach);
        }
        BitSet n = (BitSet) obstacle.clone();
        int radius = (int) Math.ceil(reach / cell) + 1;
        int[] stride = strides(count);
        for (int v = 0; v < count.length; v++) {
            BitSet out = (BitSet) n.clone();
            for (int i = n.nextSetBit(0); i >= 0; i = n.nextSetBit(i + 1)) {
                int coord = (i / stride[v]) % count[v];
                int lo = Math.max(0, coord - radius);
                int hi = Math.min(count[v] - 1, coord + radius);
                for (int c = lo; c <= hi; c++) {
                    out.set(i + (c - coord) * stride[v]);
                }
            }
            n = out;
        }
        return new OccupancyMap(domain, cell, count, obstacle, n, reach);
    }

    private static int[] counts(Box domain, double h) {
        int[] cnt = new int[domain.dimensions()];
        for (int v = 0; v < cnt.length; v++) {
            cnt[v] = Math.max(1, (int) Math.ceil((domain.hi(v) - domain.lo(v)) / h - 1e-9));
        }
        return cnt;
    }

    private static long cells(int[] cnt) {
        long c = 1;
        for (int x : cnt) {
            c *= x;
        }
        return c;
    }

    private static int index(Box domain, double h, int[] cnt, double[] p) {
        int idx = 0;
        for (int v = 0; v < cnt.length; v++) {
            int i = (int) Math.floor((p[v] - domain.lo(v)) / h);
            i = Math.min(cnt[v] - 1, Math.max(0, i));
            idx = idx * cnt[v] + i;
        }
        return idx;
    }

    /** The box the map covers. */
    public Box domain() {
        return domain;
    }

    /** The side of a cell. */
    public double cell() {
        return cell;
    }

    /** Whether the cell holding {@code p} (clipped to the domain) is not taken for an obstacle. */
    public boolean isFree(double[] p) {
        return !obstacle.get(index(domain, cell, count, p));
    }

    /**
     * Whether the straight segment from {@code a} to {@code b} meets no obstacle cell (checked at
     * points half a cell apart, {@code b} included, {@code a} not).
     */
    public boolean pathFree(double[] a, double[] b) {
        double len = 0;
        for (int v = 0; v < a.length; v++) {
            len += (b[v] - a[v]) * (b[v] - a[v]);
        }
        len = Math.sqrt(len);
        if (near != null && len <= reach && !near.get(index(domain, cell, count, a))) {
            return true;
        }
        return walkFree(a, b, len);
    }

    /** {@link #pathFree}'s walk along the segment from {@code a} to {@code b}, of length {@code len}. */
    private boolean walkFree(double[] a, double[] b, double len) {
        int steps = Math.max(1, (int) Math.ceil(len / (cell / 2)));
        double[] p = new double[a.length];
        for (int i = 1; i <= steps; i++) {
            double f = (double) i / steps;
            for (int v = 0; v < a.length; v++) {
                p[v] = a[v] + f * (b[v] - a[v]);
            }
            if (obstacle.get(index(domain, cell, count, p))) {
                return false;
            }
        }
        return true;
    }

    /** The fraction of cells that are not taken for an obstacle. */
    public double freeFraction() {
        return 1 - (double) obstacle.cardinality() / cells(count);
    }
}
