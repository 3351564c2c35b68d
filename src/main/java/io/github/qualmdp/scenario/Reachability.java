package io.github.qualmdp.scenario;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;

/**
 * Where a robot can go in a scenario, on an occupancy grid of square cells over the area (cell
 * index {@code ix * ny + iy}, as the oracle numbers them). A cell is free when its centre lies in
 * no obstacle. From a free cell's centre a move goes {@code step} along one of the four actions,
 * perturbed by -1, 0 or +1 cells along and across it (the spread of the move's Gaussian noise),
 * is clipped to the area, and counts when its straight segment meets no obstacle (the rule of
 * docs/architecture.md §2, with the same {@link Shape#segmentCrosses} test as the simulator); it links the
 * cell to the free cell that holds the move's end. The start's cell is the root: a cell is
 * <em>reachable</em> when some chain of moves leads there from the start, and <em>returning</em>
 * when some chain leads from it back to the start.
 *
 * <p>{@link #violations()} lists what makes a world unfit for a benchmark: a start whose cell is not
 * free, free space that is not one connected piece (a free cell not reachable, or not returning),
 * no region of positive reward, and a region that decides the reward of no reachable free cell
 * (walled off, under an obstacle or hidden under earlier regions).
 */
public final class Reachability {
    /** Cells of a move's end around its noise-free end, along and across the move. */
    private static final int[] SPREAD = {-1, 0, 1};
    private static final int[] DX = {1, -1, 0, 0};
    private static final int[] DY = {0, 0, 1, -1};

    private final Scenario scenario;
    private final double cell;
    private final int nx;
    private final int ny;
    private final boolean[] free;
    private final boolean[] reachable;
    private final boolean[] returning;
    private final int startCell;
    private final int[] moveStart;
    private final int[] moveEnd;

    private Reachability(Scenario s, double cell, boolean shortcut) {
        if (!(cell > 0) || !Double.isFinite(cell)) {
            throw new IllegalArgumentException("cell = " + cell + " must be a finite number > 0");
        }
        this.scenario = s;
        this.cell = cell;
        Area a = s.area();
        nx = Math.max(1, (int) Math.ceil(a.width() / cell - 1e-9));
        ny = Math.max(1, (int) Math.ceil(a.height() / cell - 1e-9));
        int n = nx * ny;
        List<Shape> obs = s.obstacles();
        double[] box = new double[4 * obs.size()];
        for (int k = 0; k < obs.size(); k++) {
            Shape o = obs.get(k);
            box[4 * k] = o.minX();
            box[4 * k + 1] = o.maxX();
            box[4 * k + 2] = o.minY();
            box[4 * k + 3] = o.maxY();
        }
        free = new boolean[n];
        for (int c = 0; c < n; c++) {
            free[c] = !inObstacle(obs, centreX(c / ny), centreY(c % ny));
        }
        // forward moves in CSR form: start[c] .. start[c + 1] index the successor cells of c
        int moves = 4 * SPREAD.length * SPREAD.length;
        int[] start = new int[n + 1];
        int[] succ = new int[n * moves];
        int m = 0;
        int[] ends = new int[moves];
        int[] mark = new int[n];
        // on a lattice (the step a whole number of cells), a cell far from the edges and from every
        // obstacle has the same moves as every other such cell: index offsets, no segment tests
        int stepCells = (int) Math.round(s.step() / cell);
        boolean lattice = shortcut && stepCells >= 1 && Math.abs(stepCells * cell - s.step()) <= 1e-9 * s.step();
        boolean[] near = nearObstacle(box, s.step() + 2 * cell);
        int[] offsets = lattice ? latticeOffsets(stepCells) : new int[0];
        int margin = stepCells + 2;
        for (int c = 0; c < n; c++) {
            start[c] = m;
            if (!free[c]) {
                continue;
            }
            int ix = c / ny;
            int iy = c % ny;
            if (lattice && !near[c] && ix >= margin && ix < nx - margin && iy >= margin && iy < ny - margin) {
                for (int off : offsets) {
                    succ[m++] = c + off;
                }
                continue;
            }
            int e = moveEnds(c, obs, box, ends);
            for (int j = 0; j < e; j++) {
                if (mark[ends[j]] != c + 1) { // each successor once
                    mark[ends[j]] = c + 1;
                    succ[m++] = ends[j];
                }
            }
        }
        start[n] = m;
        moveStart = start;
        moveEnd = succ;
        startCell = cellOf(s.start().x(), s.start().y());
        reachable = new boolean[n];
        returning = new boolean[n];
        if (free[startCell]) {
            search(start, succ, startCell, reachable);
            searchBack(start, succ, m, startCell, returning);
        }
    }

