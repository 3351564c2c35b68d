package io.github.qualmdp.chart;

import io.github.qualmdp.learn.ModelView;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.QState;
import io.github.qualmdp.qtree.QTree;
import io.github.qualmdp.scenario.Area;
import io.github.qualmdp.scenario.Circle;
import io.github.qualmdp.scenario.Rect;
import io.github.qualmdp.scenario.Region;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Shape;
import io.github.qualmdp.sim.World;

import java.awt.geom.Ellipse2D;
import java.awt.geom.Rectangle2D;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * The geometry of the figures drawn over the navigation area, apart from the drawing
 * ({@link AreaCharts}): the area's aspect, the reward and value ranges the colour scales span, a
 * q-state's box on the plane, the parts of a box where the bound sensors are constant, the
 * arrows of a policy, the q-state and value at a point, and the numbers as the figures write them.
 * The viewer's read-out under the cursor asks the same questions.
 */
public final class AreaGeometry {
    private AreaGeometry() {
    }

    /** Width over height of the scenario's area: the aspect a picture should keep. */
    public static double aspect(Scenario s) {
        return s.area().width() / s.area().height();
    }

    /** The reward colour scale of a scenario: its most negative and most positive reward (0 if none). */
    public static double[] rewardRange(Scenario s) {
        double lo = Math.min(0, s.defaultReward());
        double hi = Math.max(0, s.defaultReward());
        for (Region r : s.regions()) {
            lo = Math.min(lo, r.reward());
            hi = Math.max(hi, r.reward());
        }
        return new double[] {lo, hi};
    }

    /**
     * The reward colour scale of a run: its scenario's, or without one the lowest and highest mean
     * reward of the models' q-states (and 0).
     */
    public static double[] rewardRange(RunData run) {
        if (run.scenario() != null) {
            return rewardRange(run.scenario());
        }
        double lo = 0;
        double hi = 0;
        for (ModelView m : new ModelView[] {run.qualitative(), run.grid(), run.refined()}) {
            if (m != null) {
                for (QState q : m.qstates()) {
                    if (Double.isFinite(q.reward())) {
                        lo = Math.min(lo, q.reward());
                        hi = Math.max(hi, q.reward());
                    }
                }
            }
        }
        return new double[] {lo, hi};
    }

    /** Width over height of the run's plane: the aspect a picture should keep (1 without metres). */
    public static double aspect(RunData run) {
        return run.plane().metres() ? run.plane().area().width() / run.plane().area().height() : 1;
    }

    /** Whether every action names a direction of the plane ({@link #direction}). */
    static boolean directed(List<String> actions) {
        return !actions.isEmpty() && actions.stream().allMatch(a -> direction(a) >= 0);
    }

    /** The direction an action names: {@link World#RIGHT}, LEFT, UP, DOWN ({@code +x}, {@code -x}, …), else -1. */
    static int direction(String action) {
        return switch (action.toLowerCase(Locale.ROOT)) {
            case "right", "+x", "east" -> World.RIGHT;
            case "left", "-x", "west" -> World.LEFT;
            case "up", "+y", "north" -> World.UP;
            case "down", "-y", "south" -> World.DOWN;
            default -> -1;
        };
    }

    static double[] unit(String action) {
        return World.unit(direction(action));
    }

    /** The parts of q-state {@code q} where the policy is drawn: its sensor cells with a scenario, else its box. */
    static List<double[]> cells(RunData run, ModelView m, QState q) {
        double[] box = xy(m, q, run.plane());
        return run.scenario() != null ? sensorCells(box, run.scenario()) : List.of(box);
    }

    /** An arrow of a policy figure: centre (m), action index, length (m), whether it is a q-state's main arrow. */
    public record PolicyArrow(double x, double y, int action, double length, boolean main, int qstate) {
    }

