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
}
