package io.github.qualmdp.cli;

import io.github.qualmdp.bn.Cpt;
import io.github.qualmdp.bn.Dbn;
import io.github.qualmdp.data.DiscreteVariable;
import io.github.qualmdp.mdp.FactoredMdp;
import io.github.qualmdp.mdp.FactoredValueIteration;
import io.github.qualmdp.mdp.FlatMdp;
import io.github.qualmdp.mdp.PolicyIteration;
import io.github.qualmdp.mdp.Solution;
import io.github.qualmdp.mdp.Sweep;
import io.github.qualmdp.mdp.ValueIteration;
import io.github.qualmdp.mdp.ValueIterationOptions;

import java.io.PrintWriter;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;
import java.util.concurrent.Callable;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code qualmdp bench vi}: (a) value iteration on an N×N grid (default 1000×1000: 1M states, 4
 * actions, move 0.8 along the action and 0.1 along each perpendicular, walls keep the robot in
 * place) built through {@link FlatMdp#builder}: median seconds per Jacobi sweep at 1 and 2
 * threads, sweeps to converge, and the memory-bandwidth bound (the time to stream-read as many
 * bytes as a sweep must touch, measured in the same run) with the ratio of the two; (b) median
 * solve time, build included, of a 20-state and a 400-state factored model of the pipeline's kind.
 */
@Command(name = "vi", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = "Value iteration speed: a large grid against the memory-bandwidth bound, and the pipeline's small models.")
public final class BenchViCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Option(names = "--grid-side", paramLabel = "N", defaultValue = "1000", description = "Grid side N (N×N states; default: ${DEFAULT-VALUE}).")
    int side;

    @Option(names = "--repeat", paramLabel = "N", defaultValue = "1000",
            description = "Repetitions of each small-model solve (default: ${DEFAULT-VALUE}).")
    int repetitions;

    @Option(names = "--max-seconds", paramLabel = "S", defaultValue = "10",
            description = "Time cap of each small-model measurement; fewer repetitions are run past it (default: ${DEFAULT-VALUE}).")
    double maxSeconds;

    @Option(names = "--discount", paramLabel = "GAMMA", defaultValue = "0.9", description = "Discount factor in (0, 1) (default: ${DEFAULT-VALUE}).")
    double gamma;

    @Option(names = "--seed", paramLabel = "N", defaultValue = "1", description = "Seed of the small models (default: ${DEFAULT-VALUE}).")
    long seed;

    static final List<String> ACTIONS = List.of("right", "left", "up", "down");

    @Override
    public Integer call() throws Exception {
        PrintWriter out = spec.commandLine().getOut();
        if (side < 2 || (long) side * side > 50_000_000L) {
            throw new picocli.CommandLine.ParameterException(spec.commandLine(), "--grid-side must be in [2, 7071]: " + side);
        }
        if (repetitions < 1) {
            throw new picocli.CommandLine.ParameterException(spec.commandLine(), "--repeat must be >= 1");
        }
        ValueIterationOptions base = new ValueIterationOptions(gamma, 1e-6, 100_000, Sweep.JACOBI, 1);
        out.printf("bench vi: gamma %s, epsilon %s (stop at residual < %.3g), %d cores, max heap %d MiB%n",
                gamma, base.epsilon(), base.stopThreshold(), Runtime.getRuntime().availableProcessors(),
                Runtime.getRuntime().maxMemory() >> 20);
        grid(out, base);
        small(out, base, 20, 1);
        small(out, base, 100, 4);
        out.flush();
        return 0;
    }

    // ---------------------------------------------------------------- (a) the large grid

    /** The N×N grid: state = row·N + column; reward +10 in a goal square, −10 in a pit, else 0. */
    static FlatMdp buildGrid(int n) {
        long rows = (long) n * n * 4;
        FlatMdp.Builder b = FlatMdp.builder(n * n, ACTIONS, rows * 3);
        int[] dx = {1, -1, 0, 0};
        int[] dy = {0, 0, 1, -1};
        int[][] perp = {{2, 3}, {2, 3}, {0, 1}, {0, 1}};
        int[] succ = new int[3];
        double[] p = {0.8, 0.1, 0.1};
        int goal = Math.max(1, n / 50);
        for (int y = 0; y < n; y++) {
            for (int x = 0; x < n; x++) {
                int s = y * n + x;
                if (x >= n - goal && y >= n - goal) {
                    b.reward(s, 10);
                } else if (Math.abs(x - n / 2) <= goal && Math.abs(y - n / 2) <= goal) {
                    b.reward(s, -10);
                }
                for (int a = 0; a < 4; a++) {
                    succ[0] = move(n, x, y, dx[a], dy[a]);
                    succ[1] = move(n, x, y, dx[perp[a][0]], dy[perp[a][0]]);
                    succ[2] = move(n, x, y, dx[perp[a][1]], dy[perp[a][1]]);
                    b.addRow(s, a, succ, p);
                }
            }
        }
        return b.build();
    }

    private static int move(int n, int x, int y, int dx, int dy) {
        int nx = x + dx;
        int ny = y + dy;
        if (nx < 0 || nx >= n || ny < 0 || ny >= n) {
            return y * n + x;
        }
        return ny * n + nx;
    }

    private void grid(PrintWriter out, ValueIterationOptions base) throws Exception {
        long t0 = System.nanoTime();
        FlatMdp g = buildGrid(side);
        double buildS = (System.nanoTime() - t0) / 1e9;
        long nnz = g.nonZeros();
        long bytes = g.bytesPerSweep();
        out.printf("(a) grid %dx%d: %d states, 4 actions, %d non-zeros (%.3f per row), built in %.2f s%n",
                side, side, g.stateCount(), nnz, nnz / (4.0 * g.stateCount()), buildS);
        out.printf("    bytes a Jacobi sweep must touch: %d (%.1f MiB: row pointers, 12 B per non-zero, rewards, V read,"
                + " V' written)%n", bytes, bytes / 1048576.0);
        // streaming read of the same bytes: doubles (prob + rewards + V + V') and ints (colIdx + rowPtr)
        int dLen = (int) (nnz + 3L * g.stateCount());
        int iLen = (int) (nnz + 4L * g.stateCount() + 1);
        double[] dArr = new double[dLen];
        int[] iArr = new int[iLen];
        Arrays.fill(dArr, 1.0);
        Arrays.fill(iArr, 1);
        long streamBytes = 8L * dLen + 4L * iLen;
        double[] sec = new double[3];
        Solution[] sols = new Solution[3];
        for (int threads = 1; threads <= 2; threads++) {
            double bw = bandwidth(dArr, iArr, threads, streamBytes);
            double bound = bytes / bw;
            ValueIterationOptions o = base.withThreads(threads);
            List<Long> sweeps = new ArrayList<>();
            ValueIteration.solve(g, o.withMaxIterations(5)); // warm-up
            Solution s = ValueIteration.solve(g, o, (i, r, ns) -> sweeps.add(ns));
            sols[threads] = s;
            double med = median(sweeps) / 1e9;
            sec[threads] = med;
            out.printf("    %d thread%s: %.2f ms per sweep (median of %d), %d sweeps to converge (residual %.3g),"
                            + " %.2f s total%n", threads, threads == 1 ? " " : "s", med * 1e3, sweeps.size(),
                    s.iterations(), s.residual(), s.nanos() / 1e9);
            out.printf("              bandwidth %.2f GB/s (stream-summing %.1f MiB of double[] + int[]):"
                            + " bound %.2f ms per sweep, sweep/bound = %.2fx%n", bw / 1e9, streamBytes / 1048576.0,
                    bound * 1e3, med / bound);
        }
        out.printf("    2 threads vs 1: %.2fx faster; same values and policy: %b%n", sec[1] / sec[2],
                Arrays.equals(sols[1].values(), sols[2].values()) && Arrays.equals(sols[1].policy(), sols[2].policy()));
        Solution gs = ValueIteration.solve(g, base.withSweep(Sweep.GAUSS_SEIDEL));
        out.printf("    Gauss-Seidel (1 thread): %d sweeps, %.2f s total, max |V_gs - V_jacobi| = %.3g%n",
                gs.iterations(), gs.nanos() / 1e9, maxDiff(gs.values(), sols[1].values()));
    }

    /** Bytes per second of stream-summing both arrays, best of several passes, split over threads. */
    static double bandwidth(double[] d, int[] ints, int threads, long bytes) throws Exception {
        ExecutorService pool = threads > 1 ? Executors.newFixedThreadPool(threads - 1) : null;
        try {
            double best = Double.POSITIVE_INFINITY;
            double sink = 0;
            for (int rep = 0; rep < 12; rep++) {
                long t0 = System.nanoTime();
                List<Future<Double>> fs = new ArrayList<>();
                for (int c = 1; c < threads; c++) {
                    final int cc = c;
                    fs.add(pool.submit(() -> sumChunk(d, ints, cc, threads)));
                }
                double s = sumChunk(d, ints, 0, threads);
                for (Future<Double> f : fs) {
                    s += f.get();
                }
                long ns = System.nanoTime() - t0;
                sink += s;
                if (rep >= 2) {
                    best = Math.min(best, ns);
                }
            }
            if (sink == 42) {
                System.out.print("");
            }
            return bytes / (best / 1e9);
        } finally {
            if (pool != null) {
                pool.shutdownNow();
            }
        }
    }

    private static double sumChunk(double[] d, int[] ints, int chunk, int chunks) {
        int lo = (int) ((long) d.length * chunk / chunks);
        int hi = (int) ((long) d.length * (chunk + 1) / chunks);
        double a0 = 0;
        double a1 = 0;
        double a2 = 0;
        double a3 = 0;
        int i = lo;
        for (; i + 3 < hi; i += 4) {
            a0 += d[i];
            a1 += d[i + 1];
            a2 += d[i + 2];
            a3 += d[i + 3];
        }
        for (; i < hi; i++) {
            a0 += d[i];
        }
        int ilo = (int) ((long) ints.length * chunk / chunks);
        int ihi = (int) ((long) ints.length * (chunk + 1) / chunks);
        long si = 0;
        for (int j = ilo; j < ihi; j++) {
            si += ints[j];
        }
        return a0 + a1 + a2 + a3 + si;
    }

    // ---------------------------------------------------------------- (b) the pipeline's models

    /**
     * A model of the learned kind: Q with {@code q} values (a q-state moves to one of about 5
     * neighbouring q-states), and, when {@code bounds} > 1, two sensors of 2 values each whose t+1
     * value depends on its t value and on Q at t+1. Rewards per q-state.
     */
    static FactoredMdp pipelineModel(SplittableRandom rnd, int q, int bounds) {
        List<DiscreteVariable> factors = new ArrayList<>();
        factors.add(new DiscreteVariable("Q", names("q", q)));
        if (bounds > 1) {
            factors.add(new DiscreteVariable("boundX", names("b", 2)));
            factors.add(new DiscreteVariable("boundY", names("b", 2)));
        }
        int n = factors.size();
        List<DiscreteVariable> nodes = new ArrayList<>();
        for (DiscreteVariable f : factors) {
            nodes.add(f.renamed(f.name() + "_t"));
        }
        for (DiscreteVariable f : factors) {
            nodes.add(f.renamed(f.name() + "_t1"));
        }
        List<Dbn> dbns = new ArrayList<>();
        for (String action : ACTIONS) {
            List<Cpt> cpts = new ArrayList<>();
            double[] tq = new double[q * q];
            for (int from = 0; from < q; from++) {
                double sum = 0;
                for (int k = 0; k < 5; k++) {
                    int to = Math.floorMod(from + rnd.nextInt(7) - 3, q);
                    double w = rnd.nextDouble() + (k == 0 ? 2 : 0);
                    tq[from * q + to] += w;
                    sum += w;
                }
                for (int to = 0; to < q; to++) {
                    tq[from * q + to] /= sum;
                }
            }
            cpts.add(new Cpt(n, new int[] {0}, new int[] {q}, q, tq));
            for (int i = 1; i < n; i++) {
                double[] t = new double[2 * q * 2];
                for (int r = 0; r < 2 * q; r++) {
                    double p = rnd.nextDouble() < 0.5 ? 1.0 : rnd.nextDouble();
                    t[r * 2] = p;
                    t[r * 2 + 1] = 1 - p;
                }
                cpts.add(new Cpt(n + i, new int[] {i, n}, new int[] {2, q}, 2, t));
            }
            dbns.add(new Dbn(action, nodes, n, cpts));
        }
        double[] rq = new double[q];
        for (int i = 0; i < q; i++) {
            rq[i] = rnd.nextDouble() < 0.2 ? rnd.nextDouble() * 20 - 10 : 0;
        }
        return FactoredMdp.withFactorReward(factors, dbns, 0, rq);
    }

    private static List<String> names(String prefix, int k) {
        List<String> v = new ArrayList<>();
        for (int i = 0; i < k; i++) {
            v.add(prefix + i);
        }
        return v;
    }

    private void small(PrintWriter out, ValueIterationOptions base, int q, int bounds) {
        FactoredMdp m = pipelineModel(new SplittableRandom(seed), q, bounds);
        List<Dbn> dbns = m.dbns();
        List<DiscreteVariable> factors = m.factors();
        double[] rewards = m.rewards();
        FlatMdp f0 = FlatMdp.fromFactored(m);
        out.printf("(b) factored model, %d states (%s), 4 actions, %d non-zeros; up to %d solves each, build included:%n",
                m.stateCount(), bounds > 1 ? "Q " + q + " x boundX 2 x boundY 2" : "Q " + q, f0.nonZeros(),
                repetitions);
        Solution ref = PolicyIteration.solve(f0, base);
        String[] names = {"flat VI (fromFactored + Jacobi)", "flat VI (fromFactored + Gauss-Seidel)",
            "factored VI (Jacobi)", "policy iteration (fromFactored + PI)"};
        for (int which = 0; which < names.length; which++) {
            long[] ns = new long[repetitions];
            Solution s = null;
            int warm = Math.min(200, repetitions);
            long deadline = System.nanoTime() + (long) (maxSeconds * 1e9);
            int done = 0;
            for (int rep = -warm; rep < repetitions; rep++) {
                if (rep >= 1 && System.nanoTime() > deadline) {
                    break;
                }
                if (rep < 0 && System.nanoTime() > deadline - (long) (maxSeconds * 0.5e9)) {
                    rep = -1; // warm-up over half the budget: measure now
                }
                long t0 = System.nanoTime();
                FactoredMdp mm = new FactoredMdp(factors, dbns, rewards);
                s = switch (which) {
                    case 0 -> ValueIteration.solve(FlatMdp.fromFactored(mm), base);
                    case 1 -> ValueIteration.solve(FlatMdp.fromFactored(mm), base.withSweep(Sweep.GAUSS_SEIDEL));
                    case 2 -> FactoredValueIteration.solve(mm, base);
                    default -> PolicyIteration.solve(FlatMdp.fromFactored(mm), base);
                };
                if (rep >= 0) {
                    ns[rep] = System.nanoTime() - t0;
                    done = rep + 1;
                }
            }
            long[] m2 = Arrays.copyOf(ns, done);
            Arrays.sort(m2);
            out.printf("    %-40s %9.1f us median of %4d  (%d iterations, max |V - V_pi| = %.2g)%n", names[which],
                    m2[m2.length / 2] / 1e3, done, s.iterations(), maxDiff(s.values(), ref.values()));
        }
    }

    private static double median(List<Long> xs) {
        long[] a = xs.stream().mapToLong(Long::longValue).sorted().toArray();
        return a.length == 0 ? Double.NaN : a[a.length / 2];
    }

    private static double maxDiff(double[] a, double[] b) {
        double m = 0;
        for (int i = 0; i < a.length; i++) {
            m = Math.max(m, Math.abs(a[i] - b[i]));
        }
        return m;
    }
}
