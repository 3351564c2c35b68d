package io.github.qualmdp.mdp;

import io.github.qualmdp.bn.Cpt;
import io.github.qualmdp.bn.Dbn;
import io.github.qualmdp.data.DiscreteVariable;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;

/**
 * The 4×3 grid world of Russell & Norvig (AIMA, ch. 17): R = −0.04, intended move 0.8, each
 * perpendicular 0.1, walls keep the agent in place, terminals (4,3) = +1 and (4,2) = −1, wall at
 * (2,2). Published utilities are for γ = 1; here γ = 0.999999 and terminals lead to a zero-reward
 * absorbing state (which takes the place of the wall cell), so U(terminal) = its reward.
 */
class AimaGridTest {
    static final List<String> ACTIONS = List.of("up", "down", "left", "right");
    static final int[][] MOVE = {{0, 1}, {0, -1}, {-1, 0}, {1, 0}};
    static final int[][] PERP = {{2, 3}, {2, 3}, {0, 1}, {0, 1}};
    static final double GAMMA = 0.999999;

    /** Flat index of cell (x, y), 1-based: x outer, y fastest, as the factored layout. */
    static int index(int x, int y) {
        return (x - 1) * 3 + (y - 1);
    }

    static final int ABSORB = index(2, 2);

    static boolean terminal(int x, int y) {
        return x == 4 && (y == 2 || y == 3);
    }

    static int moved(int x, int y, int dir) {
        int nx = x + MOVE[dir][0];
        int ny = y + MOVE[dir][1];
        if (nx < 1 || nx > 4 || ny < 1 || ny > 3 || (nx == 2 && ny == 2)) {
            return index(x, y);
        }
        return index(nx, ny);
    }

    /** P[state][action][successor]. */
    static double[][][] joint() {
        double[][][] p = new double[12][4][12];
        for (int x = 1; x <= 4; x++) {
            for (int y = 1; y <= 3; y++) {
                int s = index(x, y);
                for (int a = 0; a < 4; a++) {
                    if (s == ABSORB || terminal(x, y)) {
                        p[s][a][ABSORB] = 1;
                        continue;
                    }
                    p[s][a][moved(x, y, a)] += 0.8;
                    p[s][a][moved(x, y, PERP[a][0])] += 0.1;
                    p[s][a][moved(x, y, PERP[a][1])] += 0.1;
                }
            }
        }
        return p;
    }

    static double[] rewards() {
        double[] r = new double[12];
        for (int x = 1; x <= 4; x++) {
            for (int y = 1; y <= 3; y++) {
                r[index(x, y)] = -0.04;
            }
        }
        r[index(4, 3)] = 1;
        r[index(4, 2)] = -1;
        r[ABSORB] = 0;
        return r;
    }

    static FlatMdp flat() {
        double[][][] p = joint();
        FlatMdp.Builder b = FlatMdp.builder(12, ACTIONS).rewards(rewards());
        for (int s = 0; s < 12; s++) {
            for (int a = 0; a < 4; a++) {
                int[] succ = new int[12];
                double[] pr = new double[12];
                for (int t = 0; t < 12; t++) {
                    succ[t] = t;
                    pr[t] = p[s][a][t];
                }
                b.addRow(s, a, succ, pr);
            }
        }
        return b.build();
    }

    /** The same world as factors x (4) and y (3): P(x'|x,y) and P(y'|x,y,x') (chain rule). */
    static FactoredMdp factored() {
        double[][][] p = joint();
        DiscreteVariable x = new DiscreteVariable("x", List.of("1", "2", "3", "4"));
        DiscreteVariable y = new DiscreteVariable("y", List.of("1", "2", "3"));
        List<DiscreteVariable> nodes = List.of(x.renamed("x_t"), y.renamed("y_t"), x.renamed("x_t1"),
                y.renamed("y_t1"));
        List<Dbn> dbns = new ArrayList<>();
        for (int a = 0; a < 4; a++) {
            double[] tx = new double[12 * 4];
            double[] ty = new double[12 * 4 * 3];
            for (int s = 0; s < 12; s++) {
                for (int t = 0; t < 12; t++) {
                    tx[s * 4 + t / 3] += p[s][a][t];
                }
                for (int nx = 0; nx < 4; nx++) {
                    double mx = tx[s * 4 + nx];
                    for (int ny = 0; ny < 3; ny++) {
                        ty[(s * 4 + nx) * 3 + ny] = mx > 0 ? p[s][a][nx * 3 + ny] / mx : (ny == 0 ? 1 : 0);
                    }
                }
            }
            Cpt cx = new Cpt(2, new int[] {0, 1}, new int[] {4, 3}, 4, tx);
            Cpt cy = new Cpt(3, new int[] {0, 1, 2}, new int[] {4, 3, 4}, 3, ty);
            dbns.add(new Dbn(ACTIONS.get(a), nodes, 2, List.of(cx, cy)));
        }
        return new FactoredMdp(List.of(x, y), dbns, rewards());
    }

    static final double[][] PUBLISHED = {
        {1, 1, 0.705}, {1, 2, 0.762}, {1, 3, 0.812}, {2, 1, 0.655}, {2, 3, 0.868}, {3, 1, 0.611},
        {3, 2, 0.660}, {3, 3, 0.918}, {4, 1, 0.388}, {4, 2, -1}, {4, 3, 1}};

    static void assertPublished(Solution sol) {
        for (double[] u : PUBLISHED) {
            int s = index((int) u[0], (int) u[1]);
            assertEquals(u[2], sol.value(s), 1e-3, "U(" + (int) u[0] + "," + (int) u[1] + ")");
        }
    }

    static ValueIterationOptions options(Sweep sweep) {
        return new ValueIterationOptions(GAMMA, 1e-6, 10_000_000, sweep, 1);
    }

    @Test
    void flatJacobiMatchesPublishedUtilities() {
        assertPublished(ValueIteration.solve(flat(), options(Sweep.JACOBI)));
    }

    @Test
    void flatGaussSeidelMatchesPublishedUtilities() {
        assertPublished(ValueIteration.solve(flat(), options(Sweep.GAUSS_SEIDEL)));
    }

    @Test
    void policyIterationMatchesPublishedUtilities() {
        assertPublished(PolicyIteration.solve(flat(), options(Sweep.JACOBI)));
    }

    @Test
    void factoredMatchesPublishedUtilities() {
        assertPublished(FactoredValueIteration.solve(factored(), options(Sweep.JACOBI)));
        assertPublished(ValueIteration.solve(FlatMdp.fromFactored(factored()), options(Sweep.JACOBI)));
    }

    @Test
    void publishedPolicy() {
        // AIMA Fig. 17.2: up along the left column and (1,3) right..., (3,1) left, (4,1) left, (3,2) up
        Policy p = ValueIteration.solve(flat(), options(Sweep.JACOBI)).toPolicy(ACTIONS);
        assertEquals("up", p.actionName(index(1, 1)));
        assertEquals("up", p.actionName(index(1, 2)));
        assertEquals("right", p.actionName(index(1, 3)));
        assertEquals("left", p.actionName(index(2, 1)));
        assertEquals("right", p.actionName(index(2, 3)));
        assertEquals("left", p.actionName(index(3, 1)));
        assertEquals("up", p.actionName(index(3, 2)));
        assertEquals("right", p.actionName(index(3, 3)));
        assertEquals("left", p.actionName(index(4, 1)));
    }
}
