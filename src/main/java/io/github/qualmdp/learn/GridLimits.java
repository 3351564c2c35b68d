package io.github.qualmdp.learn;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.QTree;
import io.github.qualmdp.qtree.RewardTree;

import java.util.List;

/**
 * How large a uniform grid of cells is, counted without building it, and the checks that refuse one
 * too large before any learning: its cells against the q-state {@link Limits limit} (naming a cell
 * that fits), its transition table against Java's array limit and the heap. {@link Learner}'s grid
 * baseline and the commands that refuse a request before they write anything use them.
 */
final class GridLimits {
    private GridLimits() {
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
        requireGridFeasible(cells, actions, String.valueOf(cell));
    }

    static void requireGridFeasible(long cells, int actions, String cell) {
        double entries = (double) cells * cells;
        if (entries > Integer.MAX_VALUE - 8) {
            throw new io.github.qualmdp.files.InvalidInputException(String.format(java.util.Locale.ROOT,
                    "grid baseline: --grid-cell %s gives %.3g cells, whose transition table (cells x cells) is "
                            + "beyond any memory; use a coarser --grid-cell", cell, (double) cells));
        }
        io.github.qualmdp.mdp.ModelTooLargeException.requireFits("grid baseline of " + cells + " cells of " + cell
                + " m (use a coarser --grid-cell)", (long) (12 * entries * Math.max(1, actions)));
    }

    /**
     * Checks, without building it, that a uniform grid of {@code cell} over {@code domain} (one
     * interval per variable of {@code vars}) has at most {@link Limits#qStates()} cells.
     *
     * @throws InvalidInputException naming the cell count, the limit and how to raise it
     */
    public static void checkGrid(List<String> vars, Box domain, double cell, Limits limits) {
        long cells = alignedCells(domain, cell);
        if (cells > limits.qStates()) {
            String fits = fittingCell(domain, limits.qStates());
            throw Limits.exceeded("a grid of --grid-cell " + cell + " over " + vars + " has " + count(cells) + " cells",
                    limits.qStates(), "q-states", "qstates", fits == null ? null : "--grid-cell " + fits + " fits it");
        }
    }

    /**
     * The finest cell whose uniform grid over {@code domain} has at most {@code maxCells} cells (as
     * {@link #checkGrid} counts them), or 0 when the domain is a point and any cell fits. Where no
     * cell fits (the grid's cuts sit at multiples of the cell, so a domain around 0 always has a cut
     * at 0), the coarsest grid's cell, which {@link #checkGrid} then refuses.
     */
    public static double finestCell(Box domain, long maxCells) {
        if (maxCells < 1) {
            throw new IllegalArgumentException("maxCells must be >= 1, got " + maxCells);
        }
        double volume = 1;
        int spanned = 0;
        double coarsest = 0;
        for (int v = 0; v < domain.dimensions(); v++) {
            double w = domain.hi(v) - domain.lo(v);
            if (w > 0) {
                volume *= w;
                spanned++;
            }
            coarsest = Math.max(coarsest, 2 * Math.max(Math.abs(domain.lo(v)), Math.abs(domain.hi(v))));
        }
        if (spanned == 0) {
            return 0;
        }
        // a grid aligned to the multiples of the cell has up to one more cell a variable than the
        // volume says: widen until it fits; past the coarsest cell only 0 can cut, and nothing changes
        double cell = Math.pow(volume / maxCells, 1.0 / spanned);
        while (alignedCells(domain, cell) > maxCells && cell < coarsest) {
            cell *= 1.001;
        }
        return cell;
    }

    /**
     * {@link #finestCell} rounded up to three significant digits, as a flag's value, where its grid
     * fits {@code maxCells}; null when no grid fits. What a refusal names for a log in other units
     * than metres (millimetres: 0.5 is then a grid of 400 million cells over 10 m).
     */
    private static String fittingCell(Box domain, long maxCells) {
        double c = finestCell(domain, maxCells);
        if (!(c > 0) || !Double.isFinite(c)) {
            return null;
        }
        java.math.BigDecimal b = new java.math.BigDecimal(c).round(new java.math.MathContext(3, java.math.RoundingMode.UP));
        for (int i = 0; i < 100; i++) {
            double v = b.doubleValue();
            if (alignedCells(domain, v) <= maxCells) {
                return b.stripTrailingZeros().toPlainString();
            }
            b = b.add(b.ulp());
        }
        return null;
    }

    /** The cells of {@link QTree#uniformGrid} of {@code cell} over {@code domain}, saturated at {@link Long#MAX_VALUE}. */
    private static long alignedCells(Box domain, double cell) {
        long cells = 1;
        for (int v = 0; v < domain.dimensions(); v++) {
            cells = saturatedProduct(cells, gridCells(domain.lo(v), domain.hi(v), cell));
        }
        return cells;
    }

    static long saturatedProduct(long a, long b) {
        long p = a * b;
        return b != 0 && (p / b != a || p < 0) ? Long.MAX_VALUE : p;
    }

    static String count(long n) {
        return n == Long.MAX_VALUE ? "more than 9.2e18" : Long.toString(n);
    }

    /**
     * The cells of {@link QTree#uniformGrid} on one variable: one more than the multiples of
     * {@code cell} strictly inside {@code (lo, hi)}, counted without enumerating them.
     */
    static long gridCells(double lo, double hi, double cell) {
        if (!(cell > 0) || !Double.isFinite(cell) || !(hi > lo)) {
            return 1;
        }
        double span = (hi - lo) / cell;
        if (!(span < 1e15)) {
            return Long.MAX_VALUE;
        }
        long k = (long) Math.floor(lo / cell);
        while (k * cell <= lo) {
            k++;
        }
        long last = (long) Math.ceil(hi / cell);
        while (last * cell >= hi) {
            last--;
        }
        return Math.max(0, last - k + 1) + 1;
    }
}
