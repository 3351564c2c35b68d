package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.bn.BifWriter;
import io.github.qualmdp.data.WekaSupport;
import io.github.qualmdp.files.RunLayout;
import io.github.qualmdp.learn.ModelJson;
import io.github.qualmdp.qtree.QTree;

import java.io.IOException;
import java.lang.reflect.Field;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import weka.classifiers.Evaluation;
import weka.classifiers.bayes.BayesNet;
import weka.classifiers.trees.J48;
import weka.classifiers.trees.j48.C45Split;
import weka.classifiers.trees.j48.ClassifierTree;
import weka.core.SerializationHelper;
import weka.core.Utils;

/**
 * Issue 14, "Weka round trip": the command lines the README gives, run through Weka's own command
 * line ({@link Evaluation#evaluateModel(weka.classifiers.Classifier, String[])} with the options
 * split by {@link Utils#splitOptions}), reproduce from our ARFF files our J48 tree's thresholds
 * (exactly) and our K2 DBNs' parents; the BIF layout keeps every arc clear of the other nodes.
 */
class WekaRoundTripTest {
    /** The README's J48 command line after the class path (the file added by the test). */
    static final String J48_LINE = "weka.classifiers.trees.J48 -t reward.arff -no-cv -U -M 2 -J "
            + "-doNotMakeSplitPointActualValue";
    /** The README's K2 command line after the class path. */
    static final String K2_LINE = "weka.classifiers.bayes.BayesNet -t qualified-right.arff -c first -no-cv -D "
            + "-Q weka.classifiers.bayes.net.search.local.K2 -- -N -P 3 -S BAYES "
            + "-E weka.classifiers.bayes.net.estimate.SimpleEstimator -- -A 0.5";

    @TempDir
    static Path tmp;
    static Path dir;

    @BeforeAll
    static void learn() {
        Path log = tmp.resolve("log.arff");
        assertEquals(0, CliHarness.run("explore", "goals-and-pits", "--out", log.toString(), "--transitions", "6000",
                "--quiet").status());
        dir = tmp.resolve("L");
        CliHarness.Result r = CliHarness.run("learn", "--data", log.toString(), "--out", dir.toString(), "--no-grid",
                "--score", "dirichlet", "--alpha", "0.5", "--quiet");
        assertEquals(0, r.status(), r.err());
    }

    /** Runs a README line (class name, then options) with the file name resolved in the folder. */
    static Object runLine(String line, Path folder) throws Exception {
        WekaSupport.init();
        String[] words = Utils.splitOptions(line);
        List<String> opts = new ArrayList<>(List.of(words).subList(1, words.length));
        int t = opts.indexOf("-t");
        opts.set(t + 1, folder.resolve(opts.get(t + 1)).toString());
        Path model = folder.resolve("weka-" + words[0] + ".model");
        opts.addAll(0, List.of("-d", model.toString())); // before any "--" that hands options to a component
        weka.classifiers.Classifier c = (weka.classifiers.Classifier) Class.forName(words[0])
                .getDeclaredConstructor().newInstance();
        String out = Evaluation.evaluateModel(c, opts.toArray(String[]::new));
        assertTrue(out.contains("Correctly Classified"), out);
        return SerializationHelper.read(model.toString());
    }

    static void splits(ClassifierTree n, List<String> names, Map<String, TreeSet<Double>> out) throws Exception {
        if (n.isLeaf()) {
            return;
        }
        C45Split s = (C45Split) n.getLocalModel();
        out.computeIfAbsent(names.get(s.attIndex()), k -> new TreeSet<>()).add(s.splitPoint());
        for (ClassifierTree k : n.getSons()) {
            splits(k, names, out);
        }
    }

