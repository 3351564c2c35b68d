package io.github.qualmdp.mdp;

import org.apache.commons.math3.linear.Array2DRowRealMatrix;
import org.apache.commons.math3.linear.ArrayRealVector;
import org.apache.commons.math3.linear.LUDecomposition;
import org.junit.jupiter.api.Test;

import java.util.SplittableRandom;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Seeded comparisons over random small factored MDPs: factored VI, flat VI (Jacobi and
 * Gauss–Seidel, 1 and 2 threads) and policy iteration agree; on tiny MDPs, brute force over every
 * deterministic policy (each evaluated by a direct linear solve) gives the same optimal values.
 */
class SolverAgreementTest {
    static final double TOL = 1e-6;

    static ValueIterationOptions opts(double gamma, Sweep sweep, int threads) {
        return new ValueIterationOptions(gamma, 1e-8, 1_000_000, sweep, threads);
    }

    /** Q(s, a) from values v, computed from the factored model's own successor lists. */
    static double q(FactoredMdp m, double[] v, double gamma, int s, int a) {
        FactoredMdp.Successors d = m.successors(s, a);
        double sum = 0;
        for (int k = 0; k < d.size(); k++) {
            sum += d.probabilities()[k] * v[d.states()[k]];
        }
        return m.reward(s) + gamma * sum;
    }

    /** Each chosen action's Q* is within TOL of the best Q* (same policy up to ties). */
    static void assertGreedy(FactoredMdp m, double[] vStar, double gamma, int[] policy, String who) {
        int actions = m.actions().size();
        for (int s = 0; s < m.stateCount(); s++) {
            if (!m.isIncluded(s)) {
                assertEquals(Policy.NONE, policy[s], who + " policy of excluded state " + s);
                continue;
            }
            double best = Double.NEGATIVE_INFINITY;
            for (int a = 0; a < actions; a++) {
                best = Math.max(best, q(m, vStar, gamma, s, a));
            }
            assertTrue(q(m, vStar, gamma, s, policy[s]) >= best - TOL, who + ": state " + s + " action " + policy[s]);
        }
    }

    static void compareAll(FactoredMdp m, double gamma, String label) {
        FlatMdp flat = FlatMdp.fromFactored(m);
        Solution pi = PolicyIteration.solve(flat, opts(gamma, Sweep.JACOBI, 1));
        double[] ref = pi.values();
        Solution fj = FactoredValueIteration.solve(m, opts(gamma, Sweep.JACOBI, 1));
        Solution fg = FactoredValueIteration.solve(m, opts(gamma, Sweep.GAUSS_SEIDEL, 1));
        Solution j1 = ValueIteration.solve(flat, opts(gamma, Sweep.JACOBI, 1), null, 1);
        Solution j2 = ValueIteration.solve(flat, opts(gamma, Sweep.JACOBI, 2), null, 1);
        Solution gs = ValueIteration.solve(flat, opts(gamma, Sweep.GAUSS_SEIDEL, 2), null, 1);
        Solution[] all = {pi, fj, fg, j1, j2, gs};
        String[] names = {"policy iteration", "factored Jacobi", "factored Gauss-Seidel", "flat Jacobi 1 thread",
            "flat Jacobi 2 threads", "flat Gauss-Seidel"};
        for (int i = 0; i < all.length; i++) {
            assertArrayEquals(ref, all[i].values(), TOL, label + " " + names[i]);
            assertGreedy(m, ref, gamma, all[i].policy(), label + " " + names[i]);
        }
        assertTrue(j1.converged(opts(gamma, Sweep.JACOBI, 1)), label);
        // Jacobi computes each state the same way whatever the thread count
        assertArrayEquals(j1.values(), j2.values(), 0.0, label);
        assertArrayEquals(j1.policy(), j2.policy(), label);
    }

    @Test
    void theSolverInterfaceGivesEachSolversOwnSolutionAndTheyAgree() {
        SplittableRandom root = new SplittableRandom(20261225);
        for (int i = 0; i < 20; i++) {
            SplittableRandom rnd = root.split();
            FactoredMdp m = RandomMdps.mdp(rnd);
            ValueIterationOptions o = opts(0.5 + 0.45 * rnd.nextDouble(), Sweep.JACOBI, 1);
            FlatMdp flat = FlatMdp.fromFactored(m);
            Solution[] direct = {ValueIteration.solve(flat, o), FactoredValueIteration.solve(m, o),
                PolicyIteration.solve(flat, o)};
            for (int k = 0; k < Solver.ALL.size(); k++) {
                Solver solver = Solver.ALL.get(k);
                Solution s = solver.solve(m, o);
                String label = "case " + i + " " + solver.name();
                assertArrayEquals(direct[k].values(), s.values(), 0.0, label);
                assertArrayEquals(direct[k].policy(), s.policy(), label);
                assertArrayEquals(direct[2].values(), s.values(), TOL, label + " against policy iteration");
            }
        }
    }

