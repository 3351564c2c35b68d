package io.github.qualmdp.chart;

import static io.github.qualmdp.chart.AreaGeometry.action;
import static io.github.qualmdp.chart.AreaGeometry.arrows;
import static io.github.qualmdp.chart.AreaGeometry.cells;
import static io.github.qualmdp.chart.AreaGeometry.directed;
import static io.github.qualmdp.chart.AreaGeometry.direction;
import static io.github.qualmdp.chart.AreaGeometry.niceStep;
import static io.github.qualmdp.chart.AreaGeometry.rect;
import static io.github.qualmdp.chart.AreaGeometry.rewardRange;
import static io.github.qualmdp.chart.AreaGeometry.shape;
import static io.github.qualmdp.chart.AreaGeometry.signed;
import static io.github.qualmdp.chart.AreaGeometry.unit;
import static io.github.qualmdp.chart.AreaGeometry.xy;

import io.github.qualmdp.eval.LossMap;
import io.github.qualmdp.eval.Oracle;
import io.github.qualmdp.learn.ModelView;
import io.github.qualmdp.qtree.QState;
import io.github.qualmdp.scenario.Area;
import io.github.qualmdp.scenario.Region;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Shape;
import io.github.qualmdp.sim.World;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.Paint;
import java.awt.RenderingHints;
import java.awt.TexturePaint;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.function.DoubleBinaryOperator;

import org.jfree.chart.JFreeChart;
import org.jfree.chart.LegendItem;
import org.jfree.chart.LegendItemCollection;
import org.jfree.chart.annotations.XYShapeAnnotation;
import org.jfree.chart.annotations.XYTextAnnotation;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.block.BlockBorder;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.PaintScale;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.chart.title.LegendTitle;
import org.jfree.chart.title.PaintScaleLegend;
import org.jfree.chart.title.TextTitle;
import org.jfree.chart.ui.RectangleEdge;
import org.jfree.chart.ui.RectangleInsets;
import org.jfree.chart.ui.TextAnchor;
import org.jfree.data.xy.XYSeriesCollection;

/**
 * The figures drawn over the navigation area, as JFreeChart charts (XY plots in metres, built
 * without any window): the area with its regions (paper fig. 4), the q-state partition
 * (fig. 6 left), a policy as arrows (fig. 6 right) for a learned model or the oracle, and a value
 * function as a heat map. Everything comes from a {@link RunData}: nothing is learned here. The
 * geometry they are drawn from (boxes, arrows, ranges, the read-out under the viewer's cursor) is
 * {@link AreaGeometry}'s.
 */
public final class AreaCharts {
    /** Raster cells along the longer side of the area (heat maps, the area's reward picture). */
    public static final int RASTER = 250;
    /** Lattice spacing (m) of the oracle's arrows. */
    public static final double ORACLE_SPACING = 0.5;
    static final Font TITLE = new Font(Font.SANS_SERIF, Font.BOLD, 16);
    static final Font SUBTITLE = new Font(Font.SANS_SERIF, Font.PLAIN, 11);
    private static final BasicStroke THIN = new BasicStroke(0.8f);
    private static final BasicStroke OUTLINE = new BasicStroke(1.2f);

    private AreaCharts() {
    }

    static Color rewardColour(Scenario s, double reward) {
        double[] r = rewardRange(s);
        return Palette.reward(reward, r[1], r[0]);
    }

    static Color rewardColour(double[] range, double reward) {
        return Palette.reward(reward, range[1], range[0]);
    }

