package io.github.qualmdp.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;

import org.junit.jupiter.api.Test;

/**
 * Shape tests against independent references: separating-axis theorem for segment vs box, the
 * quadratic's roots for segment vs disc.
 */
class ShapeTest {
    /** Segment meets closed box iff no separating axis among x, y and the segment's normal. */
    static boolean satRect(Rect b, double x0, double y0, double x1, double y1) {
        if (Math.max(x0, x1) < b.xMin() || Math.min(x0, x1) > b.xMax()
                || Math.max(y0, y1) < b.yMin() || Math.min(y0, y1) > b.yMax()) {
            return false;
        }
        double nx = y1 - y0;
        double ny = x0 - x1;
        double[][] corners = {{b.xMin(), b.yMin()}, {b.xMin(), b.yMax()}, {b.xMax(), b.yMin()}, {b.xMax(), b.yMax()}};
        boolean pos = false;
        boolean neg = false;
        for (double[] c : corners) {
            double s = nx * (c[0] - x0) + ny * (c[1] - y0);
            if (s >= 0) {
                pos = true;
            }
            if (s <= 0) {
                neg = true;
            }
        }
        return pos && neg;
    }

    /** Segment meets closed disc iff an end point is inside or |p0 + t d - c| = r has a root t in [0, 1]. */
    static boolean quadCircle(Circle c, double x0, double y0, double x1, double y1) {
        if (c.contains(x0, y0) || c.contains(x1, y1)) {
            return true;
        }
        double dx = x1 - x0;
        double dy = y1 - y0;
        double fx = x0 - c.cx();
        double fy = y0 - c.cy();
        double a = dx * dx + dy * dy;
        double bq = 2 * (fx * dx + fy * dy);
        double cq = fx * fx + fy * fy - c.r() * c.r();
        double disc = bq * bq - 4 * a * cq;
        if (a == 0 || disc < 0) {
            return false;
        }
        double sq = Math.sqrt(disc);
        double t1 = (-bq - sq) / (2 * a);
        double t2 = (-bq + sq) / (2 * a);
        return (t1 >= 0 && t1 <= 1) || (t2 >= 0 && t2 <= 1);
    }

    @Property(tries = 3000)
    void rectSegmentMatchesSeparatingAxes(@ForAll @DoubleRange(min = 0, max = 10) double x0,
                                          @ForAll @DoubleRange(min = 0, max = 10) double y0,
                                          @ForAll @DoubleRange(min = -1, max = 1) double dx,
                                          @ForAll @DoubleRange(min = -1, max = 1) double dy) {
        Rect wall = new Rect(4.1, 4.15, 2, 8);
        Rect box = new Rect(3, 6.3, 4.7, 5.9);
        assertEquals(satRect(wall, x0, y0, x0 + dx, y0 + dy), wall.segmentCrosses(x0, y0, x0 + dx, y0 + dy));
        assertEquals(satRect(box, x0, y0, x0 + dx, y0 + dy), box.segmentCrosses(x0, y0, x0 + dx, y0 + dy));
    }

    @Property(tries = 3000)
    void circleSegmentMatchesQuadratic(@ForAll @DoubleRange(min = 3, max = 7) double x0,
                                       @ForAll @DoubleRange(min = 3, max = 7) double y0,
                                       @ForAll @DoubleRange(min = -2, max = 2) double dx,
                                       @ForAll @DoubleRange(min = -2, max = 2) double dy) {
        Circle c = new Circle(5, 5, 0.8);
        assertEquals(quadCircle(c, x0, y0, x0 + dx, y0 + dy), c.segmentCrosses(x0, y0, x0 + dx, y0 + dy));
    }

    @Test
    void closedBoundsCount() {
        Rect r = new Rect(1, 2, 3, 4);
        assertTrue(r.contains(1, 3));
        assertTrue(r.contains(2, 4));
        assertFalse(r.contains(Math.nextDown(1.0), 3.5));
        assertFalse(r.contains(1.5, Math.nextUp(4.0)));
        Circle c = new Circle(0, 0, 1);
        assertTrue(c.contains(1, 0));
        assertFalse(c.contains(Math.nextUp(1.0), 0));
        // a segment that ends exactly on the box's face touches it
        assertTrue(r.segmentCrosses(0, 3.5, 1, 3.5));
        assertFalse(r.segmentCrosses(0, 3.5, Math.nextDown(1.0), 3.5));
        // a vertical or horizontal segment through a thin wall
        Rect wall = new Rect(4.1, 4.15, 0, 10);
        assertTrue(wall.segmentCrosses(3.9, 5, 4.4, 5));
        assertFalse(wall.segmentCrosses(3.5, 5, 4.0, 5));
        assertTrue(wall.segmentCrosses(4.12, -1, 4.12, 11));
        // a degenerate segment is a point
        assertTrue(r.segmentCrosses(1.5, 3.5, 1.5, 3.5));
        assertFalse(c.segmentCrosses(2, 2, 2, 2));
    }

    @Test
    void recordsRejectBadArguments() {
        assertThrows(IllegalArgumentException.class, () -> new Rect(2, 2, 0, 1));
        assertThrows(IllegalArgumentException.class, () -> new Rect(0, 1, 3, 2));
        assertThrows(IllegalArgumentException.class, () -> new Rect(0, Double.NaN, 0, 1));
        assertThrows(IllegalArgumentException.class, () -> new Circle(0, 0, 0));
        assertThrows(IllegalArgumentException.class, () -> new Noise(-0.1, 0));
        assertThrows(IllegalArgumentException.class, () -> new Noise(0.1, -1));
        assertThrows(IllegalArgumentException.class, () -> new Exploration(0, 1, 1));
        assertThrows(IllegalArgumentException.class, () -> new Exploration(1, 0, 1));
    }

    @Test
    void withinTheArea() {
        Area a = new Area(0, 10, 0, 10);
        assertTrue(new Rect(0, 10, 0, 10).within(a));
        assertFalse(new Rect(0, 10.01, 0, 10).within(a));
        assertTrue(new Circle(1, 1, 1).within(a));
        assertFalse(new Circle(1, 1, 1.01).within(a));
    }
}
