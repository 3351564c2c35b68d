package io.github.qualmdp.chart;

import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.geom.Rectangle2D;
import java.util.ArrayList;
import java.util.List;

import org.jfree.chart.annotations.AbstractXYAnnotation;
import org.jfree.chart.axis.ValueAxis;
import org.jfree.chart.plot.PlotRenderingInfo;
import org.jfree.chart.plot.XYPlot;

/**
 * Labels centred on data boxes, each font size chosen at draw time to fit its box on screen
 * (from {@value #MAX} down to {@value #MIN} points). A label that does not fit its box even at
 * the smallest size is drawn at that size on a translucent white patch, unless the patch would
 * cover a label already drawn: then it is left out (the viewer's hover still names the box).
 */
final class BoxLabelAnnotation extends AbstractXYAnnotation {
    private static final long serialVersionUID = 1L;
    static final int MAX = 14;
    static final int MIN = 8;

    /** One label: its text, the box {@code {xLo, xHi, yLo, yHi}} in data units and its colour. */
    record Label(String text, double[] box, Color colour) {
    }

    private final List<Label> labels;
    private final boolean corner;

    BoxLabelAnnotation(List<Label> labels) {
        this(labels, false);
    }

    /**
     * Labels centred on their boxes, or with {@code corner} in each box's top-left corner at
     * {@value #MIN} to 11 points (left out where they do not fit), so that the centre stays free.
     */
    BoxLabelAnnotation(List<Label> labels, boolean corner) {
        this.labels = List.copyOf(labels);
        this.corner = corner;
    }

    BoxLabelAnnotation(String text, double xLo, double xHi, double yLo, double yHi, Color colour) {
        this(List.of(new Label(text, new double[] {xLo, xHi, yLo, yHi}, colour)));
    }

    @Override
    public void draw(Graphics2D g2, XYPlot plot, Rectangle2D dataArea, ValueAxis domainAxis, ValueAxis rangeAxis,
                     int rendererIndex, PlotRenderingInfo info) {
        List<Rectangle2D> placed = new ArrayList<>();
        List<Object[]> later = new ArrayList<>();
        if (corner) {
            drawCorners(g2, plot, dataArea, domainAxis, rangeAxis);
            return;
        }
        for (Label l : labels) {
            double x0 = domainAxis.valueToJava2D(l.box()[0], dataArea, plot.getDomainAxisEdge());
            double x1 = domainAxis.valueToJava2D(l.box()[1], dataArea, plot.getDomainAxisEdge());
            double y0 = rangeAxis.valueToJava2D(l.box()[2], dataArea, plot.getRangeAxisEdge());
            double y1 = rangeAxis.valueToJava2D(l.box()[3], dataArea, plot.getRangeAxisEdge());
            double w = Math.abs(x1 - x0);
            double h = Math.abs(y1 - y0);
            double cx = (x0 + x1) / 2;
            double cy = (y0 + y1) / 2;
            boolean drawn = false;
            for (int size = MAX; size >= MIN && !drawn; size--) {
                Font font = new Font(Font.SANS_SERIF, Font.BOLD, size);
                FontMetrics fm = g2.getFontMetrics(font);
                int tw = fm.stringWidth(l.text());
                if (tw + 2 <= w && fm.getAscent() + 1 <= h) {
                    g2.setFont(font);
                    g2.setPaint(l.colour());
                    float tx = (float) (cx - tw / 2.0);
                    float ty = (float) (cy + (fm.getAscent() - fm.getDescent()) / 2.0);
                    g2.drawString(l.text(), tx, ty);
                    placed.add(new Rectangle2D.Double(tx, ty - fm.getAscent(), tw, fm.getAscent() + fm.getDescent()));
                    drawn = true;
                }
            }
            if (!drawn) {
                later.add(new Object[] {l, cx, cy});
            }
        }
        Font font = new Font(Font.SANS_SERIF, Font.BOLD, MIN);
        FontMetrics fm = g2.getFontMetrics(font);
        g2.setFont(font);
        for (Object[] o : later) {
            Label l = (Label) o[0];
            int tw = fm.stringWidth(l.text());
            double tx = (double) o[1] - tw / 2.0;
            double ty = (double) o[2] + (fm.getAscent() - fm.getDescent()) / 2.0;
            Rectangle2D patch = new Rectangle2D.Double(tx - 2, ty - fm.getAscent(), tw + 4, fm.getAscent() + fm.getDescent());
            if (placed.stream().anyMatch(r -> r.intersects(patch))) {
                continue;
            }
            g2.setPaint(new Color(255, 255, 255, 210));
            g2.fill(patch);
            g2.setPaint(Color.BLACK);
            g2.drawString(l.text(), (float) tx, (float) ty);
            placed.add(patch);
        }
    }

    private void drawCorners(Graphics2D g2, XYPlot plot, Rectangle2D dataArea, ValueAxis domainAxis,
                             ValueAxis rangeAxis) {
        for (Label l : labels) {
            double x0 = domainAxis.valueToJava2D(l.box()[0], dataArea, plot.getDomainAxisEdge());
            double x1 = domainAxis.valueToJava2D(l.box()[1], dataArea, plot.getDomainAxisEdge());
            double y0 = rangeAxis.valueToJava2D(l.box()[2], dataArea, plot.getRangeAxisEdge());
            double y1 = rangeAxis.valueToJava2D(l.box()[3], dataArea, plot.getRangeAxisEdge());
            double left = Math.min(x0, x1);
            double top = Math.min(y0, y1);
            double w = Math.abs(x1 - x0);
            double h = Math.abs(y1 - y0);
            for (int size = 11; size >= MIN; size--) {
                Font font = new Font(Font.SANS_SERIF, Font.PLAIN, size);
                FontMetrics fm = g2.getFontMetrics(font);
                int tw = fm.stringWidth(l.text());
                if (tw + 6 <= w / 2 && fm.getHeight() + 4 <= h / 3) {
                    g2.setFont(font);
                    g2.setPaint(l.colour());
                    g2.drawString(l.text(), (float) (left + 3), (float) (top + 2 + fm.getAscent()));
                    break;
                }
            }
        }
    }
}
