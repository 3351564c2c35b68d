package io.github.qualmdp.chart;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.geom.GeneralPath;
import java.awt.geom.Line2D;
import java.awt.geom.Rectangle2D;

import org.jfree.chart.annotations.AbstractXYAnnotation;
import org.jfree.chart.axis.ValueAxis;
import org.jfree.chart.plot.PlotRenderingInfo;
import org.jfree.chart.plot.XYPlot;

/**
 * An arrow in data coordinates, centred on {@code (cx, cy)}, of length {@code length} (data
 * units) along the unit vector {@code (dx, dy)}: a shaft and a filled triangular head at the tip.
 */
final class ArrowAnnotation extends AbstractXYAnnotation {
    private static final long serialVersionUID = 1L;
    private final double cx;
    private final double cy;
    private final double dx;
    private final double dy;
    private final double length;
    private final Color colour;

    ArrowAnnotation(double cx, double cy, double dx, double dy, double length, Color colour) {
        this.cx = cx;
        this.cy = cy;
        this.dx = dx;
        this.dy = dy;
        this.length = length;
        this.colour = colour;
    }

    @Override
    public void draw(Graphics2D g2, XYPlot plot, Rectangle2D dataArea, ValueAxis domainAxis, ValueAxis rangeAxis,
                     int rendererIndex, PlotRenderingInfo info) {
        double h = length / 2;
        double x0 = domainAxis.valueToJava2D(cx - dx * h, dataArea, plot.getDomainAxisEdge());
        double y0 = rangeAxis.valueToJava2D(cy - dy * h, dataArea, plot.getRangeAxisEdge());
        double x1 = domainAxis.valueToJava2D(cx + dx * h, dataArea, plot.getDomainAxisEdge());
        double y1 = rangeAxis.valueToJava2D(cy + dy * h, dataArea, plot.getRangeAxisEdge());
        double len = Math.hypot(x1 - x0, y1 - y0);
        if (len < 1) {
            return;
        }
        double ux = (x1 - x0) / len;
        double uy = (y1 - y0) / len;
        double head = Math.max(5, Math.min(16, len * 0.4));
        double half = head * 0.5;
        double bx = x1 - ux * head;
        double by = y1 - uy * head;
        g2.setPaint(colour);
        g2.setStroke(new BasicStroke((float) Math.max(1.3, Math.min(3, len / 14)), BasicStroke.CAP_BUTT,
                BasicStroke.JOIN_MITER));
        g2.draw(new Line2D.Double(x0, y0, bx, by));
        GeneralPath p = new GeneralPath();
        p.moveTo(x1, y1);
        p.lineTo(bx - uy * half, by + ux * half);
        p.lineTo(bx + uy * half, by - ux * half);
        p.closePath();
        g2.fill(p);
    }
}
