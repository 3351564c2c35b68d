package io.github.qualmdp.bench;

import io.github.qualmdp.cli.ScenarioFlags;
import io.github.qualmdp.cli.VersionProvider;
import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.qtree.Abstraction;
import io.github.qualmdp.qtree.J48Options;
import io.github.qualmdp.qtree.QTree;
import io.github.qualmdp.qtree.QualifiedDataset;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.RewardTree;
import io.github.qualmdp.scenario.Area;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

import java.io.PrintWriter;
import java.lang.management.ManagementFactory;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.util.List;
import java.util.SplittableRandom;
import java.util.concurrent.Callable;
import java.util.function.Supplier;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code BenchMain qtree}: time and peak heap of making the log, J48 (step 1), the Q-tree
 * conversion with its statistics (step 2) and qualification (steps 3–6). The log comes from the
 * simulator's random exploration of a scenario (its SCENARIO, the scenario's episode length,
 * {@code --seed} or the scenario's exploration seed; the Q-tree's domain is the scenario's area),
 * or with {@code --synthetic} from a simple generator of the robot world's shape (independent
 * uniform positions, a goal and a pit; domain from the data).
 * Peak heap is the sum over heap memory pools of their peak usage, reset before each stage.
 */
@Command(name = "qtree", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = "Times exploration, J48, the Q-tree and qualification on a large log; prints peak heap.")
public final class BenchQtreeCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Option(names = "--transitions", paramLabel = "N", description = "Log size (default: ${DEFAULT-VALUE}).")
    int transitions = 1_000_000;

    @Option(names = "--seed", paramLabel = "N",
            description = "Random seed (default: the scenario's exploration seed; 1 with --synthetic).")
    Long seed;

    @picocli.CommandLine.Parameters(index = "0", arity = "0..1", paramLabel = "SCENARIO",
            description = ScenarioFlags.SCENARIO + ", explored (default: ${DEFAULT-VALUE}).")
    String scenario = Scenarios.DEFAULT;

    @Option(names = "--synthetic", description = "Use the synthetic generator instead of the simulator.")
    boolean synthetic;

    @Override
    public Integer call() {
        PrintWriter out = spec.commandLine().getOut();
        if (transitions <= 0) {
            throw new InvalidInputException("--transitions must be > 0, got " + transitions);
        }
        TransitionDataset data;
        Box domain;
        if (synthetic) {
            long s = seed == null ? 1 : seed;
            out.printf("bench qtree: %,d synthetic transitions, seed %d, J48 %s, max heap %d MB%n",
                    transitions, s, J48Options.DEFAULTS.wekaOptions(), Runtime.getRuntime().maxMemory() >> 20);
            data = stage(out, "generate log", () -> log(transitions, s));
            domain = null;
        } else {
            Scenario sc = Scenarios.load(scenario);
            long s = seed == null ? sc.exploration().seed() : seed;
            out.printf("bench qtree: %,d transitions explored in %s, seed %d, J48 %s, max heap %d MB%n",
                    transitions, sc.name(), s, J48Options.DEFAULTS.wekaOptions(), Runtime.getRuntime().maxMemory() >> 20);
            World world = new World(sc);
            data = stage(out, "explore (simulator)", () -> Explorer.explore(world, transitions,
                    sc.exploration().episodeLength(), s, null));
            Area a = sc.area();
            domain = Box.domain(new double[] {a.xMin(), a.yMin()}, new double[] {a.xMax(), a.yMax()});
        }
        RewardTree tree = stage(out, "J48 + Q-tree (step 1-2)", () -> RewardTree.learn(data, List.of("x", "y"),
                RewardTree.DEFAULT_MAX_CLASSES, J48Options.DEFAULTS, domain));
        QTree q = tree.qtree();
        QTree again = stage(out, "Q-tree statistics only", () -> q.withStatistics(data));
        out.printf("  Q-tree: %d q-states, depth %d (%s)%n", again.size(), again.depth(), again.equals(q) ? "same" : "differs");
        Abstraction abs = Abstraction.build(data, q, List.of());
        QualifiedDataset qd = stage(out, "qualify (steps 3-6)", () -> abs.qualify(data));
        stage(out, "split by action", qd::byAction);
        out.flush();
        return 0;
    }

    private static <T> T stage(PrintWriter out, String name, Supplier<T> work) {
        System.gc();
        List<MemoryPoolMXBean> pools = ManagementFactory.getMemoryPoolMXBeans().stream()
                .filter(p -> p.getType() == MemoryType.HEAP).toList();
        long before = pools.stream().mapToLong(p -> p.getUsage().getUsed()).sum();
        pools.forEach(MemoryPoolMXBean::resetPeakUsage);
        long t0 = System.nanoTime();
        T result = work.get();
        long ms = (System.nanoTime() - t0) / 1_000_000;
        long peak = pools.stream().mapToLong(p -> p.getPeakUsage().getUsed()).sum();
        out.printf("  %-28s %8d ms   peak heap %6d MB (%d MB live before)%n", name, ms, peak >> 20, before >> 20);
        out.flush();
        return result;
    }

    /** A robot-world-shaped log: reward 10 in [7, 9] x [6.5, 9], -5 in [2, 4] x [1, 3.5], else 0. */
    static TransitionDataset log(int n, long seed) {
        TransitionSchema schema = new TransitionSchema(List.of(StateVariable.numeric("x"), StateVariable.numeric("y"),
                StateVariable.nominal("boundX", List.of("low", "none", "high")),
                StateVariable.nominal("boundY", List.of("low", "none", "high"))), List.of("right", "left", "up", "down"));
        SplittableRandom rnd = new SplittableRandom(seed);
        TransitionDataset.Builder b = new TransitionDataset.Builder(schema, n);
        double[] t = new double[4];
        double[] t1 = new double[4];
        for (int i = 0; i < n; i++) {
            t[0] = rnd.nextDouble() * 10;
            t[1] = rnd.nextDouble() * 10;
            int a = rnd.nextInt(4);
            t1[0] = Math.max(0, Math.min(10, t[0] + (a == 0 ? 0.5 : a == 1 ? -0.5 : 0) + 0.05 * rnd.nextGaussian()));
            t1[1] = Math.max(0, Math.min(10, t[1] + (a == 2 ? 0.5 : a == 3 ? -0.5 : 0) + 0.05 * rnd.nextGaussian()));
            for (int k = 0; k < 2; k++) {
                t[2 + k] = t[k] < 0.5 ? 0 : t[k] > 9.5 ? 2 : 1;
                t1[2 + k] = t1[k] < 0.5 ? 0 : t1[k] > 9.5 ? 2 : 1;
            }
            double r = t[0] >= 7 && t[0] <= 9 && t[1] >= 6.5 && t[1] <= 9 ? 10
                    : t[0] >= 2 && t[0] <= 4 && t[1] >= 1 && t[1] <= 3.5 ? -5 : 0;
            b.add(t, a, t1, r);
        }
        return b.build();
    }
}
