package io.github.qualmdp.dev;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.eval.Evaluator;
import io.github.qualmdp.eval.Oracle;
import io.github.qualmdp.eval.Returns;
import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.refine.RefineOptions;
import io.github.qualmdp.refine.Refiner;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.stream.Stream;

/** Dev harness: scores refinement variants against the grid on many worlds, sharing data and oracles. */
public final class Tune {
    static final Map<String, Variants.V> VARIANTS = new LinkedHashMap<>();

    static {
        VARIANTS.put("paper", c -> c.q());
        VARIANTS.put("old", c -> Refiner.refine(c.q(), c.data(), RefineOptions.defaults()).model());
        Variants.register(VARIANTS);
    }

    public static void main(String[] args) throws Exception {
        List<String> worlds = new ArrayList<>();
        List<Long> seeds = new ArrayList<>();
        List<String> variants = new ArrayList<>(List.of("old"));
        Integer transitions = null;
        Path cache = Path.of("/tmp/tune-oracles");
        boolean seedIsWorld = false;
        Path png = null;
        for (int i = 0; i < args.length; i++) {
            switch (args[i]) {
                case "--seeds" -> {
                    seeds.clear();
                    for (String s : args[++i].split(",")) {
                        seeds.add(Long.parseLong(s));
                    }
                }
                case "--world-seed" -> seedIsWorld = true;
                case "--variants" -> variants = List.of(args[++i].split(","));
                case "--transitions" -> transitions = Integer.parseInt(args[++i]);
                case "--cache" -> cache = Path.of(args[++i]);
                case "--png" -> png = Path.of(args[++i]);
                default -> {
                    Path p = Path.of(args[i]);
                    if (Files.isDirectory(p)) {
                        try (Stream<Path> s = Files.list(p)) {
                            s.filter(f -> f.toString().endsWith(".json")).sorted().forEach(f -> worlds.add(f.toString()));
                        }
                    } else {
                        worlds.add(args[i]);
                    }
                }
            }
        }
        if (seeds.isEmpty()) {
            seeds.add(1L);
        }
        Files.createDirectories(cache);
        Map<String, double[]> sum = new LinkedHashMap<>();
        List<String> cols = new ArrayList<>(List.of("grid"));
        cols.addAll(variants);
        for (String c : cols) {
            sum.put(c, new double[6]); // score, diff vs grid, below grid-0.05, states, count, solve ratio
        }
        System.out.println("world,seed,model,score,qstates,states,solve_ms,refine_ms");
        for (String wname : worlds) {
            Scenario s = Scenarios.load(wname);
            World world = new World(s);
            List<Long> ss = seedIsWorld ? List.of(s.exploration().seed()) : seeds;
            for (long seed : ss) {
                int n = transitions != null ? transitions : s.exploration().transitions();
                TransitionDataset data = Explorer.explore(world, n, s.exploration().episodeLength(), seed, x -> { });
                LearnOptions lo = LearnOptions.defaults(s.discount());
                LearnedModel q = Learner.qualitative(data, lo);
                LearnedModel g = Learner.grid(data, 0.5, lo);
                Oracle oracle = io.github.qualmdp.eval.OracleCache.solve(s, world, s.discount(), Oracle.Options.defaults(s),
                        cache.resolve(s.name().replaceAll("[^A-Za-z0-9._-]", "_") + ".bin"), true);
                Evaluator ev = new Evaluator(world, s.discount(), Evaluator.Options.defaults());
                double jo = ev.evaluate(oracle).mean();
                double jr = ev.evaluateRandom().mean();
                double gs = Returns.normalizedScore(ev.evaluate(g::act).mean(), jr, jo);
                double gsolve = solveMs(g);
                row(s.name(), seed, "grid", gs, g, gsolve, 0);
                acc(sum.get("grid"), gs, gs, g.states(), 1);
                for (String v : variants) {
                    long t0 = System.nanoTime();
                    LearnedModel m = VARIANTS.get(v).apply(new Variants.Ctx(data, q, g, oracle));
                    long rms = (System.nanoTime() - t0) / 1_000_000;
                    double sc = Returns.normalizedScore(ev.evaluate(m::act).mean(), jr, jo);
                    double solve = solveMs(m);
                    row(s.name(), seed, v, sc, m, solve, rms);
                    if (png != null) {
                        Files.createDirectories(png);
                        io.github.qualmdp.learn.ModelView mv = new io.github.qualmdp.learn.ModelView("refined", m.policy(),
                                m.solution().values(), List.of());
                        io.github.qualmdp.chart.RunData rd = new io.github.qualmdp.chart.RunData(png, s, world, mv, null, mv, oracle);
                        String f = s.name() + "-" + seed + "-" + v;
                        io.github.qualmdp.chart.Figures.writePng(io.github.qualmdp.chart.AreaCharts.policy(rd, mv,
                                f + String.format(Locale.ROOT, " %.3f", sc)).createBufferedImage(900, 900), png.resolve(f + ".png"));
                    }
                    acc(sum.get(v), sc, gs, m.states(), gsolve / solve);
                }
                System.out.flush();
            }
        }
        System.out.println();
        System.out.println("model      mean     diff   below5%  states  solveRatio(mean)");
        for (var e : sum.entrySet()) {
            double[] a = e.getValue();
            double k = a[4];
            System.out.printf(Locale.ROOT, "%-9s %.4f  %+.4f  %5.1f%%  %6.0f  %5.2f%n", e.getKey(), a[0] / k, a[1] / k,
                    100 * a[2] / k, a[3] / k, a[5] / k);
        }
    }

    private static void acc(double[] a, double sc, double gs, int states, double ratio) {
        a[0] += sc;
        a[1] += sc - gs;
        a[2] += sc < gs - 0.05 ? 1 : 0;
        a[3] += states;
        a[4] += 1;
        a[5] += ratio;
    }

    private static double solveMs(LearnedModel m) {
        Learner.timeSolve(m);
        long best = Long.MAX_VALUE;
        for (int i = 0; i < 3; i++) {
            best = Math.min(best, Learner.timeSolve(m));
        }
        return best / 1e6;
    }

    private static void row(String w, long seed, String model, double score, LearnedModel m, double solve, long rms) {
        System.out.printf(Locale.ROOT, "%s,%d,%s,%.4f,%d,%d,%.3f,%d%n", w, seed, model, score, m.qStates(), m.states(),
                solve, rms);
    }
}
