package io.github.qualmdp.scenario;

/**
 * A closed planar shape of a scenario: a region's extent or an obstacle. Both tests are exact
 * on closed sets, so a point on the boundary is inside and a segment that touches the boundary
 * crosses the shape (a thin wall blocks any move whose path meets it).
 */
public sealed interface Shape permits Rect, Circle {
    /** True when {@code (x, y)} lies in the closed shape. */
    boolean contains(double x, double y);

    /** True when the closed segment from {@code (x0, y0)} to {@code (x1, y1)} meets the closed shape. */
    boolean segmentCrosses(double x0, double y0, double x1, double y1);

    /** True when the shape lies entirely inside the closed area. */
    boolean within(Area area);

    /** Smallest x of the shape. */
    double minX();

    /** Largest x of the shape. */
    double maxX();

    /** Smallest y of the shape. */
    double minY();

    /** Largest y of the shape. */
    double maxY();

    /** The shape for a message: {@code rect x [1, 2] y [3, 4]}, {@code circle (5, 4) r 1.2}. */
    String describe();
}
