package io.github.qualmdp.job;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.files.Decimals;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.Quote;
import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.motion.MotionCheck;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.RewardTree;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * The resolution of {@code learn}'s grid baseline as a user gives it ({@code --grid-cell}): one size
 * for every variable ({@code 0.5}, in the log's units) or a size per variable
 * ({@code theta=0.314,theta_dot=0.8}; a variable not named gets the default that follows its range).
 * Not given (null), the data decide ({@link #resolve}): a log whose moves pass the motion check (a
 * robot's, whose displacement does not depend on where it starts) keeps {@link GridCell#DEFAULT} on
 * every variable, as always; any other log gets {@link #SIDE_2D} cells a side on two variables over
 * each variable's range (about 400 cells whatever the number of variables), since one size in the
 * log's units gives one cell to a variable of small range (a car's velocity of range 0.14).
 *
 * @param all         one size for every variable, or null
 * @param perVariable a size per named variable (empty when {@code all} is given)
 */
public record GridCellSpec(Double all, Map<String, Double> perVariable) {
    /** Cells a side over two variables of the range-following default: the robot world's 50 cm over 10 m. */
    public static final int SIDE_2D = 20;

    public GridCellSpec {
        perVariable = Map.copyOf(perVariable);
    }

    /**
     * Parses {@code SIZE} or {@code VAR=SIZE,VAR=SIZE…}.
     *
     * @throws InvalidInputException naming {@code --grid-cell} and the entry
     */
    public static GridCellSpec parse(String text) {
        String t = text.trim();
        if (!t.contains("=")) {
            return new GridCellSpec(GridCell.check(Flags.GRID_CELL, number(t, t)), Map.of());
        }
        Map<String, Double> m = new LinkedHashMap<>();
        for (String part : t.split(",", -1)) {
            int eq = part.indexOf('=');
            String name = eq < 0 ? "" : part.substring(0, eq).trim();
            if (name.isEmpty()) {
                throw new InvalidInputException(Flags.GRID_CELL + " '" + Quote.text(text, 60) + "': expected SIZE or "
                        + "VAR=SIZE,VAR=SIZE (theta=0.314,theta_dot=0.8), got '" + Quote.text(part, 40) + "'");
            }
            double c = GridCell.check(Flags.GRID_CELL + " " + name, number(part.substring(eq + 1).trim(), text));
            if (m.put(name, c) != null) {
                throw new InvalidInputException(Flags.GRID_CELL + ": '" + Quote.text(name, 40) + "' is named twice");
            }
        }
        return new GridCellSpec(null, m);
    }

    private static double number(String s, String text) {
        double v = Decimals.parse(s);
        if (Double.isNaN(v) && !s.equalsIgnoreCase("nan")) {
            throw new InvalidInputException(Flags.GRID_CELL + " '" + Quote.text(text, 60) + "': '" + Quote.text(s, 30)
                    + "' is not a decimal number (expected SIZE or VAR=SIZE,…)");
        }
        return v;
    }

    /**
     * The grid this spec (null: not given) asks for on {@code log}: one size ({@link Resolved#all}) or
     * a size per reward variable, in their order.
     *
     * @throws InvalidInputException when a named variable is not a reward variable of the log
     */
    public static Resolved resolve(GridCellSpec spec, TransitionDataset log, LearnOptions o) {
        if (spec != null && spec.all() != null) {
            return new Resolved(spec.all(), null, null);
        }
        List<String> vars = RewardTree.resolveVariables(log.schema(), o.rewardVariables());
        if (spec == null) {
            MotionCheck check = MotionCheck.test(log, vars);
            if (check.holds()) {
                return new Resolved(GridCell.DEFAULT, null, null);
            }
        } else {
            for (String n : spec.perVariable().keySet()) {
                if (!vars.contains(n)) {
                    throw new InvalidInputException(Flags.GRID_CELL + " " + n + ": '" + Quote.text(n, 40) + "' is not a "
                            + "variable of the grid (its variables: " + String.join(", ", vars) + ")");
                }
            }
        }
        Box dom = o.domain() != null ? o.domain()
                : RewardTree.dataDomain(log, vars.stream().mapToInt(log.schema()::indexOf).toArray());
        long side = Math.max(2, Math.round(Math.pow(SIDE_2D, 2.0 / vars.size())));
        double[] cells = new double[vars.size()];
        StringBuilder said = new StringBuilder();
        for (int v = 0; v < cells.length; v++) {
            Double given = spec == null ? null : spec.perVariable().get(vars.get(v));
            double span = dom.hi(v) - dom.lo(v);
            cells[v] = given != null ? given : span > 0 ? span / side : GridCell.DEFAULT;
            said.append(v == 0 ? "" : ", ").append(String.format(Locale.ROOT, "%s=%.4g", vars.get(v), cells[v]));
        }
        String note = "grid baseline: --grid-cell " + said + (spec == null ? " (" + side + " cells a side over each "
                + "variable's range: the log's moves are not a robot's, so one size in its units would not fit every "
                + "variable; --grid-cell sets them)" : "");
        return new Resolved(null, cells, note);
    }

    /**
     * A resolved grid: one size {@code all}, or {@code cells} per reward variable (then {@code note}
     * says them, and why when the data chose them).
     */
    public record Resolved(Double all, double[] cells, String note) {
        public Resolved {
            cells = cells == null ? null : cells.clone();
        }

        @Override
        public double[] cells() {
            return cells == null ? null : cells.clone();
        }

        /** One warning per variable that the grid leaves a single cell (it cannot tell its values apart). */
        public List<String> singleCells(TransitionDataset log, LearnOptions o) {
            List<String> vars = RewardTree.resolveVariables(log.schema(), o.rewardVariables());
            Box dom = o.domain() != null ? o.domain()
                    : RewardTree.dataDomain(log, vars.stream().mapToInt(log.schema()::indexOf).toArray());
            List<String> out = new ArrayList<>();
            for (int v = 0; v < vars.size(); v++) {
                double c = all != null ? all : cells[v];
                double span = dom.hi(v) - dom.lo(v);
                if (span > 0 && io.github.qualmdp.learn.Learner.gridCells(new double[] {dom.lo(v)},
                        new double[] {dom.hi(v)}, c) == 1) {
                    out.add(String.format(Locale.ROOT, "grid baseline: '%s' gets a single cell (--grid-cell %s over its "
                            + "range [%.4g, %.4g]): the grid cannot tell its values apart; give it a finer cell "
                            + "(--grid-cell %s=%.3g)", vars.get(v), c, dom.lo(v), dom.hi(v), vars.get(v), span / 20));
                }
            }
            return out;
        }
    }
}