    /** Fig. 4: regions coloured by reward, obstacles hatched, the start marked. */
    public static JFreeChart area(RunData run) {
        Scenario s = run.scenario();
        World w = run.world();
        XYPlot p = basePlot(s.area());
        p.addAnnotation(raster(s.area(), (x, y) -> w.isFree(x, y) ? Integer.MIN_VALUE : 0,
                (x, y) -> rewardColour(s, w.reward(x, y)).getRGB()));
        for (Region r : s.regions()) {
            Color c = rewardColour(s, r.reward());
            p.addAnnotation(new XYShapeAnnotation(shape(r.shape()), OUTLINE, c.darker(), null));
        }
        obstacles(p, s);
        for (Region r : s.regions()) {
            Color c = rewardColour(s, r.reward());
            String label = (r.name() == null ? "" : r.name() + " ") + signed(r.reward());
            double cx = (r.shape().minX() + r.shape().maxX()) / 2;
            double cy = (r.shape().minY() + r.shape().maxY()) / 2;
            p.addAnnotation(new BoxLabelAnnotation(label, r.shape().minX(), r.shape().maxX(), r.shape().minY(),
                    r.shape().maxY(), Palette.textOn(c)));
        }
        start(p, s);
        LegendItemCollection items = new LegendItemCollection();
        Map<String, Color> seen = new LinkedHashMap<>();
        List<Region> sorted = new ArrayList<>(s.regions());
        sorted.sort((a, b) -> Double.compare(b.reward(), a.reward()));
        for (Region r : sorted) {
            seen.putIfAbsent("reward " + signed(r.reward()), rewardColour(s, r.reward()));
        }
        seen.putIfAbsent("reward " + signed(s.defaultReward()) + " (elsewhere)", rewardColour(s, s.defaultReward()));
        seen.forEach((k, c) -> items.add(legendItem(k, c)));
        if (!s.obstacles().isEmpty()) {
            items.add(legendItem("obstacle", hatch()));
        }
        LegendItem st = new LegendItem("start", null, null, null, new Ellipse2D.Double(-5, -5, 10, 10), Palette.START);
        items.add(st);
        p.setFixedLegendItems(items);
        JFreeChart c = chart("Navigation area: " + s.name(), p, true);
        c.addSubtitle(subtitle("goals in blue, darker = higher reward; negative zones in yellow, darker = more "
                + "negative" + (s.obstacles().isEmpty() ? "" : "; obstacles hatched")));
        return c;
    }

    /** Fig. 6 left: every q-state's box outlined, filled by its reward, labelled with its name. */
    public static JFreeChart partition(RunData run, ModelView m, String title) {
        Scenario s = run.scenario();
        Plane pl = run.plane();
        double[] range = rewardRange(run);
        XYPlot p = basePlot(pl);
        List<QState> qs = m.qstates();
        for (QState q : qs) {
            Color c = rewardColour(range, q.reward());
            p.addAnnotation(new XYShapeAnnotation(rect(xy(m, q, pl)), THIN, Color.BLACK, c));
        }
        obstacles(p, s);
        if (qs.size() <= 120) {
            List<BoxLabelAnnotation.Label> labels = new ArrayList<>();
            for (QState q : qs) {
                labels.add(new BoxLabelAnnotation.Label(q.name(), xy(m, q, pl),
                        Palette.textOn(rewardColour(range, q.reward()))));
            }
            p.addAnnotation(new BoxLabelAnnotation(labels));
        }
        start(p, s);
        JFreeChart c = chart(title, p, false);
        c.addSubtitle(subtitle(qs.size() + " q-states; fill = mean reward observed in the q-state" + fixed(pl)));
        double[] r = range;
        c.addSubtitle(colourBar(Palette.rewardScale(r[0], r[1]), "reward"));
        return c;
    }

