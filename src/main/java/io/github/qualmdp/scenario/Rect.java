package io.github.qualmdp.scenario;

/**
 * A closed axis-aligned box {@code [xMin, xMax] x [yMin, yMax]}; requires finite bounds with
 * {@code xMin < xMax} and {@code yMin < yMax}.
 */
public record Rect(double xMin, double xMax, double yMin, double yMax) implements Shape {
    public Rect {
        Checks.box(xMin, xMax, yMin, yMax);
    }

    @Override
    public boolean contains(double x, double y) {
        return x >= xMin && x <= xMax && y >= yMin && y <= yMax;
    }

    /** Liang-Barsky clipping of the segment against the closed box. */
    @Override
    public boolean segmentCrosses(double x0, double y0, double x1, double y1) {
        double dx = x1 - x0;
        double dy = y1 - y0;
        double tIn = 0;
        double tOut = 1;
        if (dx == 0) {
            if (x0 < xMin || x0 > xMax) {
                return false;
            }
        } else {
            double ta = (xMin - x0) / dx;
            double tb = (xMax - x0) / dx;
            tIn = Math.max(tIn, Math.min(ta, tb));
            tOut = Math.min(tOut, Math.max(ta, tb));
        }
        if (dy == 0) {
            if (y0 < yMin || y0 > yMax) {
                return false;
            }
        } else {
            double ta = (yMin - y0) / dy;
            double tb = (yMax - y0) / dy;
            tIn = Math.max(tIn, Math.min(ta, tb));
            tOut = Math.min(tOut, Math.max(ta, tb));
        }
        return tIn <= tOut || contains(x0, y0) || contains(x1, y1);
    }

    @Override
    public boolean within(Area a) {
        return xMin >= a.xMin() && xMax <= a.xMax() && yMin >= a.yMin() && yMax <= a.yMax();
    }

    @Override
    public double minX() {
        return xMin;
    }

    @Override
    public double maxX() {
        return xMax;
    }

    @Override
    public double minY() {
        return yMin;
    }

    @Override
    public double maxY() {
        return yMax;
    }

    @Override
    public String describe() {
        return "rect x [" + Area.num(xMin) + ", " + Area.num(xMax) + "] y [" + Area.num(yMin) + ", " + Area.num(yMax)
                + "]";
    }
}
