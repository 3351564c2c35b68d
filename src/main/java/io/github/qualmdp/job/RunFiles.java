package io.github.qualmdp.job;

import io.github.qualmdp.bn.BifWriter;
import io.github.qualmdp.bn.DbnLearner;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.files.Provenance;
import io.github.qualmdp.files.RunFolder;
import io.github.qualmdp.files.RunLayout;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.learn.ModelJson;
import io.github.qualmdp.qtree.QTreeJson;
import io.github.qualmdp.qtree.QTreeText;
import io.github.qualmdp.qtree.QualifiedDataset;
import io.github.qualmdp.qtree.WekaExports;

import java.util.List;

/**
 * The files that {@code run} and {@code learn} write about learned models (docs/architecture.md §3), into
 * their {@link RunFolder.Session}: the Weka exports and Q-tree of the qualitative model, its DBNs
 * as XML BIF, {@code model.json}, {@code grid-model.json} and {@code refined-model.json}.
 */
final class RunFiles {
    private RunFiles() {
    }

    /** Writes the qualitative model's exports, Q-tree, DBNs and model file. */
    static void writeQualitative(RunFolder.Session s, TransitionDataset data, LearnedModel m, Provenance provenance) {
        writeQualitative(s, data, m, provenance, true);
    }

    /**
     * As {@link #writeQualitative(RunFolder.Session, TransitionDataset, LearnedModel, Provenance)}, the
     * Weka GUI exports only when {@code exports}; the model's provenance gets its reward tree's sample
     * and agreement.
     */
    static void writeQualitative(RunFolder.Session s, TransitionDataset data, LearnedModel m, Provenance provenance,
                                 boolean exports) {
        if (exports) {
            QualifiedDataset qd = m.abstraction().qualify(data);
            WekaExports.writeReward(m.rewardTree(), s.file(RunLayout.REWARD_ARFF), true);
            WekaExports.writeQualified(qd, s.file(RunLayout.QUALIFIED_ARFF), true);
            qd.actions().forEach(a -> s.file(RunLayout.qualified(a)));
            WekaExports.writePerAction(qd, s.dir(), true);
        }
        if (m.rewardTree() != null) {
            provenance = provenance.withRewardTree(new Provenance.RewardTree(data.size(), m.rewardTree().sampleRows(),
                    m.rewardTree().agreement()));
        }
        OutputFiles.writeString(s.file(RunLayout.QTREE_TXT), true, QTreeText.format(m.abstraction().qtree()));
        QTreeJson.write(m.abstraction().qtree(), s.file(RunLayout.QTREE_JSON), true);
        for (DbnLearner.Learned l : m.dbns()) {
            s.file(RunLayout.dbn(l.dbn().action()));
            BifWriter.write(l.dbn(), s.dir(), true);
        }
        ModelJson.write(m, provenance, List.of(), s.file(RunLayout.MODEL), true);
    }

    /** Writes the refined model, its splits in {@code refinements}, as {@code refined-model.json}. */
    static void writeRefined(RunFolder.Session s, io.github.qualmdp.refine.Refinement r, Provenance provenance) {
        ModelJson.write(r.model(), provenance, r.json(), s.file(RunLayout.REFINED_MODEL), true);
    }

    /** Writes the grid model's file. */
    static void writeGrid(RunFolder.Session s, LearnedModel m, Provenance provenance) {
        ModelJson.write(m, provenance, List.of(), s.file(RunLayout.GRID_MODEL), true);
    }
}
