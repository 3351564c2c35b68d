package io.github.qualmdp.bn;

import io.github.qualmdp.data.DiscreteDataset;
import io.github.qualmdp.data.DiscreteVariable;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;

/**
 * Synthetic data shaped like one action's qualified data set (for benchmarks and tests): a q-state
 * variable {@code Q} of {@code qStates} values (cells of a strip of width 5) and two bound-sensor
 * variables {@code boundX}, {@code boundY} of 3 values, as slice t then slice t+1 ({@code Q_t,
 * boundX_t, boundY_t, Q_t1, boundX_t1, boundY_t1}). The action moves right: Q_t1 is the next cell
 * with probability 0.75, stays 0.15, else a vertical neighbour; boundX_t depends on Q_t's column,
 * boundX_t1 on Q_t1's column and boundX_t, boundY_t1 on boundY_t. Deterministic for a seed.
 */
public final class SyntheticQualifiedData {
    private static final int WIDTH = 5;

    private SyntheticQualifiedData() {
    }

    /** {@code rows} transitions over {@code qStates} (≥ 5, a multiple of 5) q-states. */
    public static DiscreteDataset generate(int rows, int qStates, SplittableRandom rnd) {
        if (rows < 0) {
            throw new IllegalArgumentException("rows " + rows);
        }
        if (qStates < WIDTH || qStates % WIDTH != 0) {
            throw new IllegalArgumentException("qStates " + qStates + ": expected a positive multiple of " + WIDTH);
        }
        int height = qStates / WIDTH;
        List<String> qs = new ArrayList<>();
        for (int i = 0; i < qStates; i++) {
            qs.add("q" + i);
        }
        List<String> bounds = List.of("low", "none", "high");
        List<DiscreteVariable> vars = List.of(new DiscreteVariable("Q_t", qs), new DiscreteVariable("boundX_t", bounds),
                new DiscreteVariable("boundY_t", bounds), new DiscreteVariable("Q_t1", qs),
                new DiscreteVariable("boundX_t1", bounds), new DiscreteVariable("boundY_t1", bounds));
        int[][] c = new int[6][rows];
        for (int i = 0; i < rows; i++) {
            int q = rnd.nextInt(qStates);
            int col = q % WIDTH;
            int row = q / WIDTH;
            int bx = noisyBound(col, WIDTH, rnd);
            int by = rnd.nextInt(10) < 2 ? (rnd.nextBoolean() ? 0 : 2) : 1;
            double u = rnd.nextDouble();
            int col1 = col;
            int row1 = row;
            if (u < 0.75) {
                col1 = Math.min(WIDTH - 1, col + 1);
            } else if (u >= 0.9) {
                row1 = Math.max(0, Math.min(height - 1, row + (rnd.nextBoolean() ? 1 : -1)));
            }
            int q1 = row1 * WIDTH + col1;
            int bx1 = rnd.nextInt(10) < 7 ? noisyBound(col1, WIDTH, rnd) : bx;
            int by1 = rnd.nextInt(10) < 8 ? by : rnd.nextInt(3);
            c[0][i] = q;
            c[1][i] = bx;
            c[2][i] = by;
            c[3][i] = q1;
            c[4][i] = bx1;
            c[5][i] = by1;
        }
        return new DiscreteDataset(vars, c);
    }

    private static int noisyBound(int col, int width, SplittableRandom rnd) {
        int b = col == 0 ? 0 : col == width - 1 ? 2 : 1;
        return rnd.nextInt(10) == 0 ? rnd.nextInt(3) : b;
    }
}
