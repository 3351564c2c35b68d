package io.github.qualmdp.mdp;

import io.github.qualmdp.bn.Cpt;
import io.github.qualmdp.bn.Dbn;
import io.github.qualmdp.data.DiscreteVariable;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;

/** Seeded random factored MDPs with t-slice and intra-slice parents, sparse CPT rows. */
final class RandomMdps {
    private RandomMdps() {
    }

    static List<DiscreteVariable> factors(int[] card) {
        List<DiscreteVariable> f = new ArrayList<>();
        for (int i = 0; i < card.length; i++) {
            List<String> values = new ArrayList<>();
            for (int v = 0; v < card[i]; v++) {
                values.add("v" + v);
            }
            f.add(new DiscreteVariable("X" + i, values));
        }
        return f;
    }

    static List<DiscreteVariable> nodes(List<DiscreteVariable> factors) {
        List<DiscreteVariable> nodes = new ArrayList<>();
        for (DiscreteVariable f : factors) {
            nodes.add(f.renamed(f.name() + "_t"));
        }
        for (DiscreteVariable f : factors) {
            nodes.add(f.renamed(f.name() + "_t1"));
        }
        return nodes;
    }

    /** A random DBN: each t+1 node has 0–2 t-slice parents and 0–1 earlier t+1 parents. */
    static Dbn dbn(SplittableRandom rnd, String action, List<DiscreteVariable> factors, double zeroChance) {
        int n = factors.size();
        List<DiscreteVariable> nodes = nodes(factors);
        List<Cpt> cpts = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            List<Integer> par = new ArrayList<>();
            for (int j = 0; j < n; j++) {
                if (j == i ? rnd.nextDouble() < 0.8 : rnd.nextDouble() < 0.3) {
                    par.add(j);
                }
            }
            if (i > 0 && rnd.nextDouble() < 0.6) {
                par.add(n + rnd.nextInt(i));
            }
            if (rnd.nextBoolean()) {
                java.util.Collections.shuffle(par, new java.util.Random(rnd.nextLong()));
            }
            int[] parents = par.stream().mapToInt(Integer::intValue).toArray();
            int[] pc = new int[parents.length];
            int rows = 1;
            for (int j = 0; j < parents.length; j++) {
                pc[j] = nodes.get(parents[j]).cardinality();
                rows *= pc[j];
            }
            int c = factors.get(i).cardinality();
            double[] table = new double[rows * c];
            for (int r = 0; r < rows; r++) {
                double sum = 0;
                for (int v = 0; v < c; v++) {
                    double w = rnd.nextDouble() < zeroChance ? 0 : rnd.nextDouble();
                    table[r * c + v] = w;
                    sum += w;
                }
                if (sum == 0) {
                    table[r * c + rnd.nextInt(c)] = 1;
                    sum = 1;
                }
                for (int v = 0; v < c; v++) {
                    table[r * c + v] /= sum;
                }
            }
            cpts.add(new Cpt(n + i, parents, pc, c, table));
        }
        return new Dbn(action, nodes, n, cpts);
    }

    /** A random factored MDP with the given cardinalities and action count. */
    static FactoredMdp mdp(SplittableRandom rnd, int[] card, int actions) {
        List<DiscreteVariable> f = factors(card);
        List<Dbn> dbns = new ArrayList<>();
        for (int a = 0; a < actions; a++) {
            dbns.add(dbn(rnd, "a" + a, f, 0.4));
        }
        int s = 1;
        for (int c : card) {
            s *= c;
        }
        double[] r = new double[s];
        for (int i = 0; i < s; i++) {
            r[i] = rnd.nextDouble() * 2 - 1;
        }
        return new FactoredMdp(f, dbns, r);
    }

    /** Random MDP with 2–4 factors of 2–4 values and 2–4 actions. */
    static FactoredMdp mdp(SplittableRandom rnd) {
        int n = 2 + rnd.nextInt(3);
        int[] card = new int[n];
        for (int i = 0; i < n; i++) {
            card[i] = 2 + rnd.nextInt(3);
        }
        return mdp(rnd, card, 2 + rnd.nextInt(3));
    }
}
