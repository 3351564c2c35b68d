package io.github.qualmdp.cli;

import io.github.qualmdp.bn.BifWriter;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.bn.DbnLearner;
import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.learn.ModelJson;
import io.github.qualmdp.qtree.QTreeJson;
import io.github.qualmdp.qtree.QTreeText;
import io.github.qualmdp.qtree.QualifiedDataset;
import io.github.qualmdp.qtree.WekaExports;

import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;

/**
 * The files that {@code run} and {@code learn} write about learned models (DESIGN.md §3): the
 * Weka exports and Q-tree of the qualitative model, its DBNs as XML BIF, {@code model.json} and
 * {@code grid-model.json}; and the provenance block that every model file carries.
 */
final class RunFiles {
    /** The marker of a folder written by {@code run} or {@code learn}. */
    static final String MARKER = "run.json";

    private RunFiles() {
    }

    /** Provenance of a model: the data's digest and size, the seed (null when unknown), options, versions. */
    static Map<String, Object> provenance(String dataSha256, int rows, Long seed, LearnOptions o) {
        Map<String, Object> p = new LinkedHashMap<>();
        Map<String, Object> data = new LinkedHashMap<>();
        data.put("sha256", dataSha256);
        data.put("rows", rows);
        p.put("data", data);
        p.put("seed", seed);
        Map<String, Object> opts = new LinkedHashMap<>();
        opts.put("rewardVariables", o.rewardVariables());
        opts.put("maxRewardClasses", o.maxRewardClasses());
        opts.put("j48", o.j48().wekaOptions());
        opts.put("discretize", o.discretize().stream().map(Object::toString).toList());
        opts.put("k2", o.k2().toString());
        opts.put("cptPrior", o.prior().label());
        opts.put("solver", o.solver().toString());
        p.put("options", opts);
        p.put("versions", versions());
        return p;
    }

    static Map<String, Object> versions() {
        Map<String, Object> v = new LinkedHashMap<>();
        v.put("qualmdp", VersionProvider.version());
        v.put("java", System.getProperty("java.specification.version"));
        v.put("weka", weka.core.Version.VERSION);
        return v;
    }

    /** Writes the qualitative model's exports, Q-tree, DBNs and model file into {@code dir}. */
    static void writeQualitative(Path dir, TransitionDataset data, LearnedModel m, Map<String, Object> provenance) {
        QualifiedDataset qd = m.abstraction().qualify(data);
        WekaExports.writeReward(m.rewardTree(), dir.resolve("reward.arff"), true);
        WekaExports.writeQualified(qd, dir.resolve("qualified.arff"), true);
        WekaExports.writePerAction(qd, dir, true);
        OutputFiles.writeString(dir.resolve("qtree.txt"), true, QTreeText.format(m.abstraction().qtree()));
        QTreeJson.write(m.abstraction().qtree(), dir.resolve("qtree.json"), true);
        for (DbnLearner.Learned l : m.dbns()) {
            BifWriter.write(l.dbn(), dir, true);
        }
        ModelJson.write(m, provenance, dir.resolve("model.json"), true);
    }

    /** Writes the refined model, its splits in {@code refinements}, as {@code refined-model.json}. */
    static void writeRefined(Path dir, io.github.qualmdp.refine.Refinement r, Map<String, Object> provenance) {
        ModelJson.write(r.model(), provenance, r.json(), dir.resolve("refined-model.json"), true);
    }

    /** Writes the grid model's file into {@code dir}. */
    static void writeGrid(Path dir, LearnedModel m, Map<String, Object> provenance) {
        ModelJson.write(m, provenance, dir.resolve("grid-model.json"), true);
    }
}
