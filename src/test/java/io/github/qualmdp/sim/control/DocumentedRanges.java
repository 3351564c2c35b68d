package io.github.qualmdp.sim.control;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Map;

/** The parameter ranges the families' Javadoc documents, written out again independently. */
final class DocumentedRanges {
    private DocumentedRanges() {
    }

    private static double[] r(double lo, double hi) {
        return new double[] {lo, hi};
    }

    static Map<String, double[]> of(String family) {
        return switch (family) {
            case "pendulum" -> Map.of("mass", r(0.5, 1.5), "length", r(0.8, 1.2), "gravity", r(9, 10.5),
                    "friction", r(0, 0.05), "dt", r(0.03, 0.07),
                    "torque", r(0.3 * 0.5 * 9 * 0.8, 0.7 * 1.5 * 10.5 * 1.2),
                    "w_theta_dot", r(0.05, 0.2), "w_torque", r(0.0005, 0.002), "noise", r(0.01, 0.05));
            case "mountain-car" -> Map.of("force", r(0.0008, 0.0012), "gravity", r(0.0022, 0.0028),
                    "max_speed", r(0.063, 0.091), "goal", r(0.45, 0.55), "noise", r(0.0001, 0.0004));
            case "double-integrator" -> Map.ofEntries(Map.entry("half_length", r(1, 2)), Map.entry("mass", r(0.5, 2)),
                    Map.entry("push_left", r(0.5, 1.5)), Map.entry("push_right", r(0.5, 1.5)),
                    Map.entry("friction", r(0.2, 0.6)), Map.entry("dt", r(0.05, 0.1)), Map.entry("target", r(-1, 1)),
                    Map.entry("w_velocity", r(0.1, 1)), Map.entry("w_force", r(0, 0.05)),
                    Map.entry("noise", r(0.005, 0.02)), Map.entry("max_speed", r(1.25 * 0.5 / 0.6, 1.25 * 4.9)));
            case "cart-pole" -> Map.of("cart_mass", r(0.8, 1.2), "pole_mass", r(0.05, 0.2), "half_length", r(0.4, 0.6),
                    "force", r(8, 12), "cart_friction", r(0, 0.1), "pole_friction", r(0, 0.002), "dt", r(0.02, 0.04),
                    "noise_cart", r(0.002, 0.01), "noise_pole", r(0.005, 0.02));
            default -> throw new IllegalArgumentException(family);
        };
    }

    /** The parameters drawn relative to others, and the derived ones. */
    static void checkDerived(ControlSystem s) {
        Map<String, Double> p = s.parameters();
        if (s instanceof Pendulum) {
            double ratio = p.get("torque") / (p.get("mass") * p.get("gravity") * p.get("length"));
            assertTrue(ratio >= 0.3 && ratio < 0.7, s.name() + " torque / m g l = " + ratio);
        } else if (s instanceof DoubleIntegrator) {
            double half = p.get("half_length");
            assertTrue(Math.abs(p.get("target")) <= half / 2, s.name() + " target");
            double fMax = Math.max(p.get("push_left"), p.get("push_right"));
            double terminalSpeed = fMax / p.get("friction");
            double acrossTrack = Math.sqrt(4 * half * fMax / p.get("mass"));
            assertEquals(1.25 * Math.min(terminalSpeed, acrossTrack), p.get("max_speed"), 1e-12);
        }
    }
}
