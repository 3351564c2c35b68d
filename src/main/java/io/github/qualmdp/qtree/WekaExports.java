package io.github.qualmdp.qtree;

import io.github.qualmdp.data.ArffWriter;
import io.github.qualmdp.data.DiscreteDataset;
import io.github.qualmdp.data.DiscreteVariable;
import io.github.qualmdp.data.TransitionIO;
import io.github.qualmdp.data.WekaSupport;
import io.github.qualmdp.files.RunLayout;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import weka.core.Attribute;
import weka.core.DenseInstance;
import weka.core.Instances;

/**
 * The files for the Weka GUI (docs/architecture.md §3), each written atomically by {@link ArffWriter} (Weka's
 * ArffSaver layout, numbers with full precision):
 * {@code reward.arff} (step 1's input: reward variables at t and the nominal reward class, last),
 * {@code qualified.arff} (step 4: {@code Q_t, d_t…, action, Q_t1, d_t1…}) and
 * {@code qualified-<action>.arff} (steps 5–6: {@code Q_t, d_t…, Q_t1, d_t1…}), all nominal with
 * headers naming the q-states. ARFF does not store a class index: set it after loading.
 */
public final class WekaExports {
    private WekaExports() {
    }

    /** Nominal instances of a discrete data set, one attribute per variable. */
    public static Instances toInstances(DiscreteDataset d, String relation) {
        WekaSupport.init();
        ArrayList<Attribute> atts = new ArrayList<>();
        for (DiscreteVariable v : d.variables()) {
            atts.add(new Attribute(v.name(), new ArrayList<>(v.values())));
        }
        Instances inst = new Instances(relation, atts, d.rows());
        int w = d.width();
        for (int r = 0; r < d.rows(); r++) {
            double[] vals = new double[w];
            for (int c = 0; c < w; c++) {
                vals[c] = d.column(c)[r];
            }
            inst.add(new DenseInstance(1.0, vals));
        }
        return inst;
    }

    /** The columns of a discrete data set, all nominal, for {@link ArffWriter}. */
    public static List<ArffWriter.Column> columns(DiscreteDataset d) {
        List<ArffWriter.Column> cols = new ArrayList<>();
        for (int c = 0; c < d.width(); c++) {
            cols.add(ArffWriter.Column.nominal(d.variable(c).name(), d.variable(c).values(), d.column(c)));
        }
        return cols;
    }

    /**
     * Writes {@code reward.arff}: J48's training set (the reward variables at t and the reward
     * class; the weighted sample when J48 learned from one, see {@link RewardTree}).
     */
    public static void writeReward(RewardTree tree, Path file, boolean force) {
        TransitionIO.writeArff(tree.instances(), file, force);
    }

    /** Writes {@code qualified.arff}. */
    public static void writeQualified(QualifiedDataset q, Path file, boolean force) {
        ArffWriter.write(file, force, "qualified", columns(q.all()));
    }

    /** Writes {@code qualified-<action>.arff} for every action into {@code dir}. */
    public static void writePerAction(QualifiedDataset q, Path dir, boolean force) {
        for (int a = 0; a < q.actions().size(); a++) {
            ArffWriter.write(dir.resolve(perActionFileName(q.actions().get(a))), force,
                    "qualified-" + q.actions().get(a), columns(q.forAction(a)));
        }
    }

    /** {@code qualified-<action>.arff}, with characters unsafe in file names replaced by {@code _}. */
    public static String perActionFileName(String action) {
        return io.github.qualmdp.files.RunLayout.qualified(action);
    }
}
