package io.github.qualmdp.bench;

import io.github.qualmdp.bn.CptEstimator;
import io.github.qualmdp.bn.CptPrior;
import io.github.qualmdp.bn.K2;
import io.github.qualmdp.bn.K2Options;
import io.github.qualmdp.bn.Score;
import io.github.qualmdp.bn.Structure;
import io.github.qualmdp.bn.SyntheticQualifiedData;
import io.github.qualmdp.cli.VersionProvider;
import io.github.qualmdp.data.DiscreteDataset;
import io.github.qualmdp.data.DiscreteVariable;
import io.github.qualmdp.data.WekaSupport;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

import java.io.PrintWriter;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import java.util.concurrent.Callable;

/**
 * {@code BenchMain k2}: our K2 against Weka's K2 (BayesNet + K2 -N -P u, class index 0,
 * SimpleEstimator) on synthetic qualified-like data (or, given a SCENARIO, the pipeline's
 * qualified data of a scenario's exploration) of each size, in one run: checks the parent sets are
 * identical and prints, for the same warm-ups and the same number of timed runs on both sides
 * (alternated), the search alone (ours {@code K2.search}, Weka's {@code buildStructure}), search +
 * CPTs of every node, and Weka's whole {@code buildClassifier} (which also copies the data and
 * runs a missing-values filter), best and median, with the ratios of the bests. Building the input
 * tables is not timed on either side. Exit code 1 when a structure differs.
 */
@Command(name = "k2", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = "Time the in-house K2 against Weka's K2 on qualified data; check identical structures.")
public final class BenchK2Command implements Callable<Integer> {
    @Option(names = "--rows", split = ",", paramLabel = "N,…", description = "Data set sizes (default: ${DEFAULT-VALUE}).",
            defaultValue = "100000,1000000")
    int[] sizes;

    @Option(names = "--max-parents", paramLabel = "U", description = "K2's u (default: ${DEFAULT-VALUE}).", defaultValue = "3")
    int maxParents;

    @Option(names = "--q-states", paramLabel = "N", description = "Values of Q, a multiple of 5 (default: ${DEFAULT-VALUE}).",
            defaultValue = "20")
    int qStates;

    @Option(names = "--seed", paramLabel = "N", description = "Seed of the synthetic data (default: ${DEFAULT-VALUE}).", defaultValue = "1")
    long seed;

    @Option(names = "--repeat", paramLabel = "N",
            description = "Timed runs of every path on both sides per size (default: ${DEFAULT-VALUE}).",
            defaultValue = "3")
    int repeats;

    @Option(names = "--warmups", paramLabel = "N", description = "Untimed runs of every path on both sides first, "
            + "on 20,000 rows (default: ${DEFAULT-VALUE}).", defaultValue = "3")
    int warmups;

    @picocli.CommandLine.Parameters(index = "0", arity = "0..1", paramLabel = "SCENARIO",
            description = "Use the qualified data (Q_t, bound sensors, Q_t1, …; all actions) of this scenario's "
                    + "exploration instead of synthetic data.")
    String scenario;

    @picocli.CommandLine.Spec
    picocli.CommandLine.Model.CommandSpec spec;

    /** The data of one size: synthetic, or the pipeline's qualified data of a scenario. */
    private DiscreteDataset data(int rows, SplittableRandom rng) {
        if (scenario == null) {
            return SyntheticQualifiedData.generate(rows, qStates, rng);
        }
        io.github.qualmdp.scenario.Scenario sc = io.github.qualmdp.scenario.Scenarios.load(scenario);
        io.github.qualmdp.sim.World world = new io.github.qualmdp.sim.World(sc);
        io.github.qualmdp.data.TransitionDataset log = io.github.qualmdp.sim.Explorer.explore(world, rows,
                sc.exploration().episodeLength(), sc.exploration().seed(), null);
        io.github.qualmdp.qtree.RewardTree rt = io.github.qualmdp.qtree.RewardTree.learn(log, List.of(),
                io.github.qualmdp.qtree.RewardTree.DEFAULT_MAX_CLASSES, io.github.qualmdp.qtree.J48Options.DEFAULTS);
        return io.github.qualmdp.qtree.Abstraction.build(log, rt.qtree(), List.of()).qualify(log).temporal();
    }

