package io.github.qualmdp.chart;

import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.awt.geom.Rectangle2D;

import org.jfree.chart.annotations.AbstractXYAnnotation;
import org.jfree.chart.axis.ValueAxis;
import org.jfree.chart.plot.PlotRenderingInfo;
import org.jfree.chart.plot.XYPlot;

/**
 * A raster laid over a data rectangle: pixel {@code (i, j)} of the image covers column {@code i}
 * from the left, row {@code j} from the top. Drawn with nearest-neighbour scaling, so cells keep
 * sharp edges.
 */
final class RasterAnnotation extends AbstractXYAnnotation {
    private static final long serialVersionUID = 1L;
    private final transient BufferedImage image;
    private final double xMin;
    private final double xMax;
    private final double yMin;
    private final double yMax;

    RasterAnnotation(BufferedImage image, double xMin, double xMax, double yMin, double yMax) {
        this.image = image;
        this.xMin = xMin;
        this.xMax = xMax;
        this.yMin = yMin;
        this.yMax = yMax;
    }

    @Override
    public void draw(Graphics2D g2, XYPlot plot, Rectangle2D dataArea, ValueAxis domainAxis, ValueAxis rangeAxis,
                     int rendererIndex, PlotRenderingInfo info) {
        double x0 = domainAxis.valueToJava2D(xMin, dataArea, plot.getDomainAxisEdge());
        double x1 = domainAxis.valueToJava2D(xMax, dataArea, plot.getDomainAxisEdge());
        double yTop = rangeAxis.valueToJava2D(yMax, dataArea, plot.getRangeAxisEdge());
        double yBottom = rangeAxis.valueToJava2D(yMin, dataArea, plot.getRangeAxisEdge());
        Object old = g2.getRenderingHint(RenderingHints.KEY_INTERPOLATION);
        g2.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_NEAREST_NEIGHBOR);
        int ix = (int) Math.round(Math.min(x0, x1));
        int iy = (int) Math.round(yTop);
        int iw = (int) Math.round(Math.max(x0, x1)) - ix;
        int ih = (int) Math.round(yBottom) - iy;
        g2.drawImage(image, ix, iy, iw, ih, null);
        if (old != null) {
            g2.setRenderingHint(RenderingHints.KEY_INTERPOLATION, old);
        }
    }
}
