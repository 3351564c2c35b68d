package io.github.qualmdp.chart;

import java.awt.Color;
import java.awt.Paint;

import org.jfree.chart.renderer.PaintScale;

/**
 * The colours of the figures (paper fig. 4): goals in blues, darker for a higher reward; zones
 * of negative reward in yellows, darker for a more negative one; zero reward a light neutral
 * grey; obstacles dark grey. Values (heat maps) on a dark-to-bright scale, brighter = higher.
 */
public final class Palette {
    /** Zero reward. */
    public static final Color NEUTRAL = new Color(0xE4, 0xE4, 0xE4);
    /** Obstacles. */
    public static final Color OBSTACLE = new Color(0x55, 0x55, 0x55);
    /** Arrows. */
    public static final Color ARROW = new Color(0x10, 0x10, 0x10);
    /** The start marker. */
    public static final Color START = new Color(0xD0, 0x20, 0x20);

    private static final Color BLUE_LIGHT = new Color(0xBD, 0xD7, 0xEE);
    private static final Color BLUE_DARK = new Color(0x08, 0x30, 0x6B);
    private static final Color YELLOW_LIGHT = new Color(0xFF, 0xF3, 0x8A);
    private static final Color YELLOW_DARK = new Color(0xB0, 0x80, 0x00);
    // value scale stops (dark violet -> red -> orange -> pale yellow), increasing brightness
    private static final Color[] VALUE_STOPS = {
        new Color(0x10, 0x08, 0x30), new Color(0x55, 0x10, 0x6E), new Color(0xA8, 0x2E, 0x5A),
        new Color(0xE8, 0x63, 0x2A), new Color(0xFA, 0xB0, 0x30), new Color(0xFC, 0xF5, 0xB0)};

    private Palette() {
    }

    /**
     * The colour of {@code reward} on a scale whose most positive reward is {@code maxPositive}
     * and most negative {@code minNegative} (0 when there is none of that sign).
     */
    public static Color reward(double reward, double maxPositive, double minNegative) {
        if (Double.isNaN(reward) || Math.abs(reward) < 1e-9) {
            return NEUTRAL;
        }
        if (reward > 0) {
            return ramp(maxPositive > 0 ? Math.min(1, reward / maxPositive) : 1, BLUE_LIGHT, BLUE_DARK);
        }
        return ramp(minNegative < 0 ? Math.min(1, reward / minNegative) : 1, YELLOW_LIGHT, YELLOW_DARK);
    }

    /** Neutral to light over the first fifth of the scale (a reward near 0 looks near neutral), then light to dark. */
    private static Color ramp(double t, Color light, Color dark) {
        return t < 0.2 ? mix(NEUTRAL, light, t / 0.2) : mix(light, dark, (t - 0.2) / 0.8);
    }

    /** The colour of {@code value} on the heat-map scale from {@code lo} (dark) to {@code hi} (bright). */
    public static Color value(double value, double lo, double hi) {
        double t = hi > lo ? (value - lo) / (hi - lo) : 0.5;
        t = Math.max(0, Math.min(1, Double.isNaN(t) ? 0 : t));
        double p = t * (VALUE_STOPS.length - 1);
        int i = Math.min(VALUE_STOPS.length - 2, (int) p);
        return mix(VALUE_STOPS[i], VALUE_STOPS[i + 1], p - i);
    }

    /** Dark red, the largest loss of the loss scale. */
    private static final Color LOSS_DARK = new Color(0x99, 0x00, 0x0D);

    /**
     * The colour of a loss {@code v} against the oracle on the scale 0 (white: no loss, also for a
     * gain) to {@code hi} (dark red).
     */
    public static Color loss(double v, double hi) {
        double t = hi > 0 ? v / hi : 0;
        t = Math.max(0, Math.min(1, Double.isNaN(t) ? 0 : t));
        return mix(Color.WHITE, LOSS_DARK, Math.sqrt(t));
    }

    /** Distinct colours of actions (a colour-blind safe qualitative scheme), repeated past eight. */
    private static final Color[] ACTIONS = {
        new Color(0x00, 0x72, 0xB2), new Color(0xE6, 0x9F, 0x00), new Color(0x00, 0x9E, 0x73),
        new Color(0xCC, 0x79, 0xA7), new Color(0x56, 0xB4, 0xE9), new Color(0xD5, 0x5E, 0x00),
        new Color(0xF0, 0xE4, 0x42), new Color(0x99, 0x99, 0x99)};

    /** The colour of action {@code index}. */
    public static Color action(int index) {
        return ACTIONS[Math.floorMod(index, ACTIONS.length)];
    }

    /** {@code c} blended towards white by {@code amount} in [0, 1]. */
    public static Color pale(Color c, double amount) {
        return mix(c, Color.WHITE, amount);
    }

    /** Linear blend of two colours, {@code t} = 0 gives {@code a}. */
    public static Color mix(Color a, Color b, double t) {
        return new Color(lerp(a.getRed(), b.getRed(), t), lerp(a.getGreen(), b.getGreen(), t),
                lerp(a.getBlue(), b.getBlue(), t));
    }

    private static int lerp(int a, int b, double t) {
        return (int) Math.round(a + (b - a) * t);
    }

    /** Relative luminance in [0, 255] (for choosing black or white text). */
    public static double luminance(Color c) {
        return 0.2126 * c.getRed() + 0.7152 * c.getGreen() + 0.0722 * c.getBlue();
    }

    /** Black or white, whichever reads better on {@code background}. */
    public static Color textOn(Color background) {
        return luminance(background) < 120 ? Color.WHITE : Color.BLACK;
    }

    /** The reward scale as a JFreeChart paint scale (for a colour-bar legend). */
    public static PaintScale rewardScale(double minNegative, double maxPositive) {
        return scale(Math.min(minNegative, -1e-9), Math.max(maxPositive, 1e-9),
                v -> reward(v, maxPositive, minNegative));
    }

    /** The value scale as a JFreeChart paint scale. */
    public static PaintScale valueScale(double lo, double hi) {
        double h = hi > lo ? hi : lo + 1;
        return scale(lo, h, v -> value(v, lo, h));
    }

    /** The loss scale from 0 to {@code hi} as a JFreeChart paint scale. */
    public static PaintScale lossScale(double hi) {
        double h = hi > 0 ? hi : 1;
        return scale(0, h, v -> loss(v, h));
    }

    private static PaintScale scale(double lo, double hi, java.util.function.DoubleFunction<Paint> paint) {
        return new PaintScale() {
            @Override
            public double getLowerBound() {
                return lo;
            }

            @Override
            public double getUpperBound() {
                return hi;
            }

            @Override
            public Paint getPaint(double v) {
                return paint.apply(v);
            }
        };
    }
}
