package io.github.qualmdp.qtree;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.data.DiscreteDataset;
import io.github.qualmdp.data.DiscreteVariable;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.WekaSupport;

import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import weka.core.Attribute;
import weka.core.Instances;
import weka.core.converters.ArffLoader;

class AbstractionTest {
    static final TransitionDataset DATA = SyntheticLogs.log(8_000, 33);
    static final RewardTree TREE = RewardTree.learn(DATA, List.of("x", "y"), 16, J48Options.DEFAULTS);
    static final Abstraction ABS = Abstraction.build(DATA, TREE.qtree(), List.of(Discretizer.parse("z=#4")));

    @Test
    void endToEndFactorsAreQThenTheIgnoredVariableDiscretizedThenTheDiscreteOne() {
        List<DiscreteVariable> f = ABS.factors();
        assertEquals(List.of("Q", "z", "b"), f.stream().map(DiscreteVariable::name).toList());
        assertEquals(TREE.qtree().size(), f.get(0).cardinality());
        assertEquals("q0", f.get(0).values().get(0));
        assertEquals(4, f.get(1).cardinality());
        assertEquals(List.of("low", "none", "high"), f.get(2).values());
        QualifiedDataset q = ABS.qualify(DATA);
        assertEquals(DATA.size(), q.size());
        int[] zCount = new int[4];
        for (int r = 0; r < DATA.size(); r++) {
            double[] t = new double[4];
            double[] t1 = new double[4];
            for (int v = 0; v < 4; v++) {
                t[v] = DATA.valueT(v, r);
                t1[v] = DATA.valueT1(v, r);
            }
            int[] a = ABS.qualify(t);
            int[] b = ABS.qualify(t1);
            for (int k = 0; k < 3; k++) {
                assertEquals(a[k], q.valueT(k, r));
                assertEquals(b[k], q.valueT1(k, r));
            }
            assertEquals(TREE.qtree().lookup(DATA, r, false), q.valueT(0, r));
            assertEquals(TREE.qtree().lookup(DATA, r, true), q.valueT1(0, r));
            // z in [0, 5]: equal width bins of 1.25 by the <= rule, independent of the discretizer
            double z = t[2];
            int expect = z <= 1.25 * (1 + 0) ? 0 : z <= 2.5 ? 1 : z <= 3.75 ? 2 : 3;
            zCount[expect]++;
            assertEquals(expect, a[1], "z=" + z);
            assertEquals((int) t[3], a[2]);
        }
        for (int c : zCount) {
            assertTrue(c > DATA.size() / 8);
        }
    }

    @Test
    void perActionDataHaveTheTemporalColumnsAndPartitionTheRows() {
        QualifiedDataset q = ABS.qualify(DATA);
        DiscreteDataset all = q.all();
        assertEquals(List.of("Q_t", "z_t", "b_t", "action", "Q_t1", "z_t1", "b_t1"),
                all.variables().stream().map(DiscreteVariable::name).toList());
        int total = 0;
        for (int a = 0; a < 4; a++) {
            DiscreteDataset d = q.forAction(a);
            assertEquals(List.of("Q_t", "z_t", "b_t", "Q_t1", "z_t1", "b_t1"),
                    d.variables().stream().map(DiscreteVariable::name).toList());
            int k = 0;
            for (int r = 0; r < q.size(); r++) {
                if (DATA.action(r) == a) {
                    for (int c = 0; c < 3; c++) {
                        assertEquals(q.valueT(c, r), d.column(c)[k]);
                        assertEquals(q.valueT1(c, r), d.column(3 + c)[k]);
                    }
                    k++;
                }
            }
            assertEquals(k, d.rows());
            total += d.rows();
        }
        assertEquals(DATA.size(), total);
        assertEquals(4, q.byAction().size());
    }

    @Test
    void discretizerSyntaxAndSemantics() {
        Discretizer d = Discretizer.parse("z=1.5,3").resolve(DATA);
        assertArrayEquals(new double[] {1.5, 3}, d.cuts());
        assertEquals(0, d.bin(1.5));
        assertEquals(1, d.bin(Math.nextUp(1.5)));
        assertEquals(1, d.bin(3));
        assertEquals(2, d.bin(3.01));
        assertEquals(List.of("<=1.5", "(1.5,3.0]", ">3.0"), d.values());
        assertEquals(4, Discretizer.parse("z=#4").resolve(DATA).bins());
        for (String bad : new String[] {"z", "z=", "=3", "z=3,1", "z=#0", "z=a", "z=1,,2"}) {
            assertThrows(IllegalArgumentException.class, () -> Discretizer.parse(bad), bad);
        }
    }

    @Test
    void abstractionRejectsBadDiscretizers() {
        QTree q = TREE.qtree();
        assertThrows(IllegalArgumentException.class, () -> new Abstraction(DATA.schema(), q, List.of()));
        assertThrows(IllegalArgumentException.class, () -> new Abstraction(DATA.schema(), q,
                List.of(new Discretizer("x", new double[] {1}), new Discretizer("z", new double[] {1}))));
        assertThrows(IllegalArgumentException.class, () -> new Abstraction(DATA.schema(), q,
                List.of(new Discretizer("b", new double[] {1}), new Discretizer("z", new double[] {1}))));
    }

    @Test
    void exportsOpenInWekaWithTheDataSetsValuesAndCounts(@TempDir Path dir) throws Exception {
        QualifiedDataset q = ABS.qualify(DATA);
        WekaExports.writeReward(TREE, dir.resolve("reward.arff"), false);
        WekaExports.writeQualified(q, dir.resolve("qualified.arff"), false);
        WekaExports.writePerAction(q, dir, false);
        WekaSupport.init();
        Instances reward = load(dir.resolve("reward.arff"));
        assertEquals(DATA.size(), reward.numInstances());
        Attribute cls = reward.attribute("reward");
        assertEquals(TREE.classes().names(), java.util.Collections.list(cls.enumerateValues()));
        int[] cc = reward.attributeStats(reward.numAttributes() - 1).nominalCounts;
        for (int c = 0; c < cc.length; c++) {
            assertEquals(TREE.classes().count(c), cc[c]);
        }
        assertEquals(DATA.valueT(0, 17), reward.instance(17).value(0));
        assertDiscreteMatches(q.all(), load(dir.resolve("qualified.arff")));
        for (int a = 0; a < 4; a++) {
            assertDiscreteMatches(q.forAction(a), load(dir.resolve("qualified-" + SyntheticLogs.ACTIONS.get(a) + ".arff")));
        }
    }

    static Instances load(Path f) throws Exception {
        ArffLoader l = new ArffLoader();
        l.setFile(f.toFile());
        return l.getDataSet();
    }

    static void assertDiscreteMatches(DiscreteDataset d, Instances inst) {
        assertEquals(d.width(), inst.numAttributes());
        assertEquals(d.rows(), inst.numInstances());
        for (int c = 0; c < d.width(); c++) {
            Attribute att = inst.attribute(c);
            assertTrue(att.isNominal());
            assertEquals(d.variable(c).name(), att.name());
            assertEquals(d.variable(c).values(), java.util.Collections.list(att.enumerateValues()));
            int[] counts = inst.attributeStats(c).nominalCounts;
            int[] expect = new int[d.variable(c).cardinality()];
            for (int x : d.column(c)) {
                expect[x]++;
            }
            assertArrayEquals(expect, counts, att.name());
            for (int r = 0; r < d.rows(); r += 97) {
                assertEquals(d.column(c)[r], (int) inst.instance(r).value(c));
            }
        }
    }
}