    @Test
    void theReadmesJ48LineGivesOurThresholdsExactly() throws Exception {
        String readme = Files.readString(Path.of("README.md"));
        assertTrue(readme.contains(J48_LINE), "the README gives: " + J48_LINE);
        J48 j48 = (J48) runLine(J48_LINE, dir);
        Field root = J48.class.getDeclaredField("m_root");
        root.setAccessible(true);
        weka.core.Instances header = new weka.core.converters.ConverterUtils.DataSource(
                dir.resolve(RunLayout.REWARD_ARFF).toString()).getStructure();
        List<String> names = new ArrayList<>();
        for (int i = 0; i < header.numAttributes(); i++) {
            names.add(header.attribute(i).name().replaceFirst("_t$", ""));
        }
        Map<String, TreeSet<Double>> weka = new TreeMap<>();
        splits((ClassifierTree) root.get(j48), names, weka);
        QTree ours = ModelJson.readPolicy(dir.resolve(RunLayout.MODEL)).abstraction().qtree();
        Map<String, TreeSet<Double>> mine = new TreeMap<>();
        for (int v = 0; v < ours.variables().size(); v++) {
            TreeSet<Double> t = new TreeSet<>();
            for (double x : ours.thresholds(v)) {
                t.add(x);
            }
            if (!t.isEmpty()) {
                mine.put(ours.variables().get(v), t);
            }
        }
        assertTrue(mine.values().stream().mapToInt(TreeSet::size).sum() >= 4, "a tree with splits: " + mine);
        assertEquals(mine, weka, "every threshold, to the last bit");
    }

    @Test
    void theReadmesK2LineGivesOurParents() throws Exception {
        String readme = Files.readString(Path.of("README.md"));
        assertTrue(readme.contains(K2_LINE), "the README gives: " + K2_LINE);
        for (String action : List.of("right", "left", "up", "down")) {
            String line = K2_LINE.replace("qualified-right.arff", RunLayout.qualified(action));
            BayesNet net = (BayesNet) runLine(line, dir);
            String bif = Files.readString(dir.resolve(RunLayout.dbn(action)));
            Map<String, List<String>> ours = givens(bif);
            int n = net.getNrOfNodes();
            for (int i = n / 2; i < n; i++) {
                String node = net.getNodeName(i);
                List<String> w = new ArrayList<>();
                for (int p = 0; p < net.getNrOfParents(i); p++) {
                    w.add(net.getNodeName(net.getParent(i, p)));
                }
                List<String> o = ours.getOrDefault(node, List.of());
                assertEquals(new TreeSet<>(o), new TreeSet<>(w), action + ": parents of " + node);
            }
        }
    }

    /** The GIVEN parents of every DEFINITION in a BIF text. */
    static Map<String, List<String>> givens(String bif) {
        Map<String, List<String>> out = new TreeMap<>();
        Matcher d = Pattern.compile("<DEFINITION>\\s*<FOR>([^<]+)</FOR>((?:\\s*<GIVEN>[^<]+</GIVEN>)*)").matcher(bif);
        while (d.find()) {
            List<String> g = new ArrayList<>();
            Matcher m = Pattern.compile("<GIVEN>([^<]+)</GIVEN>").matcher(d.group(2));
            while (m.find()) {
                g.add(m.group(1));
            }
            out.put(d.group(1), g);
        }
        return out;
    }

    @Test
    void noArcOfTheBifLayoutPassesThroughANode() throws IOException {
        for (int n = 1; n <= 8; n++) {
            int[][] p = BifWriter.positions(n);
            for (int a = 0; a < p.length; a++) {
                for (int b = a + 1; b < p.length; b++) {
                    for (int c = 0; c < p.length; c++) {
                        if (c != a && c != b) {
                            double d = distance(p[c], p[a], p[b]);
                            assertTrue(d >= BifWriter.CLEARANCE, n + " a slice: node " + c + " is " + d
                                    + " px from the arc " + a + "-" + b);
                        }
                    }
                }
            }
        }
        // and the files carry those positions, in node order
        String bif = Files.readString(dir.resolve(RunLayout.dbn("up")));
        Matcher m = Pattern.compile("position = \\((\\d+), (\\d+)\\)").matcher(bif);
        int[][] want = BifWriter.positions(3);
        for (int[] w : want) {
            assertTrue(m.find());
            assertEquals(w[0], Integer.parseInt(m.group(1)));
            assertEquals(w[1], Integer.parseInt(m.group(2)));
        }
    }

    static double distance(int[] c, int[] a, int[] b) {
        double dx = b[0] - a[0];
        double dy = b[1] - a[1];
        double t = Math.max(0, Math.min(1, ((c[0] - a[0]) * dx + (c[1] - a[1]) * dy) / (dx * dx + dy * dy)));
        return Math.hypot(c[0] - a[0] - t * dx, c[1] - a[1] - t * dy);
    }
}