    /** The arrows of {@link #policy}: per q-state its main arrow, then the differing sensor sub-areas. */
    public static List<PolicyArrow> arrows(RunData run, ModelView m) {
        List<PolicyArrow> out = new ArrayList<>();
        List<String> names = m.policy().actionNames();
        for (QState q : m.qstates()) {
            List<double[]> cells = cells(run, m, q);
            if (cells.isEmpty()) {
                continue;
            }
            double[] big = cells.get(0);
            for (double[] c : cells) {
                if (area(c) > area(big)) {
                    big = c;
                }
            }
            int main = action(run, m, big);
            out.add(new PolicyArrow(cx(big), cy(big), main, length(run, big, names.get(main), 0.25, 0.9), true,
                    q.id()));
            for (double[] c : cells) {
                if (c == big) {
                    continue;
                }
                int a = action(run, m, c);
                if (a != main) {
                    out.add(new PolicyArrow(cx(c), cy(c), a, length(run, c, names.get(a), 0.12, 0.32), false,
                            q.id()));
                }
            }
        }
        return out;
    }

    static int action(RunData run, ModelView m, double[] cell) {
        return m.policy().act(run.observe(cx(cell), cy(cell)));
    }

    /** An arrow's length in data units: 70% of the cell along its direction, within {@code min..max} metres (scaled to the plane). */
    private static double length(RunData run, double[] cell, String action, double min, double max) {
        int d = direction(action);
        double extent = d == World.RIGHT || d == World.LEFT ? cell[1] - cell[0] : cell[3] - cell[2];
        Area a = run.plane().area();
        double scale = run.plane().metres() ? 1 : Math.max(a.width(), a.height()) / 10;
        return Math.max(min * scale, Math.min(max * scale, 0.7 * extent));
    }

    private static double area(double[] c) {
        return (c[1] - c[0]) * (c[3] - c[2]);
    }

    private static double cx(double[] c) {
        return (c[0] + c[1]) / 2;
    }

    private static double cy(double[] c) {
        return (c[2] + c[3]) / 2;
    }

    /**
     * The parts of {@code box} ({@code {xLo, xHi, yLo, yHi}}) on which the bound sensors are
     * constant: {@code low} below {@code min + step}, {@code high} above {@code max - step}.
     */
    static List<double[]> sensorCells(double[] box, Scenario s) {
        Area a = s.area();
        double[] xs = s.boundSensors() ? new double[] {a.xMin(), a.xMin() + s.step(), a.xMax() - s.step(), a.xMax()}
                : new double[] {a.xMin(), a.xMax()};
        double[] ys = s.boundSensors() ? new double[] {a.yMin(), a.yMin() + s.step(), a.yMax() - s.step(), a.yMax()}
                : new double[] {a.yMin(), a.yMax()};
        List<double[]> out = new ArrayList<>();
        for (int i = 0; i + 1 < xs.length; i++) {
            double x0 = Math.max(box[0], xs[i]);
            double x1 = Math.min(box[1], xs[i + 1]);
            if (!(x1 - x0 > 1e-9)) {
                continue;
            }
            for (int j = 0; j + 1 < ys.length; j++) {
                double y0 = Math.max(box[2], ys[j]);
                double y1 = Math.min(box[3], ys[j + 1]);
                if (y1 - y0 > 1e-9) {
                    out.add(new double[] {x0, x1, y0, y1});
                }
            }
        }
        return out;
    }

    /** The value of {@code m} at every raster point (obstacles: NaN). */
    public static double valueAt(RunData run, ModelView m, double x, double y) {
        return run.isFree(x, y) ? m.value(run.observe(x, y)) : Double.NaN;
    }