    @Test
    void solversAgreeOnRandomFactoredMdps() {
        SplittableRandom root = new SplittableRandom(20240501);
        for (int i = 0; i < 60; i++) {
            SplittableRandom rnd = root.split();
            FactoredMdp m = RandomMdps.mdp(rnd);
            double gamma = 0.5 + 0.45 * rnd.nextDouble();
            compareAll(m, gamma, "case " + i + " (" + m.stateCount() + " states)");
        }
    }

    @Test
    void solversAgreeOnRestrictedRandomMdpsAndMatchTheUnrestrictedValues() {
        SplittableRandom root = new SplittableRandom(77);
        for (int i = 0; i < 30; i++) {
            SplittableRandom rnd = root.split();
            FactoredMdp full = RandomMdps.mdp(rnd, new int[] {2 + rnd.nextInt(3), 2 + rnd.nextInt(3), 3}, 3);
            boolean[] observed = new boolean[full.stateCount()];
            observed[rnd.nextInt(observed.length)] = true;
            FactoredMdp m = full.restrictedToReachable(observed);
            compareAll(m, 0.9, "restricted case " + i);
            // the closure is closed: every successor of an included state is included
            for (int s = 0; s < m.stateCount(); s++) {
                if (m.isIncluded(s)) {
                    for (int a = 0; a < 3; a++) {
                        for (int t : m.successors(s, a).states()) {
                            assertTrue(m.isIncluded(t), "successor " + t + " of " + s);
                        }
                    }
                }
            }
            Solution r = FactoredValueIteration.solve(m, opts(0.9, Sweep.JACOBI, 1));
            Solution f = FactoredValueIteration.solve(full, opts(0.9, Sweep.JACOBI, 1));
            for (int s = 0; s < m.stateCount(); s++) {
                assertEquals(m.isIncluded(s) ? f.value(s) : 0.0, r.value(s), 1e-9, "state " + s);
            }
        }
    }

    /** V of policy pi by a direct solve of (I − γP)V = R, from the factored model's successor lists. */
    static double[] evaluate(FactoredMdp m, int[] pi, double gamma) {
        int n = m.stateCount();
        double[][] a = new double[n][n];
        for (int s = 0; s < n; s++) {
            a[s][s] += 1;
            FactoredMdp.Successors d = m.successors(s, pi[s]);
            for (int k = 0; k < d.size(); k++) {
                a[s][d.states()[k]] -= gamma * d.probabilities()[k];
            }
        }
        return new LUDecomposition(new Array2DRowRealMatrix(a)).getSolver()
                .solve(new ArrayRealVector(m.rewards())).toArray();
    }

    @Test
    void bruteForceOverAllPoliciesAgreesOnTinyMdps() {
        SplittableRandom root = new SplittableRandom(4242);
        int[][] shapes = {{2, 2}, {2, 3}, {3, 2}, {2}, {3}, {2, 2}, {5}, {6}};
        for (int i = 0; i < 40; i++) {
            SplittableRandom rnd = root.split();
            int actions = 2 + rnd.nextInt(2);
            FactoredMdp m = RandomMdps.mdp(rnd, shapes[i % shapes.length], actions);
            double gamma = 0.5 + 0.45 * rnd.nextDouble();
            int n = m.stateCount();
            double[] best = new double[n];
            java.util.Arrays.fill(best, Double.NEGATIVE_INFINITY);
            int[] pi = new int[n];
            int total = (int) Math.pow(actions, n);
            for (int code = 0; code < total; code++) {
                int c = code;
                for (int s = 0; s < n; s++) {
                    pi[s] = c % actions;
                    c /= actions;
                }
                double[] v = evaluate(m, pi, gamma);
                for (int s = 0; s < n; s++) {
                    best[s] = Math.max(best[s], v[s]);
                }
            }
            String label = "tiny case " + i;
            assertArrayEquals(best, FactoredValueIteration.solve(m, opts(gamma, Sweep.JACOBI, 1)).values(), TOL, label);
            FlatMdp flat = FlatMdp.fromFactored(m);
            assertArrayEquals(best, ValueIteration.solve(flat, opts(gamma, Sweep.GAUSS_SEIDEL, 1)).values(), TOL, label);
            assertArrayEquals(best, PolicyIteration.solve(flat, opts(gamma, Sweep.JACOBI, 1)).values(), TOL, label);
        }
    }

    @Test
    void iterativePolicyEvaluationAgreesWithTheDirectSolve() {
        SplittableRandom rnd = new SplittableRandom(9);
        FactoredMdp m = RandomMdps.mdp(rnd, new int[] {4, 4, 3}, 3);
        FlatMdp flat = FlatMdp.fromFactored(m);
        int[] pi = new int[flat.stateCount()];
        for (int s = 0; s < pi.length; s++) {
            pi[s] = rnd.nextInt(3);
        }
        double[] direct = PolicyIteration.evaluate(flat, pi, 0.95, new double[pi.length], 100_000);
        double[] iter = PolicyIteration.evaluateIteratively(flat, pi, 0.95, new double[pi.length], 100_000);
        assertArrayEquals(direct, iter, 1e-9);
    }
}
