package io.github.qualmdp.bn;

import io.github.qualmdp.data.DiscreteDataset;
import io.github.qualmdp.data.DiscreteVariable;
import io.github.qualmdp.data.WekaSupport;
import weka.classifiers.bayes.BayesNet;
import weka.classifiers.bayes.net.estimate.SimpleEstimator;
import weka.classifiers.bayes.net.search.local.K2;
import weka.classifiers.bayes.net.search.local.LocalScoreSearchAlgorithm;
import weka.core.Attribute;
import weka.core.DenseInstance;
import weka.core.Instances;

import java.util.ArrayList;

/** Weka's K2 as the reference: attributes reordered so Weka's ordering (class first) is ours. */
final class WekaK2 {
    final int[][] parents; // by our node index, in Weka's order added
    final double[] nodeScores; // by our node index
    final BayesNet net;

    private WekaK2(int[][] parents, double[] nodeScores, BayesNet net) {
        this.parents = parents;
        this.nodeScores = nodeScores;
        this.net = net;
    }

    static Instances instances(DiscreteDataset data, int[] order) {
        ArrayList<Attribute> atts = new ArrayList<>();
        for (int pos = 0; pos < order.length; pos++) {
            DiscreteVariable v = data.variable(order[pos]);
            atts.add(new Attribute(v.name(), new ArrayList<>(v.values())));
        }
        Instances inst = new Instances("data", atts, data.rows());
        for (int row = 0; row < data.rows(); row++) {
            double[] vals = new double[order.length];
            for (int pos = 0; pos < order.length; pos++) {
                vals[pos] = data.column(order[pos])[row];
            }
            inst.add(new DenseInstance(1.0, vals));
        }
        inst.setClassIndex(0);
        return inst;
    }

    static WekaK2 run(DiscreteDataset data, int[] order, int u) throws Exception {
        return run(data, order, u, false);
    }

    /**
     * With {@code naiveBayes}, Weka's K2 starts from the naive Bayes network (the class, our
     * {@code order[0]}, a parent of every other node) instead of the empty one ({@code -N}).
     */
    static WekaK2 run(DiscreteDataset data, int[] order, int u, boolean naiveBayes) throws Exception {
        WekaSupport.init();
        Instances inst = instances(data, order);
        BayesNet net = new BayesNet();
        K2 k2 = new K2();
        k2.setOptions(naiveBayes ? new String[] {"-P", Integer.toString(u)}
                : new String[] {"-N", "-P", Integer.toString(u)});
        net.setSearchAlgorithm(k2);
        net.setEstimator(new SimpleEstimator());
        net.buildClassifier(inst);
        LocalScoreSearchAlgorithm search = (LocalScoreSearchAlgorithm) net.getSearchAlgorithm();
        // buildClassifier keeps only the header; the scores need the data back
        net.m_Instances = inst;
        int[][] parents = new int[order.length][];
        double[] scores = new double[order.length];
        for (int pos = 0; pos < order.length; pos++) {
            var ps = net.getParentSet(pos);
            int[] p = new int[ps.getNrOfParents()];
            for (int i = 0; i < p.length; i++) {
                p[i] = order[ps.getParent(i)];
            }
            parents[order[pos]] = p;
            scores[order[pos]] = search.calcNodeScore(pos);
        }
        return new WekaK2(parents, scores, net);
    }
}