    /**
     * The free cells other than {@code c} that a move from {@code c}'s centre ends in, along each
     * direction with the step spread by a cell along and across, a blocked segment left out; written
     * to {@code ends} (possibly twice each), their count returned.
     */
    private int moveEnds(int c, List<Shape> obs, double[] box, int[] ends) {
        Area a = scenario.area();
        double x = centreX(c / ny);
        double y = centreY(c % ny);
        int e = 0;
        for (int dir = 0; dir < 4; dir++) {
            double ux = DX[dir];
            double uy = DY[dir];
            for (int along : SPREAD) {
                for (int across : SPREAD) {
                    double len = scenario.step() + along * cell;
                    double tx = clip(x + len * ux - across * cell * uy, a.xMin(), a.xMax());
                    double ty = clip(y + len * uy + across * cell * ux, a.yMin(), a.yMax());
                    if (!blocked(obs, box, x, y, tx, ty)) {
                        int t = cellOf(tx, ty);
                        if (free[t] && t != c) {
                            ends[e++] = t;
                        }
                    }
                }
            }
        }
        return e;
    }

    /** Marks in {@code into} the cells from which {@code from} is reached: a search of the reverse of the {@code m} moves. */
    private void searchBack(int[] start, int[] succ, int m, int from, boolean[] into) {
        int n = nx * ny;
        // the reverse graph: who moves into c
        int[] rstart = new int[n + 1];
        for (int k = 0; k < m; k++) {
            rstart[succ[k] + 1]++;
        }
        for (int c = 0; c < n; c++) {
            rstart[c + 1] += rstart[c];
        }
        int[] fill = Arrays.copyOf(rstart, n);
        int[] pred = new int[m];
        for (int c = 0; c < n; c++) {
            for (int k = start[c]; k < start[c + 1]; k++) {
                pred[fill[succ[k]]++] = c;
            }
        }
        search(rstart, pred, from, into);
    }

    /** The reachability of {@code s} on cells of a tenth of its step (the oracle's default cell). */
    public static Reachability of(Scenario s) {
        return of(s, s.step() / 10);
    }

    /** The reachability of {@code s} on cells of {@code cell} metres. */
    public static Reachability of(Scenario s, double cell) {
        return new Reachability(s, cell, true);
    }

    /** As {@link #of(Scenario, double)}, every move computed geometrically (for tests of the lattice shortcut). */
    static Reachability geometric(Scenario s, double cell) {
        return new Reachability(s, cell, false);
    }

    /** The index offsets of the moves of a cell far from edges and obstacles, ascending. */
    private int[] latticeOffsets(int k) {
        int[] off = new int[4 * SPREAD.length * SPREAD.length];
        int i = 0;
        for (int dir = 0; dir < 4; dir++) {
            for (int along : SPREAD) {
                for (int across : SPREAD) {
                    int dx = (k + along) * DX[dir] - across * DY[dir];
                    int dy = (k + along) * DY[dir] + across * DX[dir];
                    off[i++] = dx * ny + dy;
                }
            }
        }
        Arrays.sort(off);
        return off;
    }

