package io.github.qualmdp.qtree;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.data.TransitionDataset;

import java.util.List;

import org.junit.jupiter.api.Test;

import weka.core.Instances;

/** J48 on a stratified, weighted sample of a large log, and the tree's agreement with every row. */
class RewardTreeSampleTest {
    private static final TransitionDataset LOG = SyntheticLogs.log(60_000, 3);

    @Test
    void sharesTakeSmallClassesWholeAndSplitTheRestEqually() {
        assertArrayEquals(new long[] {10, 45, 45}, RewardTree.shares(new long[] {10, 500, 700}, 100));
        assertArrayEquals(new long[] {30, 20, 50}, RewardTree.shares(new long[] {30, 20, 900}, 100));
        assertArrayEquals(new long[] {34, 33, 33}, RewardTree.shares(new long[] {100, 100, 100}, 100));
        long[] s = RewardTree.shares(new long[] {1, 2, 3, 1000, 5000}, 1000);
        assertEquals(1000, java.util.Arrays.stream(s).sum());
        assertArrayEquals(new long[] {1, 2, 3, 497, 497}, s);
    }

    @Test
    void aLargeLogGivesJ48AWeightedSampleThatCountsEveryClassAsTheLogDoes() {
        RewardTree t = RewardTree.learn(LOG, List.of("x", "y"), 16, J48Options.DEFAULTS.withSampleLimit(5_000));
        assertTrue(t.sampled());
        Instances inst = t.instances();
        assertEquals(5_000, inst.numInstances());
        assertEquals(5_000, t.sampleRows());
        int k = t.classes().size();
        double[] weight = new double[k];
        long[] rows = new long[k];
        for (int i = 0; i < inst.numInstances(); i++) {
            weight[(int) inst.instance(i).classValue()] += inst.instance(i).weight();
        }
        for (double r : LOG.rewards()) {
            rows[t.classes().classOf(r)]++;
        }
        for (int c = 0; c < k; c++) {
            assertEquals(rows[c], weight[c], 1e-6, "class " + c);
        }
        // the sample is a function of the log: the same tree twice
        RewardTree again = RewardTree.learn(LOG, List.of("x", "y"), 16, J48Options.DEFAULTS.withSampleLimit(5_000));
        assertEquals(t.qtree().toString(), again.qtree().toString());
        assertEquals(t.agreement(), again.agreement());
    }

    @Test
    void agreementIsTheShareOfRowsWhoseClassJ48Predicts() {
        RewardTree t = RewardTree.learn(LOG, List.of("x", "y"), 16, J48Options.DEFAULTS.withSampleLimit(2_000));
        long agree = 0;
        for (int r = 0; r < LOG.size(); r++) {
            int predicted = t.classify(new double[] {LOG.valueT(0, r), LOG.valueT(1, r)});
            agree += predicted == t.classes().classOf(LOG.reward(r)) ? 1 : 0;
        }
        assertEquals(agree / (double) LOG.size(), t.agreement(), 1e-12);
        assertTrue(t.agreement() > 0.95 && t.agreement() < 1, Double.toString(t.agreement()));
        assertTrue(t.summary().contains("a stratified sample of 2,000 rows") && t.summary().contains("60,000"),
                t.summary());
    }

    @Test
    void aLogWithinTheLimitIsLearnedWhole() {
        RewardTree all = RewardTree.learn(LOG, List.of("x", "y"), 16, J48Options.DEFAULTS.withSampleLimit(0));
        RewardTree within = RewardTree.learn(LOG, List.of("x", "y"), 16, J48Options.DEFAULTS.withSampleLimit(60_000));
        assertFalse(all.sampled() || within.sampled());
        assertEquals(60_000, all.instances().numInstances());
        assertEquals(all.qtree().toString(), within.qtree().toString());
        for (int i = 0; i < all.instances().numInstances(); i++) {
            assertEquals(1.0, all.instances().instance(i).weight());
        }
    }
}