    /**
     * Fig. 6 right: the policy of a model. Every part of a q-state where the bound sensors are
     * constant (the whole q-state without a simulator) is filled with its action's colour; with
     * actions that name a direction ({@code right}, {@code left}, {@code up}, {@code down}) one arrow
     * per q-state at the centre of its largest part and a small arrow on every other part whose
     * action differs. A legend names the actions and the arrows; q-states are labelled in their
     * top-left corner.
     */
    public static JFreeChart policy(RunData run, ModelView m, String title) {
        Scenario s = run.scenario();
        Plane pl = run.plane();
        XYPlot p = basePlot(pl);
        List<String> names = m.policy().actionNames();
        boolean directed = directed(names);
        for (QState q : m.qstates()) {
            for (double[] cell : cells(run, m, q)) {
                Color c = Palette.pale(Palette.action(action(run, m, cell)), 0.5);
                p.addAnnotation(new XYShapeAnnotation(rect(cell), null, null, c));
            }
        }
        Color grid = new Color(0x70, 0x70, 0x70);
        for (QState q : m.qstates()) {
            p.addAnnotation(new XYShapeAnnotation(rect(xy(m, q, pl)), THIN, grid, null));
        }
        obstacles(p, s);
        int arrows = 0;
        if (directed) {
            for (AreaGeometry.PolicyArrow a : arrows(run, m)) {
                double[] u = unit(names.get(a.action()));
                p.addAnnotation(new ArrowAnnotation(a.x(), a.y(), u[0], u[1], a.length(), Palette.ARROW));
                arrows++;
            }
        }
        if (m.qstates().size() <= 120) {
            List<BoxLabelAnnotation.Label> labels = new ArrayList<>();
            for (QState q : m.qstates()) {
                labels.add(new BoxLabelAnnotation.Label(q.name(), xy(m, q, pl), new Color(0x30, 0x30, 0x30)));
            }
            p.addAnnotation(new BoxLabelAnnotation(labels, true));
        }
        start(p, s);
        LegendItemCollection items = new LegendItemCollection();
        for (int a = 0; a < names.size(); a++) {
            items.add(legendItem(names.get(a) + (directed ? " " + ARROW_GLYPHS.get(direction(names.get(a))) : ""),
                    Palette.pale(Palette.action(a), 0.5)));
        }
        p.setFixedLegendItems(items);
        JFreeChart c = chart(title, p, true);
        String how = !directed ? "fill: the action of each q-state"
                : m.qstates().size() > 100 ? "fill and arrow: the action of each cell"
                : s == null ? "fill and arrow: the q-state's action"
                : "large arrow: the q-state's action; small arrows and fill: where a bound sensor changes it";
        c.addSubtitle(subtitle(m.qstates().size() + " q-states" + (directed ? ", " + arrows + " arrows" : "") + "; "
                + how + fixed(pl)));
        return c;
    }

    private static final List<String> ARROW_GLYPHS = List.of("\u2192", "\u2190", "\u2191", "\u2193");

    private static String fixed(Plane pl) {
        return pl.fixed().isEmpty() ? "" : "; drawn at " + pl.fixed();
    }

    /** The oracle's policy: an arrow at every point of a lattice with {@code spacing} metres, in free space. */
    public static JFreeChart oraclePolicy(RunData run, double spacing) {
        Scenario s = run.scenario();
        Oracle o = run.oracle();
        World w = run.world();
        Area ar = s.area();
        XYPlot p = basePlot(ar);
        p.addAnnotation(raster(ar, (x, y) -> w.isFree(x, y) ? Integer.MIN_VALUE : 0,
                (x, y) -> Palette.pale(rewardColour(s, w.reward(x, y)), 0.45).getRGB()));
        obstacles(p, s);
        int n = 0;
        for (double x = ar.xMin() + spacing / 2; x < ar.xMax(); x += spacing) {
            for (double y = ar.yMin() + spacing / 2; y < ar.yMax(); y += spacing) {
                if (!w.isFree(x, y)) {
                    continue;
                }
                int a = o.act(run.observe(x, y));
                double[] u = World.unit(a);
                p.addAnnotation(new ArrowAnnotation(x, y, u[0], u[1], spacing * 0.7, Palette.ARROW));
                n++;
            }
        }
        start(p, s);
        JFreeChart c = chart("Oracle policy: " + s.name(), p, false);
        c.addSubtitle(subtitle(String.format(Locale.ROOT, "value iteration on a %.3g m grid (%d cells); "
                + "%d arrows, one every %.2g m", o.cell(), o.states(), n, spacing)));
        return c;
    }

