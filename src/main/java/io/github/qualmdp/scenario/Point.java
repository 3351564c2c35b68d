package io.github.qualmdp.scenario;

/** A position {@code (x, y)} in metres (finite coordinates). */
public record Point(double x, double y) {
    public Point {
        Checks.finite("x", x);
        Checks.finite("y", y);
    }
}