    @Override
    public Integer call() throws Exception {
        PrintWriter out = spec.commandLine().getOut();
        if (repeats < 1 || warmups < 0) {
            throw new picocli.CommandLine.ParameterException(spec.commandLine(),
                    "--repeat must be >= 1 and --warmups >= 0");
        }
        WekaSupport.init();
        SplittableRandom root = new SplittableRandom(seed);
        K2Options options = new K2Options(null, maxParents, new Score.Dirichlet(0.5));
        CptPrior prior = new CptPrior(0.5, CptPrior.Support.ALL, CptPrior.Unseen.MARGINAL);
        // the same untimed warm-up runs of every measured path on both sides (JIT), on small data
        DiscreteDataset warm = SyntheticQualifiedData.generate(20_000, qStates, new SplittableRandom(seed + 7));
        weka.core.Instances warmInst = instances(warm);
        for (int i = 0; i < warmups; i++) {
            ours(warm, options, prior);
            wekaSearch(warmInst, maxParents);
            buildWeka(warmInst, maxParents);
        }
        out.printf("K2, u = %d, BAYES score alpha = 0.5, %s, slices t and t+1%n", maxParents,
                scenario == null ? "synthetic: Q of " + qStates + " values, 2 bound variables of 3"
                        : "qualified data of scenario " + scenario);
        out.printf("%d warm-up runs and %d timed runs of each path on both sides, alternated; ms, best (median)."
                + " Weka's build = buildClassifier: copies of the data, a missing-values filter, search, CPTs%n",
                warmups, repeats);
        out.printf("%10s %20s %20s %8s  %20s %20s %8s  %20s %8s  %s%n", "rows", "ours search", "Weka search", "ratio",
                "ours search+CPT", "Weka search+CPT", "ratio", "Weka build", "ratio", "structures");
        out.flush();
        boolean allSame = true;
        for (int rows : sizes) {
            DiscreteDataset data = data(rows, root.split());
            weka.core.Instances inst = instances(data);
            double[] oursSearch = new double[repeats];
            double[] oursTotal = new double[repeats];
            double[] wekaSearch = new double[repeats];
            double[] wekaTotal = new double[repeats];
            double[] wekaBuild = new double[repeats];
            Structure s = null;
            weka.classifiers.bayes.BayesNet net = null;
            weka.classifiers.bayes.BayesNet searched = null;
            for (int rep = 0; rep < repeats; rep++) {
                long t0 = System.nanoTime();
                s = K2.search(data, options);
                long t1 = System.nanoTime();
                for (int v = 0; v < data.width(); v++) {
                    CptEstimator.estimate(data, v, s.parentsOf(v), prior, -1);
                }
                long t2 = System.nanoTime();
                oursSearch[rep] = (t1 - t0) / 1e6;
                oursTotal[rep] = (t2 - t0) / 1e6;
                WekaRun w = wekaSearch(inst, maxParents);
                wekaSearch[rep] = w.searchMs();
                wekaTotal[rep] = w.totalMs();
                searched = w.net();
                long w0 = System.nanoTime();
                net = buildWeka(inst, maxParents);
                wekaBuild[rep] = (System.nanoTime() - w0) / 1e6;
            }
            StringBuilder diff = new StringBuilder();
            boolean same = sameParents(data, s, net, "build", diff) & sameParents(data, s, searched, "search", diff);
            allSame &= same;
            out.printf("%10d %20s %20s %7.1fx  %20s %20s %7.1fx  %20s %7.1fx  %s%n", rows, cell(oursSearch),
                    cell(wekaSearch), best(wekaSearch) / best(oursSearch), cell(oursTotal), cell(wekaTotal),
                    best(wekaTotal) / best(oursTotal), cell(wekaBuild), best(wekaBuild) / best(oursTotal),
                    same ? "identical" : "DIFFERENT" + diff);
            out.printf("%10s parents: %s%n", "", describe(data, s));
            out.flush();
        }
        return allSame ? 0 : 1;
    }

