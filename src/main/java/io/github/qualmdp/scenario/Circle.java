package io.github.qualmdp.scenario;

/** A closed disc: the points at distance {@code <= r} from {@code (cx, cy)}; requires {@code r > 0}. */
public record Circle(double cx, double cy, double r) implements Shape {
    public Circle {
        Checks.finite("cx", cx);
        Checks.finite("cy", cy);
        Checks.finite("r", r);
        if (!(r > 0)) {
            throw new IllegalArgumentException("r = " + r + " must be > 0");
        }
    }

    @Override
    public boolean contains(double x, double y) {
        double dx = x - cx;
        double dy = y - cy;
        return dx * dx + dy * dy <= r * r;
    }

    /** The distance from the centre to the closest point of the segment is at most {@code r}. */
    @Override
    public boolean segmentCrosses(double x0, double y0, double x1, double y1) {
        double dx = x1 - x0;
        double dy = y1 - y0;
        double len2 = dx * dx + dy * dy;
        double t = len2 == 0 ? 0 : ((cx - x0) * dx + (cy - y0) * dy) / len2;
        t = Math.max(0, Math.min(1, t));
        return contains(x0 + t * dx, y0 + t * dy) || contains(x0, y0) || contains(x1, y1);
    }

    @Override
    public boolean within(Area a) {
        return cx - r >= a.xMin() && cx + r <= a.xMax() && cy - r >= a.yMin() && cy + r <= a.yMax();
    }

    @Override
    public double minX() {
        return cx - r;
    }

    @Override
    public double maxX() {
        return cx + r;
    }

    @Override
    public double minY() {
        return cy - r;
    }

    @Override
    public double maxY() {
        return cy + r;
    }

    @Override
    public String describe() {
        return "circle (" + Area.num(cx) + ", " + Area.num(cy) + ") r " + Area.num(r);
    }
}
