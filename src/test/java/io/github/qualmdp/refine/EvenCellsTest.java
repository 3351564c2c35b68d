package io.github.qualmdp.refine;

import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.QTree;
import org.junit.jupiter.api.Test;

import java.util.List;
import java.util.SplittableRandom;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The reference grid of a log without a robot's motion: as many cells on every variable, within the budget. */
class EvenCellsTest {
    private static long leaves(Box d, double[] cells) {
        return QTree.uniformGrid(List.of("a", "b", "c").subList(0, d.dimensions()), d.lo(), d.hi(), cells).size();
    }

    @Test
    void aPendulumGets20CellsOnTheAngleAndOnTheSpeed() {
        Box d = Box.domain(new double[] {-Math.PI, -8}, new double[] {Math.PI, 8});
        double[] c = Refiner.evenCells(d, 400);
        assertEquals(2 * Math.PI / 20, c[0], 1e-12);
        assertEquals(16.0 / 20, c[1], 1e-12);
        assertEquals(400, leaves(d, c));
        // a square cell of the same count would give the angle 12 cells: the case this exists for
        double square = Learner.finestCell(d, 400);
        assertTrue(Learner.gridCells(-Math.PI, Math.PI, square) < 15);
    }

    @Test
    void neverMoreCellsThanAskedAndSidesWithinOneOfEachOther() {
        SplittableRandom rng = new SplittableRandom(7);
        for (int i = 0; i < 200; i++) {
            int dims = 1 + rng.nextInt(3);
            double[] lo = new double[dims];
            double[] hi = new double[dims];
            for (int v = 0; v < dims; v++) {
                lo[v] = rng.nextDouble(-5, 5) * Math.pow(10, rng.nextInt(-3, 3));
                hi[v] = lo[v] + rng.nextDouble(1e-3, 10) * Math.pow(10, rng.nextInt(-3, 3));
            }
            Box d = Box.domain(lo, hi);
            long max = 1 + rng.nextInt(5000);
            double[] c = Refiner.evenCells(d, max);
            long n = 1;
            long fewest = Long.MAX_VALUE;
            long most = 0;
            for (int v = 0; v < dims; v++) {
                long k = Learner.gridCells(lo[v], hi[v], c[v]);
                n *= k;
                fewest = Math.min(fewest, k);
                most = Math.max(most, k);
            }
            assertTrue(n <= max || most == 2 && fewest <= 2, "domain " + d + " max " + max + " gave " + n);
            assertTrue(most - fewest <= 1, "sides " + fewest + ".." + most + " over " + d);
            assertEquals(n, leaves(d, c));
        }
    }

    @Test
    void aVariableOfNoRangeTakesOneCellAndTheOthersTheBudget() {
        Box d = Box.domain(new double[] {0, 3}, new double[] {10, 3});
        double[] c = Refiner.evenCells(d, 50);
        assertEquals(50, Learner.gridCells(0, 10, c[0]));
        assertEquals(1, Learner.gridCells(3, 3, c[1]));
    }
}
