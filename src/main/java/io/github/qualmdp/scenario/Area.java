package io.github.qualmdp.scenario;

/**
 * The closed navigation area {@code [xMin, xMax] x [yMin, yMax]} in metres; requires finite
 * bounds with {@code xMin < xMax} and {@code yMin < yMax} and finite sides.
 */
public record Area(double xMin, double xMax, double yMin, double yMax) {
    public Area {
        Checks.box(xMin, xMax, yMin, yMax);
        if (!Double.isFinite(xMax - xMin) || !Double.isFinite(yMax - yMin)) {
            throw new IllegalArgumentException("the area's sides " + (xMax - xMin) + " x " + (yMax - yMin)
                    + " m must be finite numbers");
        }
    }

    /** True when {@code (x, y)} lies in the closed area. */
    public boolean contains(double x, double y) {
        return x >= xMin && x <= xMax && y >= yMin && y <= yMax;
    }

    public double width() {
        return xMax - xMin;
    }

    public double height() {
        return yMax - yMin;
    }

    /** The area for a message: {@code x [0, 10] y [0, 10]}. */
    public String describe() {
        return "x [" + num(xMin) + ", " + num(xMax) + "] y [" + num(yMin) + ", " + num(yMax) + "]";
    }

    /** A number for a message: whole numbers without ".0", others as Java prints them. */
    static String num(double v) {
        return v == Math.rint(v) && Math.abs(v) < 1e15 ? Long.toString((long) v) : Double.toString(v);
    }
}
