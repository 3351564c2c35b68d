package io.github.qualmdp.mdp;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

/**
 * The Jacobi sweep walks a chunk's four quarters side by side; every state must still get exactly the
 * textbook update (row sums in increasing successor order, the first best action), whatever the
 * chunk bounds, so that results do not depend on the walk or the thread count.
 */
class ValueIterationSweepTest {
    /** The textbook update of one state, from the public accessors. */
    static double update(FlatMdp m, double[] v, double gamma, int s) {
        double best = Double.NEGATIVE_INFINITY;
        for (int a = 0; a < m.actionCount(); a++) {
            int[] succ = m.successors(s, a);
            double[] p = m.probabilities(s, a);
            double sum = 0;
            for (int k = 0; k < succ.length; k++) {
                sum += p[k] * v[succ[k]];
            }
            if (sum > best) {
                best = sum;
            }
        }
        return m.reward(s) + gamma * best;
    }

    @Test
    void everyChunkGetsTheTextbookUpdateBitForBit() {
        SplittableRandom rnd = new SplittableRandom(5);
        for (int trial = 0; trial < 40; trial++) {
            // 8 to 125 states, rows of one successor to dozens
            int[] card = {2 + rnd.nextInt(4), 2 + rnd.nextInt(4), 2 + rnd.nextInt(4)};
            FlatMdp m = FlatMdp.fromFactored(RandomMdps.mdp(rnd, card, 2 + rnd.nextInt(3)));
            int n = m.stateCount();
            double[] in = new double[n];
            for (int s = 0; s < n; s++) {
                in[s] = rnd.nextDouble() * 20 - 10;
            }
            double[] want = new double[n];
            double res = 0;
            for (int s = 0; s < n; s++) {
                want[s] = update(m, in, 0.9, s);
                res = Math.max(res, Math.abs(want[s] - in[s]));
            }
            // Jacobi over random chunks (every length mod 4, empty ones), or the whole range
            double[] out = new double[n];
            double got = 0;
            int lo = 0;
            boolean whole = trial % 4 == 0;
            while (lo < n) {
                int hi = whole ? n : Math.min(n, lo + rnd.nextInt(0, 24));
                got = Math.max(got, ValueIteration.sweep(lo, hi, m.actionCount, m.rowPtr, m.colIdx, m.prob, m.reward,
                        0.9, in, out));
                lo = hi;
            }
            assertArrayEquals(want, out, 0.0, "trial " + trial);
            assertEquals(res, got, 0.0);
            // in place: each state sees the states before it already updated
            double[] gs = in.clone();
            double[] seq = in.clone();
            for (int s = 0; s < n; s++) {
                seq[s] = update(m, seq, 0.9, s);
            }
            ValueIteration.sweep(0, n, m.actionCount, m.rowPtr, m.colIdx, m.prob, m.reward, 0.9, gs, gs);
            assertArrayEquals(seq, gs, 0.0, "Gauss-Seidel trial " + trial);
        }
    }
}
