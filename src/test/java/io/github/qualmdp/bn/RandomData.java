package io.github.qualmdp.bn;

import io.github.qualmdp.data.DiscreteDataset;
import io.github.qualmdp.data.DiscreteVariable;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;

/** Random discrete data sets drawn from random Bayesian networks (tests only). */
final class RandomData {
    private RandomData() {
    }

    static DiscreteVariable variable(String name, int card) {
        List<String> vals = new ArrayList<>();
        for (int k = 0; k < card; k++) {
            vals.add("v" + k);
        }
        return new DiscreteVariable(name, vals);
    }

    /**
     * {@code width} variables of cardinality in [2, maxCard], each depending on up to 2 random
     * earlier ones through random skewed CPTs, {@code rows} rows.
     */
    static DiscreteDataset draw(SplittableRandom rnd, int width, int maxCard, int rows) {
        int[] card = new int[width];
        List<DiscreteVariable> vars = new ArrayList<>();
        for (int v = 0; v < width; v++) {
            card[v] = 2 + rnd.nextInt(maxCard - 1);
            vars.add(variable("X" + v, card[v]));
        }
        int[][] parents = new int[width][];
        double[][][] cpt = new double[width][][];
        for (int v = 0; v < width; v++) {
            int np = v == 0 ? 0 : rnd.nextInt(Math.min(v, 2) + 1);
            int[] p = new int[np];
            for (int i = 0; i < np; i++) {
                int c;
                do {
                    c = rnd.nextInt(v);
                } while (contains(p, i, c));
                p[i] = c;
            }
            parents[v] = p;
            int q = 1;
            for (int c : p) {
                q *= card[c];
            }
            cpt[v] = new double[q][];
            for (int j = 0; j < q; j++) {
                double[] d = new double[card[v]];
                double s = 0;
                for (int k = 0; k < d.length; k++) {
                    double e = rnd.nextDouble();
                    d[k] = e * e * e; // skewed: clear dependencies
                    s += d[k];
                }
                for (int k = 0; k < d.length; k++) {
                    d[k] /= s;
                }
                cpt[v][j] = d;
            }
        }
        int[][] cols = new int[width][rows];
        for (int row = 0; row < rows; row++) {
            for (int v = 0; v < width; v++) {
                int j = 0;
                for (int c : parents[v]) {
                    j = j * card[c] + cols[c][row];
                }
                cols[v][row] = sample(cpt[v][j], rnd);
            }
        }
        return new DiscreteDataset(vars, cols);
    }

    static int sample(double[] d, SplittableRandom rnd) {
        double u = rnd.nextDouble();
        for (int k = 0; k < d.length - 1; k++) {
            u -= d[k];
            if (u < 0) {
                return k;
            }
        }
        return d.length - 1;
    }

    private static boolean contains(int[] a, int n, int x) {
        for (int i = 0; i < n; i++) {
            if (a[i] == x) {
                return true;
            }
        }
        return false;
    }

    static int[] permutation(SplittableRandom rnd, int n) {
        int[] o = new int[n];
        for (int i = 0; i < n; i++) {
            o[i] = i;
        }
        for (int i = n - 1; i > 0; i--) {
            int j = rnd.nextInt(i + 1);
            int t = o[i];
            o[i] = o[j];
            o[j] = t;
        }
        return o;
    }
}