    /** Cells whose centre lies within {@code reach} of some obstacle's bounding box. */
    private boolean[] nearObstacle(double[] box, double reach) {
        boolean[] near = new boolean[nx * ny];
        Area a = scenario.area();
        for (int k = 0; k < box.length / 4; k++) {
            int x0 = Math.max(0, (int) Math.floor((box[4 * k] - reach - a.xMin()) / cell) - 1);
            int x1 = Math.min(nx - 1, (int) Math.ceil((box[4 * k + 1] + reach - a.xMin()) / cell) + 1);
            int y0 = Math.max(0, (int) Math.floor((box[4 * k + 2] - reach - a.yMin()) / cell) - 1);
            int y1 = Math.min(ny - 1, (int) Math.ceil((box[4 * k + 3] + reach - a.yMin()) / cell) + 1);
            for (int ix = x0; ix <= x1; ix++) {
                Arrays.fill(near, ix * ny + y0, ix * ny + y1 + 1, true);
            }
        }
        return near;
    }

    private static void search(int[] start, int[] next, int root, boolean[] seen) {
        int[] queue = new int[seen.length];
        int head = 0;
        int tail = 0;
        queue[tail++] = root;
        seen[root] = true;
        while (head < tail) {
            int c = queue[head++];
            for (int k = start[c]; k < start[c + 1]; k++) {
                int t = next[k];
                if (!seen[t]) {
                    seen[t] = true;
                    queue[tail++] = t;
                }
            }
        }
    }

    private static boolean inObstacle(List<Shape> obs, double x, double y) {
        for (Shape o : obs) {
            if (o.contains(x, y)) {
                return true;
            }
        }
        return false;
    }

    private static boolean blocked(List<Shape> obs, double[] box, double x0, double y0, double x1, double y1) {
        double lx = Math.min(x0, x1);
        double hx = Math.max(x0, x1);
        double ly = Math.min(y0, y1);
        double hy = Math.max(y0, y1);
        for (int k = 0; k < obs.size(); k++) {
            if (hx < box[4 * k] || lx > box[4 * k + 1] || hy < box[4 * k + 2] || ly > box[4 * k + 3]) {
                continue;
            }
            if (obs.get(k).segmentCrosses(x0, y0, x1, y1)) {
                return true;
            }
        }
        return false;
    }

    private static double clip(double v, double lo, double hi) {
        return v < lo ? lo : v > hi ? hi : v;
    }

    private double centreX(int ix) {
        Area a = scenario.area();
        return Math.min(a.xMin() + (ix + 0.5) * cell, (a.xMin() + ix * cell + a.xMax()) / 2);
    }

    private double centreY(int iy) {
        Area a = scenario.area();
        return Math.min(a.yMin() + (iy + 0.5) * cell, (a.yMin() + iy * cell + a.yMax()) / 2);
    }

    private int cellOf(double x, double y) {
        Area a = scenario.area();
        int ix = Math.min(nx - 1, Math.max(0, (int) Math.floor((x - a.xMin()) / cell)));
        int iy = Math.min(ny - 1, Math.max(0, (int) Math.floor((y - a.yMin()) / cell)));
        return ix * ny + iy;
    }

    /** The cells that the moves from cell {@code c} end in, ascending (none for a cell that is not free). */
    int[] successors(int c) {
        int[] s = Arrays.copyOfRange(moveEnd, moveStart[c], moveStart[c + 1]);
        Arrays.sort(s);
        return s;
    }

    /** The cell size in metres. */
    public double cell() {
        return cell;
    }

    /** Number of cells. */
    public int cells() {
        return free.length;
    }

    /** Number of free cells. */
    public int freeCells() {
        return count(free);
    }

    /** Number of cells reachable from the start. */
    public int reachableCells() {
        return count(reachable);
    }

    /** Number of cells from which the start is reachable. */
    public int returningCells() {
        return count(returning);
    }

    /** True when the cell that holds {@code (x, y)} is reachable from the start. */
    public boolean reachable(double x, double y) {
        return scenario.area().contains(x, y) && reachable[cellOf(x, y)];
    }

    /** True when the start's cell is free. */
    public boolean startFree() {
        return free[startCell];
    }

