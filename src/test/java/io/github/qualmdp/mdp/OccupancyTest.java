package io.github.qualmdp.mdp;

import org.apache.commons.math3.linear.Array2DRowRealMatrix;
import org.apache.commons.math3.linear.ArrayRealVector;
import org.apache.commons.math3.linear.LUDecomposition;
import org.apache.commons.math3.linear.RealMatrix;
import org.junit.jupiter.api.Test;

import java.util.List;
import java.util.SplittableRandom;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

class OccupancyTest {
    private static final List<String> ACTIONS = List.of("stay", "go");

    /** 0 -go-> 1 -go-> 2, 2 absorbing; "stay" keeps every state. */
    private static FlatMdp chain() {
        FlatMdp.Builder b = FlatMdp.builder(3, ACTIONS);
        for (int s = 0; s < 3; s++) {
            b.addRow(s, 0, new int[] {s}, new double[] {1});
            b.addRow(s, 1, new int[] {Math.min(2, s + 1)}, new double[] {1});
        }
        return b.build();
    }

    @Test
    void aDeterministicChainMatchesItsClosedForm() {
        double g = 0.9;
        double[] d = Occupancy.discounted(chain(), new int[] {1, 1, 1}, new double[] {1, 0, 0}, g, 1e-12);
        // visits: state 0 at t = 0, state 1 at t = 1, state 2 from t = 2 on
        assertArrayEquals(new double[] {1, g, g * g / (1 - g)}, d, 1e-9);
        assertEquals(1 / (1 - g), d[0] + d[1] + d[2], 1e-9);
    }

    @Test
    void aStateWithoutAnActionEndsTheWalk() {
        double g = 0.5;
        double[] d = Occupancy.discounted(chain(), new int[] {1, Policy.NONE, 1}, new double[] {2, 0, 1}, g, 1e-12);
        assertArrayEquals(new double[] {2, 2 * g, 1 / (1 - g)}, d, 1e-9);
    }

    @Test
    void randomMdpsMatchTheLinearSolve() {
        SplittableRandom rnd = new SplittableRandom(7);
        for (int trial = 0; trial < 20; trial++) {
            int n = 2 + rnd.nextInt(12);
            double g = trial % 2 == 0 ? 0.9 : 0.99 * rnd.nextDouble();
            FlatMdp.Builder b = FlatMdp.builder(n, ACTIONS);
            double[][] p = new double[n][n];
            int[] policy = new int[n];
            double[] mu = new double[n];
            for (int s = 0; s < n; s++) {
                policy[s] = rnd.nextInt(2);
                mu[s] = rnd.nextDouble() < 0.3 ? 0 : rnd.nextDouble();
                for (int a = 0; a < 2; a++) {
                    int k = 1 + rnd.nextInt(3);
                    int[] succ = new int[k];
                    double[] pr = new double[k];
                    double sum = 0;
                    for (int i = 0; i < k; i++) {
                        succ[i] = rnd.nextInt(n);
                        pr[i] = 0.1 + rnd.nextDouble();
                        sum += pr[i];
                    }
                    for (int i = 0; i < k; i++) {
                        pr[i] /= sum;
                        if (a == policy[s]) {
                            p[s][succ[i]] += pr[i];
                        }
                    }
                    b.addRow(s, a, succ, pr);
                }
            }
            // d solves d = mu + g P^T d, i.e. (I - g P^T) d = mu
            RealMatrix m = new Array2DRowRealMatrix(n, n);
            for (int i = 0; i < n; i++) {
                for (int j = 0; j < n; j++) {
                    m.setEntry(i, j, (i == j ? 1 : 0) - g * p[j][i]);
                }
            }
            double[] want = new LUDecomposition(m).getSolver().solve(new ArrayRealVector(mu)).toArray();
            double[] got = Occupancy.discounted(b.build(), policy, mu, g, 1e-13);
            assertArrayEquals(want, got, 1e-8, "trial " + trial);
        }
    }

    @Test
    void badArgumentsAreRefused() {
        FlatMdp c = chain();
        assertThrows(IllegalArgumentException.class,
                () -> Occupancy.discounted(c, new int[] {1, 1}, new double[] {1, 0, 0}, 0.9, 1e-9));
        assertThrows(IllegalArgumentException.class,
                () -> Occupancy.discounted(c, new int[] {1, 1, 1}, new double[] {1, 0, 0}, 1, 1e-9));
        assertThrows(IllegalArgumentException.class,
                () -> Occupancy.discounted(c, new int[] {1, 1, 1}, new double[] {-1, 0, 0}, 0.9, 1e-9));
        assertThrows(IllegalArgumentException.class,
                () -> Occupancy.discounted(c, new int[] {1, 1, 1}, new double[] {1, 0, 0}, 0.9, 0));
    }
}
