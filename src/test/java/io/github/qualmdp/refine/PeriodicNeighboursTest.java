package io.github.qualmdp.refine;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.data.VariableRange;
import io.github.qualmdp.qtree.Box;

import org.junit.jupiter.api.Test;

/** The refinement's neighbourhood (the gradient criterion's face-sharing boxes) wraps round a period. */
class PeriodicNeighboursTest {
    static Box box(double lo0, double hi0, double lo1, double hi1) {
        return new Box(new double[] {lo0, lo1}, new double[] {hi0, hi1});
    }

    @Test
    void boxesAtTheTwoEndsOfAPeriodShareAFace() {
        double pi = Math.PI;
        Box first = box(-pi, -pi + 0.3, 0, 1);
        Box last = box(pi - 0.3, pi, 0.5, 2);
        Box middle = box(0, 0.3, 0, 1);
        VariableRange[] angle = {new VariableRange(-pi, pi, true), null};
        VariableRange[] bounds = {new VariableRange(-pi, pi, false), null};
        assertTrue(Gradient.adjacent(first, last, angle));
        assertTrue(Gradient.adjacent(last, first, angle));
        assertFalse(Gradient.adjacent(first, last, bounds), "bounds do not wrap");
        assertFalse(Gradient.adjacent(first, last), "nor does an undeclared variable");
        assertFalse(Gradient.adjacent(first, middle, angle));
        // the second variable is not periodic: its ends never meet
        Box bottom = box(0, 0.3, 0, 0.1);
        Box top = box(0, 0.3, 1.9, 2);
        assertFalse(Gradient.adjacent(bottom, top, new VariableRange[] {null, null}));
        assertFalse(Gradient.adjacent(first, box(pi - 0.3, pi, 3, 4), angle), "touching ends but no overlap elsewhere");
    }
}
