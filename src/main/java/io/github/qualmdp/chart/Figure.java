package io.github.qualmdp.chart;

import io.github.qualmdp.learn.ModelView;

import java.awt.image.BufferedImage;
import java.util.Objects;

import org.jfree.chart.JFreeChart;

/**
 * One figure of a run: its file name, a short tab label, and either a JFreeChart chart over the
 * area (drawn with the area's aspect) or a ready image (the reward tree); the model it shows,
 * if any (for the viewer's hover).
 *
 * @param file   file name in the run folder ({@code area.png}, …)
 * @param label  short label (viewer tab)
 * @param chart  the chart, or null for an image figure
 * @param image  the image, or null for a chart figure
 * @param aspect width over height of the data area (NaN: any)
 * @param model  the model shown, or null (the area, the oracle)
 */
public record Figure(String file, String label, JFreeChart chart, BufferedImage image, double aspect,
                     ModelView model) {
    public Figure {
        Objects.requireNonNull(file, "file");
        Objects.requireNonNull(label, "label");
        if ((chart == null) == (image == null)) {
            throw new IllegalArgumentException("a figure has either a chart or an image: " + file);
        }
    }

    /** The figure drawn at about {@code size} pixels high. */
    public Rendered render(int size) {
        return chart != null ? Rendered.of(chart, size, size, aspect) : new Rendered(image, null, null);
    }
}