    /**
     * The data's coverage: the samples at t of each cell of the plane (white: none, darker: more, on
     * a square-root scale), with the qualitative model's q-states outlined.
     */
    public static JFreeChart coverage(RunData run) {
        io.github.qualmdp.learn.Diagnostics.Coverage cv = run.diagnostics().coverage();
        Plane pl = run.plane();
        XYPlot p = basePlot(pl);
        int nx = cv.counts().length;
        int ny = cv.counts()[0].length;
        int max = Math.max(1, cv.max());
        BufferedImage img = new BufferedImage(nx, ny, BufferedImage.TYPE_INT_RGB);
        Color none = Color.WHITE;
        Color full = new Color(0x08, 0x30, 0x6B);
        for (int i = 0; i < nx; i++) {
            for (int j = 0; j < ny; j++) {
                int n = cv.counts()[i][j];
                Color c = n == 0 ? none : Palette.mix(new Color(0xC6, 0xDB, 0xEF), full, Math.sqrt((double) n / max));
                img.setRGB(i, ny - 1 - j, c.getRGB());
            }
        }
        p.addAnnotation(new RasterAnnotation(img, cv.xMin(), cv.xMax(), cv.yMin(), cv.yMax()));
        for (QState q : run.qualitative().qstates()) {
            p.addAnnotation(new XYShapeAnnotation(rect(xy(run.qualitative(), q, pl)), THIN, new Color(0xD0, 0x20, 0x20),
                    null));
        }
        obstacles(p, run.scenario());
        JFreeChart c = chart("Data coverage: " + run.name(), p, false);
        c.addSubtitle(subtitle(String.format(Locale.ROOT, "samples at t per cell (%d x %d cells; white: none, %d of "
                + "them; darkest: %d); red: the q-states", nx, ny, cv.empty(), cv.max())));
        return c;
    }

    /** A model's value function as a heat map over the area, on the colour scale {@code lo .. hi}. */
    public static JFreeChart values(RunData run, ModelView m, double lo, double hi, String title) {
        return heat(run, (x, y) -> m.value(run.observe(x, y)), lo, hi, title,
                "value of the factored state at each position (discounted return), brighter = higher");
    }

    /** The oracle's value function as a heat map. */
    public static JFreeChart oracleValues(RunData run, double lo, double hi) {
        Oracle o = run.oracle();
        return heat(run, o::value, lo, hi, "Oracle value function: " + run.name(),
                "optimal value on the oracle's fine grid (discounted return), brighter = higher");
    }

    /**
     * Where {@code m}'s policy loses against the oracle ({@link LossMap}): every cell filled by its
     * mean loss of return on the colour scale 0 .. {@code hi} (white: none; a cell inside an
     * obstacle grey), {@code m}'s q-states outlined.
     */
    public static JFreeChart loss(RunData run, ModelView m, LossMap map, double hi, String title) {
        Scenario s = run.scenario();
        Plane pl = run.plane();
        XYPlot p = basePlot(pl);
        p.addAnnotation(raster(pl.area(), (x, y) -> run.isFree(x, y) ? Integer.MIN_VALUE : 0, (x, y) -> {
            double v = map.at(x, y);
            return (Double.isNaN(v) ? Palette.OBSTACLE : Palette.loss(v, hi)).getRGB();
        }));
        for (QState q : m.qstates()) {
            p.addAnnotation(new XYShapeAnnotation(rect(xy(m, q, pl)), THIN, new Color(0, 0, 0, 90), null));
        }
        obstacles(p, s);
        regions(p, s, new Color(0x08, 0x30, 0x6B));
        start(p, s);
        JFreeChart c = chart(title, p, false);
        c.addSubtitle(subtitle(String.format(Locale.ROOT, "oracle's return minus the policy's from %d starts in each "
                + "of %d x %d cells (same moves for both); dashed: reward regions; mean over the cells %.3f%s",
                map.perCell(), map.nx(),
                map.ny(), map.mean(), map.max() > hi ? String.format(Locale.ROOT, "; cells above %.1f saturate", hi)
                        : "")));
        c.addSubtitle(colourBar(Palette.lossScale(hi), "loss of return"));
        return c;
    }