    /** True when every free cell is reachable from the start and the start from every free cell. */
    public boolean connected() {
        for (int c = 0; c < free.length; c++) {
            if (free[c] && !(reachable[c] && returning[c])) {
                return false;
            }
        }
        return true;
    }

    /** The share of cells whose centre lies in an obstacle. */
    public double obstacleFraction() {
        return 1 - (double) freeCells() / free.length;
    }

    /** Number of cells whose centre lies in region {@code i}. */
    public int regionCells(int i) {
        return countInRegion(i, c -> true);
    }

    /** Number of free cells whose centre lies in region {@code i}. */
    public int regionFreeCells(int i) {
        return countInRegion(i, c -> free[c]);
    }

    /**
     * Number of reachable free cells whose reward region i decides (the first region in file
     * order that holds the centre).
     */
    public int regionReachableCells(int i) {
        List<Region> rs = scenario.regions();
        return countInRegion(i, c -> reachable[c] && decider(rs, centreX(c / ny), centreY(c % ny)) == i);
    }

    /** The cells of region {@code i}'s bounding box whose centre is in the region and that pass {@code test}. */
    private int countInRegion(int i, java.util.function.IntPredicate test) {
        Shape r = scenario.regions().get(i).shape();
        Area a = scenario.area();
        int x0 = Math.max(0, (int) Math.floor((r.minX() - a.xMin()) / cell) - 1);
        int x1 = Math.min(nx - 1, (int) Math.ceil((r.maxX() - a.xMin()) / cell) + 1);
        int y0 = Math.max(0, (int) Math.floor((r.minY() - a.yMin()) / cell) - 1);
        int y1 = Math.min(ny - 1, (int) Math.ceil((r.maxY() - a.yMin()) / cell) + 1);
        int k = 0;
        for (int ix = x0; ix <= x1; ix++) {
            for (int iy = y0; iy <= y1; iy++) {
                int c = ix * ny + iy;
                if (r.contains(centreX(ix), centreY(iy)) && test.test(c)) {
                    k++;
                }
            }
        }
        return k;
    }

    private static int decider(List<Region> rs, double x, double y) {
        for (int i = 0; i < rs.size(); i++) {
            if (rs.get(i).shape().contains(x, y)) {
                return i;
            }
        }
        return -1;
    }

    /** What makes the world unfit (see the class comment), one message per problem; empty when fit. */
    public List<String> violations() {
        List<String> v = new ArrayList<>();
        if (!startFree()) {
            v.add(String.format(Locale.ROOT, "start (%s, %s): its %s m cell's centre is inside an obstacle",
                    scenario.start().x(), scenario.start().y(), cell));
            return v;
        }
        int freeCount = freeCells();
        int unreachable = 0;
        int stuck = 0;
        for (int c = 0; c < free.length; c++) {
            if (free[c] && !reachable[c]) {
                unreachable++;
            }
            if (free[c] && !returning[c]) {
                stuck++;
            }
        }
        if (unreachable > 0) {
            v.add(String.format(Locale.ROOT, "free space is not connected: %d of %d free cells are not reachable "
                    + "from the start", unreachable, freeCount));
        }
        if (stuck > 0) {
            v.add(String.format(Locale.ROOT, "free space is not connected: from %d of %d free cells the start is "
                    + "not reachable", stuck, freeCount));
        }
        List<Region> rs = scenario.regions();
        if (rs.stream().noneMatch(r -> r.reward() > 0)) {
            v.add("no region has a positive reward (no goal)");
        }
        for (int i = 0; i < rs.size(); i++) {
            if (regionReachableCells(i) == 0) {
                v.add("regions[" + i + "] (" + rs.get(i).name() + ") decides the reward of no free cell that is "
                        + "reachable from the start");
            }
        }
        return v;
    }

    private static int count(boolean[] b) {
        int k = 0;
        for (boolean x : b) {
            if (x) {
                k++;
            }
        }
        return k;
    }
}