    /** The lowest and highest value of the run's models and oracle over free points of a lattice. */
    public static double[] valueRange(RunData run) {
        double lo = Double.POSITIVE_INFINITY;
        double hi = Double.NEGATIVE_INFINITY;
        Area a = run.plane().area();
        int n = 120;
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < n; j++) {
                double x = a.xMin() + (i + 0.5) * a.width() / n;
                double y = a.yMin() + (j + 0.5) * a.height() / n;
                if (!run.isFree(x, y)) {
                    continue;
                }
                for (ModelView m : new ModelView[] {run.qualitative(), run.grid(), run.refined()}) {
                    if (m != null) {
                        double v = m.value(run.observe(x, y));
                        lo = Math.min(lo, v);
                        hi = Math.max(hi, v);
                    }
                }
                if (run.oracle() != null) {
                    double v = run.oracle().value(x, y);
                    lo = Math.min(lo, v);
                    hi = Math.max(hi, v);
                }
            }
        }
        return lo <= hi ? new double[] {lo, hi} : new double[] {0, 1};
    }

    /**
     * The box of q-state {@code q} as {@code {xLo, xHi, yLo, yHi}} in the area, whichever order
     * the Q-tree keeps its variables in; a variable the Q-tree does not split spans the area.
     */
    public static double[] xy(ModelView m, QState q, Area a) {
        return xy(m, q, m.policy().abstraction().schema().variable(0).name(),
                m.policy().abstraction().schema().variable(1).name(), a);
    }

    /** The box of q-state {@code q} as {@code {xLo, xHi, yLo, yHi}} on plane {@code pl}. */
    public static double[] xy(ModelView m, QState q, Plane pl) {
        return xy(m, q, pl.x(), pl.y(), pl.area());
    }

    private static double[] xy(ModelView m, QState q, String xName, String yName, Area a) {
        QTree t = m.policy().abstraction().qtree();
        Box b = q.box();
        int ix = t.variables().indexOf(xName);
        int iy = t.variables().indexOf(yName);
        return new double[] {ix < 0 ? a.xMin() : Math.max(a.xMin(), b.lo(ix)), ix < 0 ? a.xMax() : Math.min(a.xMax(), b.hi(ix)),
            iy < 0 ? a.yMin() : Math.max(a.yMin(), b.lo(iy)), iy < 0 ? a.yMax() : Math.min(a.yMax(), b.hi(iy))};
    }

    /** A reward as the figures write it: signed, at most two decimals. */
    public static String rewardLabel(double r) {
        return signed(r);
    }

    /** A number as the figures write it: at most four significant digits. */
    public static String number(double v) {
        String t = String.format(Locale.ROOT, "%.4g", v);
        return t.contains("e") ? t : t.replaceAll("(\\.\\d*?)0+$", "$1").replaceAll("\\.$", "");
    }

    static String signed(double r) {
        String t = String.format(Locale.ROOT, "%.2f", r).replaceAll("\\.?0+$", "");
        return r > 0 ? "+" + t : t;
    }

    /** The name of the q-state of {@code m} at {@code (x, y)}. */
    public static String qstateAt(RunData run, ModelView m, double x, double y) {
        return m.qstates().get(m.policy().abstraction().qualify(run.observe(x, y))[0]).name();
    }

    /** The 1, 2 or 5 times a power of ten nearest above {@code raw}. */
    static double niceStep(double raw) {
        double p = Math.pow(10, Math.floor(Math.log10(raw)));
        double f = raw / p;
        return (f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10) * p;
    }

    /** The AWT shape of a scenario's rect or circle, in metres. */
    static java.awt.Shape shape(Shape s) {
        if (s instanceof Rect r) {
            return new Rectangle2D.Double(r.xMin(), r.yMin(), r.xMax() - r.xMin(), r.yMax() - r.yMin());
        }
        Circle c = (Circle) s;
        return new Ellipse2D.Double(c.cx() - c.r(), c.cy() - c.r(), 2 * c.r(), 2 * c.r());
    }

    /** The rectangle of a box {@code {xLo, xHi, yLo, yHi}}. */
    static Rectangle2D rect(double[] b) {
        return new Rectangle2D.Double(b[0], b[2], b[1] - b[0], b[3] - b[2]);
    }
}