    private static JFreeChart heat(RunData run, DoubleBinaryOperator value, double lo, double hi, String title,
                                   String sub) {
        Scenario s = run.scenario();
        Plane pl = run.plane();
        XYPlot p = basePlot(pl);
        p.addAnnotation(raster(pl.area(), (x, y) -> run.isFree(x, y) ? Integer.MIN_VALUE : 0,
                (x, y) -> Palette.value(value.applyAsDouble(x, y), lo, hi).getRGB()));
        obstacles(p, s);
        regions(p, s, new Color(255, 255, 255, 150));
        start(p, s);
        JFreeChart c = chart(title, p, false);
        c.addSubtitle(subtitle(sub + (s != null ? "; dashed: reward regions" : fixed(pl))));
        c.addSubtitle(colourBar(Palette.valueScale(lo, hi), "value"));
        return c;
    }

    // ---- building blocks

    interface RasterColour {
        int rgb(double x, double y);
    }

    /** A raster over the area: {@code mask} returns MIN_VALUE for a free point, else the obstacle colour is used. */
    private static RasterAnnotation raster(Area a, DoubleBinaryOperator mask, RasterColour colour) {
        int nx;
        int ny;
        if (a.width() >= a.height()) {
            nx = RASTER;
            ny = Math.max(1, (int) Math.round(RASTER * a.height() / a.width()));
        } else {
            ny = RASTER;
            nx = Math.max(1, (int) Math.round(RASTER * a.width() / a.height()));
        }
        BufferedImage img = new BufferedImage(nx, ny, BufferedImage.TYPE_INT_RGB);
        for (int i = 0; i < nx; i++) {
            double x = a.xMin() + (i + 0.5) * a.width() / nx;
            for (int j = 0; j < ny; j++) {
                double y = a.yMax() - (j + 0.5) * a.height() / ny;
                boolean free = mask.applyAsDouble(x, y) == Integer.MIN_VALUE;
                img.setRGB(i, j, free ? colour.rgb(x, y) : Palette.OBSTACLE.getRGB());
            }
        }
        return new RasterAnnotation(img, a.xMin(), a.xMax(), a.yMin(), a.yMax());
    }

    static XYPlot basePlot(Plane pl) {
        XYPlot p = basePlot(pl.area());
        p.getDomainAxis().setLabel(pl.xLabel());
        p.getRangeAxis().setLabel(pl.yLabel());
        if (!pl.metres()) {
            Area a = pl.area();
            ((NumberAxis) p.getDomainAxis()).setTickUnit(new org.jfree.chart.axis.NumberTickUnit(niceStep(a.width() / 10)));
            ((NumberAxis) p.getRangeAxis()).setTickUnit(new org.jfree.chart.axis.NumberTickUnit(niceStep(a.height() / 10)));
        }
        return p;
    }

    static XYPlot basePlot(Area a) {
        NumberAxis x = new NumberAxis("x (m)");
        x.setRange(a.xMin(), a.xMax());
        x.setTickUnit(new org.jfree.chart.axis.NumberTickUnit(niceStep(Math.max(a.width(), a.height()) / 10)));
        x.setLabelFont(new Font(Font.SANS_SERIF, Font.PLAIN, 13));
        NumberAxis y = new NumberAxis("y (m)");
        y.setRange(a.yMin(), a.yMax());
        y.setTickUnit(new org.jfree.chart.axis.NumberTickUnit(niceStep(Math.max(a.width(), a.height()) / 10)));
        y.setLabelFont(new Font(Font.SANS_SERIF, Font.PLAIN, 13));
        XYPlot p = new XYPlot(new XYSeriesCollection(), x, y, new XYLineAndShapeRenderer(false, false));
        p.setBackgroundPaint(Palette.NEUTRAL);
        p.setDomainGridlinesVisible(false);
        p.setRangeGridlinesVisible(false);
        p.setAxisOffset(RectangleInsets.ZERO_INSETS);
        p.setOutlinePaint(Color.BLACK);
        p.setOutlineStroke(new BasicStroke(1f));
        return p;
    }

