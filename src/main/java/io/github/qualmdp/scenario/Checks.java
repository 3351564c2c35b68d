package io.github.qualmdp.scenario;

/** Argument checks shared by the scenario records; messages start with the parameter name. */
final class Checks {
    private Checks() {
    }

    static void finite(String name, double v) {
        if (!Double.isFinite(v)) {
            throw new IllegalArgumentException(name + " = " + v + " must be a finite number");
        }
    }

    /** Finite bounds with {@code xMin < xMax} and {@code yMin < yMax}: a box of positive area. */
    static void box(double xMin, double xMax, double yMin, double yMax) {
        finite("xMin", xMin);
        finite("xMax", xMax);
        finite("yMin", yMin);
        finite("yMax", yMax);
        if (!(xMin < xMax)) {
            throw new IllegalArgumentException("xMin = " + xMin + " must be < xMax = " + xMax);
        }
        if (!(yMin < yMax)) {
            throw new IllegalArgumentException("yMin = " + yMin + " must be < yMax = " + yMax);
        }
    }
}