    /** Whether {@code net}'s parent sets are ours; differences appended to {@code diff}. */
    private static boolean sameParents(DiscreteDataset data, Structure s, weka.classifiers.bayes.BayesNet net,
                                       String which, StringBuilder diff) {
        boolean same = true;
        for (int v = 0; v < data.width(); v++) {
            var ps = net.getParentSet(v);
            int[] w = new int[ps.getNrOfParents()];
            for (int i = 0; i < w.length; i++) {
                w[i] = ps.getParent(i);
            }
            if (!Arrays.equals(w, s.parentsOf(v))) {
                same = false;
                diff.append(" ").append(data.variable(v).name()).append(": ours ").append(Arrays.toString(s.parentsOf(v)))
                        .append(" Weka ").append(which).append(" ").append(Arrays.toString(w));
            }
        }
        return same;
    }

    private static double best(double[] ms) {
        return Arrays.stream(ms).min().orElseThrow();
    }

    private static String cell(double[] ms) {
        double[] m = ms.clone();
        Arrays.sort(m);
        return String.format(java.util.Locale.ROOT, "%.1f (%.1f)", m[0], m[m.length / 2]);
    }

    private static void ours(DiscreteDataset data, K2Options options, CptPrior prior) {
        Structure s = K2.search(data, options);
        for (int v = 0; v < data.width(); v++) {
            CptEstimator.estimate(data, v, s.parentsOf(v), prior, -1);
        }
    }

    /** A Weka network and the ms of its search alone and of search + CPTs. */
    private record WekaRun(weka.classifiers.bayes.BayesNet net, double searchMs, double totalMs) {
    }

    /**
     * Weka's search alone and search + CPTs on the data as given (no copy, no filter):
     * {@code BayesNet.initStructure}, then {@code buildStructure} (timed: the K2 search) and
     * {@code estimateCPTs} (SimpleEstimator), the steps {@code buildClassifier} takes after preparing
     * its copies.
     */
    private static WekaRun wekaSearch(weka.core.Instances inst, int u) throws Exception {
        weka.classifiers.bayes.BayesNet net = configured(u);
        net.m_Instances = inst;
        net.initStructure();
        long t0 = System.nanoTime();
        net.buildStructure();
        long t1 = System.nanoTime();
        net.estimateCPTs();
        long t2 = System.nanoTime();
        return new WekaRun(net, (t1 - t0) / 1e6, (t2 - t0) / 1e6);
    }

    private static weka.classifiers.bayes.BayesNet configured(int u) throws Exception {
        weka.classifiers.bayes.BayesNet net = new weka.classifiers.bayes.BayesNet();
        weka.classifiers.bayes.net.search.local.K2 k2 = new weka.classifiers.bayes.net.search.local.K2();
        k2.setOptions(new String[] {"-N", "-P", Integer.toString(u)});
        net.setSearchAlgorithm(k2);
        net.setEstimator(new weka.classifiers.bayes.net.estimate.SimpleEstimator());
        return net;
    }

    private static weka.classifiers.bayes.BayesNet buildWeka(weka.core.Instances inst, int u) throws Exception {
        weka.classifiers.bayes.BayesNet net = configured(u);
        net.buildClassifier(inst);
        return net;
    }

    /** Weka's view of the data, attributes in the natural order, class index 0 (Q_t first in both orderings). */
    private static weka.core.Instances instances(DiscreteDataset data) {
        ArrayList<weka.core.Attribute> atts = new ArrayList<>();
        for (DiscreteVariable v : data.variables()) {
            atts.add(new weka.core.Attribute(v.name(), new ArrayList<>(v.values())));
        }
        weka.core.Instances inst = new weka.core.Instances("synthetic", atts, data.rows());
        for (int row = 0; row < data.rows(); row++) {
            double[] vals = new double[data.width()];
            for (int v = 0; v < data.width(); v++) {
                vals[v] = data.column(v)[row];
            }
            inst.add(new weka.core.DenseInstance(1.0, vals));
        }
        inst.setClassIndex(0);
        return inst;
    }

    private static String describe(DiscreteDataset data, Structure s) {
        List<String> parts = new ArrayList<>();
        for (int v = 0; v < data.width(); v++) {
            int[] p = s.parentsOf(v);
            if (p.length > 0) {
                List<String> names = new ArrayList<>();
                for (int x : p) {
                    names.add(data.variable(x).name());
                }
                parts.add(data.variable(v).name() + " <- " + String.join(",", names));
            }
        }
        return String.join("; ", parts);
    }
}