    static JFreeChart chart(String title, XYPlot p, boolean legend) {
        JFreeChart c = new JFreeChart(title, TITLE, p, legend);
        c.setBackgroundPaint(Color.WHITE);
        c.setPadding(new RectangleInsets(6, 6, 6, 14));
        if (legend) {
            LegendTitle l = c.getLegend();
            l.setPosition(RectangleEdge.BOTTOM);
            l.setFrame(BlockBorder.NONE);
            l.setItemFont(new Font(Font.SANS_SERIF, Font.PLAIN, 12));
        }
        return c;
    }

    static TextTitle subtitle(String text) {
        TextTitle t = new TextTitle(text, SUBTITLE);
        t.setPaint(new Color(0x44, 0x44, 0x44));
        t.setPadding(new RectangleInsets(0, 4, 6, 4));
        return t;
    }

    private static PaintScaleLegend colourBar(PaintScale scale, String label) {
        NumberAxis axis = new NumberAxis(label);
        axis.setRange(scale.getLowerBound(), scale.getUpperBound());
        axis.setTickUnit(new org.jfree.chart.axis.NumberTickUnit(
                niceStep((scale.getUpperBound() - scale.getLowerBound()) / 8)));
        axis.setLabelFont(new Font(Font.SANS_SERIF, Font.PLAIN, 12));
        PaintScaleLegend l = new PaintScaleLegend(scale, axis);
        l.setPosition(RectangleEdge.RIGHT);
        l.setAxisLocation(org.jfree.chart.axis.AxisLocation.TOP_OR_RIGHT);
        l.setStripWidth(14);
        l.setSubdivisionCount(200);
        l.setMargin(new RectangleInsets(40, 12, 40, 0));
        l.setAxisOffset(4);
        return l;
    }

    /** The reward regions of {@code s} outlined, dashed, in {@code colour}. */
    private static void regions(XYPlot p, Scenario s, Color colour) {
        if (s == null) {
            return;
        }
        for (Region r : s.regions()) {
            p.addAnnotation(new XYShapeAnnotation(shape(r.shape()), new BasicStroke(1f, BasicStroke.CAP_BUTT,
                    BasicStroke.JOIN_MITER, 10f, new float[] {4f, 3f}, 0f), colour, null));
        }
    }

    private static void obstacles(XYPlot p, Scenario s) {
        if (s == null) {
            return;
        }
        for (Shape o : s.obstacles()) {
            p.addAnnotation(new XYShapeAnnotation(shape(o), THIN, Color.BLACK, hatch()));
        }
    }

    private static void start(XYPlot p, Scenario s) {
        if (s == null) {
            return;
        }
        double r = 0.012 * Math.max(s.area().width(), s.area().height());
        double x = s.start().x();
        double y = s.start().y();
        p.addAnnotation(new XYShapeAnnotation(new Ellipse2D.Double(x - r, y - r, 2 * r, 2 * r), new BasicStroke(1.5f),
                Color.WHITE, Palette.START));
        XYTextAnnotation t = new XYTextAnnotation("start", x + 1.8 * r, y);
        t.setFont(new Font(Font.SANS_SERIF, Font.BOLD, 12));
        t.setPaint(Palette.START);
        t.setBackgroundPaint(new Color(255, 255, 255, 190));
        t.setTextAnchor(TextAnchor.CENTER_LEFT);
        p.addAnnotation(t);
    }

    static Paint hatch() {
        BufferedImage img = new BufferedImage(8, 8, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        g.setColor(Palette.OBSTACLE);
        g.fillRect(0, 0, 8, 8);
        g.setColor(new Color(0xB0, 0xB0, 0xB0));
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_OFF);
        g.drawLine(0, 7, 7, 0);
        g.dispose();
        return new TexturePaint(img, new Rectangle2D.Double(0, 0, 8, 8));
    }

    private static LegendItem legendItem(String label, Paint fill) {
        return new LegendItem(label, null, null, null, true, new Rectangle2D.Double(-6, -6, 12, 12), true, fill,
                true, Color.DARK_GRAY, new BasicStroke(0.8f), false, new Rectangle2D.Double(0, 0, 1, 1),
                new BasicStroke(1f), Color.BLACK);
    }
}
