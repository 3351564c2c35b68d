package io.github.qualmdp.chart;

import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.learn.Diagnostics;
import io.github.qualmdp.learn.ModelView;
import io.github.qualmdp.qtree.QTree;
import io.github.qualmdp.scenario.Area;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * The two-dimensional picture of a model's state space that the area figures are drawn on: two
 * numeric state variables as axes over a range, and a value for every other variable (fixed where
 * no simulator derives it from the position). With a scenario the axes are {@code x} and {@code y}
 * in metres over its area and the simulator derives the bound sensors; without one (a folder of
 * {@code learn}) the axes are the first two numeric variables, the Q-tree's first, over the
 * Q-tree's domain (or the data's range), every other variable at its most frequent (nominal) or
 * median (numeric) value in the data ({@link Diagnostics}).
 *
 * @param x      the horizontal axis's variable
 * @param y      the vertical axis's variable
 * @param area   the range drawn
 * @param xIndex the schema index of {@code x}
 * @param yIndex the schema index of {@code y}
 * @param base   a state in schema order whose other variables hold their fixed values
 * @param metres whether the axes are positions in metres (a scenario's)
 * @param fixed  the fixed variables as text ({@code boundX = none, …}), empty when none or derived
 */
public record Plane(String x, String y, Area area, int xIndex, int yIndex, double[] base, boolean metres,
                    String fixed) {
    public Plane {
        Objects.requireNonNull(x, "x");
        Objects.requireNonNull(y, "y");
        Objects.requireNonNull(area, "area");
        base = base.clone();
    }

    /** The plane of a scenario: x and y in metres over its area. */
    public static Plane ofScenario(Area a, TransitionSchema schema) {
        return new Plane("x", "y", a, schema.indexOf("x"), schema.indexOf("y"), new double[schema.size()], true, "");
    }

    /**
     * The plane of a model without a scenario, from its data's diagnostics (null: from the model alone,
     * every other variable at its first value or 0).
     *
     * @return the plane, or null when the model has fewer than two numeric state variables
     */
    public static Plane ofModel(ModelView m, Diagnostics d) {
        TransitionSchema schema = m.policy().abstraction().schema();
        QTree t = m.policy().abstraction().qtree();
        List<String> axes = Diagnostics.planeVariables(schema, t.variables());
        if (axes.isEmpty()) {
            return null;
        }
        double[] base = new double[schema.size()];
        List<String> fixed = new ArrayList<>();
        for (int v = 0; v < schema.size(); v++) {
            String name = schema.variable(v).name();
            if (axes.contains(name)) {
                continue;
            }
            Diagnostics.Variable dv = d == null ? null : d.variable(name);
            base[v] = dv != null ? dv.typical() : 0;
            fixed.add(name + " = " + (schema.variable(v).isNumeric() ? AreaGeometry.number(base[v])
                    : schema.variable(v).values().get((int) base[v])));
        }
        double[] rx = range(axes.get(0), t, d);
        double[] ry = range(axes.get(1), t, d);
        return new Plane(axes.get(0), axes.get(1), new Area(rx[0], rx[1], ry[0], ry[1]), schema.indexOf(axes.get(0)),
                schema.indexOf(axes.get(1)), base, false, String.join(", ", fixed));
    }

    private static double[] range(String var, QTree t, Diagnostics d) {
        int i = t.variables().indexOf(var);
        double lo = Double.NaN;
        double hi = Double.NaN;
        if (i >= 0) {
            lo = t.domain().lo(i);
            hi = t.domain().hi(i);
        }
        Diagnostics.Variable dv = d == null ? null : d.variable(var);
        if (!(Double.isFinite(lo) && Double.isFinite(hi) && hi > lo) && dv != null) {
            lo = dv.min();
            hi = dv.max();
        }
        if (!(Double.isFinite(lo) && Double.isFinite(hi))) {
            lo = 0;
            hi = 1;
        }
        return hi > lo ? new double[] {lo, hi} : new double[] {lo - 0.5, hi + 0.5};
    }

    /** A copy of the base state with the axes at {@code (px, py)}. */
    public double[] state(double px, double py) {
        double[] s = base.clone();
        s[xIndex] = px;
        s[yIndex] = py;
        return s;
    }

    /** The axis label of the horizontal axis. */
    public String xLabel() {
        return metres ? x + " (m)" : x;
    }

    /** The axis label of the vertical axis. */
    public String yLabel() {
        return metres ? y + " (m)" : y;
    }
}
