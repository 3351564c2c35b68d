package io.github.qualmdp.chart;

import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Point2D;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;

import org.jfree.chart.ChartRenderingInfo;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.plot.XYPlot;

/**
 * A chart drawn into an image, with the data area it was drawn in, so that a point in metres can
 * be found on the picture ({@link #toPixel}). {@link #of} draws an area chart with equal metres
 * per pixel on both axes: it widens or narrows the image until the data area has the area's
 * aspect ratio (the data area at the first width comes from a layout pass into a one-pixel image,
 * so a figure is drawn in full once).
 *
 * @param image    the picture (RGB)
 * @param dataArea the plot's data area in image pixels; null for a picture that is not an XY plot
 * @param chart    the chart drawn, or null
 */
public record Rendered(BufferedImage image, Rectangle2D dataArea, JFreeChart chart) {

    /** Draws {@code chart} at {@code height} pixels high, the width fitted to {@code aspect} (width/height of the data, NaN: {@code width} as given). */
    public static Rendered of(JFreeChart chart, int width, int height, double aspect) {
        if (Double.isFinite(aspect) && chart.getPlot() instanceof XYPlot) {
            // the data area at this width, from a layout pass that draws into a single pixel
            Rectangle2D area = paint(chart, new BufferedImage(1, 1, BufferedImage.TYPE_INT_RGB), width, height);
            double want = area.getHeight() * aspect;
            int w = (int) Math.round(width + want - area.getWidth());
            if (Math.abs(w - width) > 1 && w > 100 && w < 4 * width) {
                return draw(chart, w, height);
            }
        }
        return draw(chart, width, height);
    }

    private static Rendered draw(JFreeChart chart, int width, int height) {
        BufferedImage img = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        Rectangle2D area = paint(chart, img, width, height);
        return new Rendered(img, area, chart);
    }

    /** Draws {@code chart} laid out on width x height into {@code img}; the XY data area, or null. */
    private static Rectangle2D paint(JFreeChart chart, BufferedImage img, int width, int height) {
        Graphics2D g = img.createGraphics();
        try {
            g.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_NEAREST_NEIGHBOR);
            g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            ChartRenderingInfo info = new ChartRenderingInfo();
            chart.draw(g, new Rectangle2D.Double(0, 0, width, height), info);
            Rectangle2D area = chart.getPlot() instanceof XYPlot ? info.getPlotInfo().getDataArea() : null;
            return area == null ? null : (Rectangle2D) area.clone();
        } finally {
            g.dispose();
        }
    }

    /** The pixel of point {@code (x, y)} (data units) on the image of an XY chart. */
    public Point2D toPixel(double x, double y) {
        XYPlot p = (XYPlot) chart.getPlot();
        double px = p.getDomainAxis().valueToJava2D(x, dataArea, p.getDomainAxisEdge());
        double py = p.getRangeAxis().valueToJava2D(y, dataArea, p.getRangeAxisEdge());
        return new Point2D.Double(px, py);
    }

    /** The RGB colour at the pixel of point {@code (x, y)}. */
    public java.awt.Color colourAt(double x, double y) {
        Point2D p = toPixel(x, y);
        return new java.awt.Color(image.getRGB((int) Math.floor(p.getX()), (int) Math.floor(p.getY())));
    }
}
