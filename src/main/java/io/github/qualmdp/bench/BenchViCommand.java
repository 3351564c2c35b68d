package io.github.qualmdp.bench;

import io.github.qualmdp.bn.Cpt;
import io.github.qualmdp.bn.Dbn;
import io.github.qualmdp.cli.VersionProvider;
import io.github.qualmdp.data.DiscreteVariable;
import io.github.qualmdp.files.Json;
import io.github.qualmdp.mdp.FactoredMdp;
import io.github.qualmdp.mdp.FlatMdp;
import io.github.qualmdp.mdp.PolicyIteration;
import io.github.qualmdp.mdp.Solution;
import io.github.qualmdp.mdp.Solver;
import io.github.qualmdp.mdp.Sweep;
import io.github.qualmdp.mdp.ValueIteration;
import io.github.qualmdp.mdp.ValueIterationOptions;

import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.mdp.CsrFiles;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.SplittableRandom;
import java.util.concurrent.Callable;


import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code BenchMain vi}: (a) value iteration on an N×N grid (default 1000×1000: 1M states, 4
 * actions, move 0.8 along the action and 0.1 along each perpendicular, walls keep the robot in
 * place) built through {@link FlatMdp#builder}: seconds per Jacobi sweep (mean over the sweeps to
 * converge, best of {@code --rounds}) at each thread count, beside the memory-bandwidth bound (the
 * bytes a sweep must touch over the read bandwidth measured in the same run by {@link ReadProbe}
 * and, when given, the C probe {@code ../shared/peers/stream.c}) and, when given, the C CSR kernel
 * {@code ../shared/peers/csr_vi.c} run on the same matrix ({@link CsrFiles}) with the same γ, stop
 * threshold and threads, alternated with the Java solves, its values compared with ours; (b) median
 * solve time, build included, of a 20-state and a 400-state factored model of the pipeline's kind.
 * The C programs are not part of the build: compile them and pass their paths
 * ({@code scripts/bench-peers.sh} does both).
 */
@Command(name = "vi", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = "Value iteration speed: a large grid against the memory-bandwidth bound and the C reference "
                + "kernels (when given), and the pipeline's small models.")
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

    @Option(names = "--threads", split = ",", paramLabel = "N,…", defaultValue = "1,2",
            description = "Thread counts of the grid's sweeps and of the bandwidth probes (default: ${DEFAULT-VALUE}).")
    int[] threadCounts;

    @Option(names = "--probe-mb", paramLabel = "MIB", defaultValue = "800",
            description = "Array size of the bandwidth probe in MiB, well past every cache (default: ${DEFAULT-VALUE}; "
                    + "at most a third of the heap).")
    int probeMb;

    @Option(names = "--probe-passes", paramLabel = "N", defaultValue = "8", description = "Passes of each bandwidth probe (default: ${DEFAULT-VALUE}).")
    int probePasses;

    @Option(names = "--export-csr", paramLabel = "DIR",
            description = "Write the grid's matrix into DIR in the reference kernels' format (indptr.i32, indices.i32, "
                    + "data.f64, R.f64).")
    Path exportCsr;

    @Option(names = "--peer-stream", paramLabel = "EXE",
            description = "A compiled ../shared/peers/stream.c, run beside the Java probe with the same array and threads.")
    Path peerStream;

    @Option(names = "--peer-csr", paramLabel = "EXE",
            description = "A compiled ../shared/peers/csr_vi.c, run on the grid's exported matrix with the same gamma, "
                    + "stop threshold and threads.")
    Path peerCsr;

    @Option(names = "--rounds", paramLabel = "N", defaultValue = "3",
            description = "Solves of the grid per thread count, Java and the C kernel alternated; the best of each is "
                    + "compared (default: ${DEFAULT-VALUE}).")
    int rounds;

    @Option(names = "--force", description = "Overwrite the files of --export-csr.")
    boolean force;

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
        if (probeMb < 1 || probePasses < 1 || rounds < 1 || threadCounts.length == 0 || Arrays.stream(threadCounts).anyMatch(t -> t < 1)) {
            throw new picocli.CommandLine.ParameterException(spec.commandLine(),
                    "--probe-mb, --probe-passes, --rounds and every --threads must be >= 1");
        }
        if (exportCsr != null) {
            CsrFiles.checkWritable(exportCsr, force); // before the minutes of building and probing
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
        out.flush();
        double[] readBest = bandwidth(out);
        Path dir = exportCsr;
        boolean temporary = false;
        if (dir == null && peerCsr != null) {
            dir = Files.createTempDirectory("qualmdp-csr");
            temporary = true;
        }
        if (dir != null) {
            CsrFiles.write(g, dir, force || temporary);
            out.printf("    CSR of the grid written to %s (indptr.i32, indices.i32, data.f64, R.f64)%n", dir);
        }
        try {
            double[] sec = new double[threadCounts.length];
            Solution[] sols = new Solution[threadCounts.length];
            for (int i = 0; i < threadCounts.length; i++) {
                int threads = threadCounts[i];
                ValueIterationOptions o = base.withThreads(threads);
                ValueIteration.solve(g, o.withMaxIterations(5)); // warm-up
                double[] java = new double[rounds];
                double[] c = new double[rounds];
                for (int r = 0; r < rounds; r++) {
                    List<Long> sweeps = new ArrayList<>();
                    Solution s = ValueIteration.solve(g, o, (it, res, ns) -> sweeps.add(ns));
                    sols[i] = s;
                    java[r] = s.nanos() / 1e9 / s.iterations();
                    double bound = readBest[i] > 0 ? bytes / readBest[i] : Double.NaN;
                    out.printf("    Java, %d thread%s, round %d: %.2f ms per sweep (mean of %d to converge; median %.2f ms),"
                                    + " residual %.3g, %.2f s total; sweep/bound = %.2fx%n", threads, threads == 1 ? " " : "s",
                            r + 1, java[r] * 1e3, s.iterations(), median(sweeps) / 1e6, s.residual(), s.nanos() / 1e9,
                            java[r] / bound);
                    if (peerCsr != null) {
                        c[r] = peerRound(out, g, dir, threads, r, s, base);
                    }
                    out.flush();
                }
                sec[i] = Arrays.stream(java).min().orElseThrow();
                if (peerCsr != null) {
                    double cBest = Arrays.stream(c).min().orElseThrow();
                    out.printf("    => %d thread%s: Java %.2f ms, C %.2f ms per sweep (best of %d rounds each, alternated):"
                                    + " Java/C = %.2fx%n", threads, threads == 1 ? " " : "s", sec[i] * 1e3, cBest * 1e3,
                            rounds, sec[i] / cBest);
                }
            }
            for (int i = 1; i < threadCounts.length; i++) {
                out.printf("    %d threads vs %d: %.2fx faster; same values and policy: %b%n", threadCounts[i],
                        threadCounts[0], sec[0] / sec[i], Arrays.equals(sols[0].values(), sols[i].values())
                                && Arrays.equals(sols[0].policy(), sols[i].policy()));
            }
            Solution gs = ValueIteration.solve(g, base.withSweep(Sweep.GAUSS_SEIDEL));
            out.printf("    Gauss-Seidel (1 thread): %d sweeps, %.2f s total, max |V_gs - V_jacobi| = %.3g%n",
                    gs.iterations(), gs.nanos() / 1e9, maxDiff(gs.values(), sols[0].values()));
        } finally {
            if (temporary) {
                for (String f : List.of("indptr.i32", "indices.i32", "data.f64", "R.f64", "V_f64.f64")) {
                    Files.deleteIfExists(dir.resolve(f));
                }
                Files.deleteIfExists(dir);
            }
        }
    }

    /**
     * One round of the C peer on the grid's CSR in {@code dir} with {@code threads} threads: prints its
     * time per sweep and how far its values are from Java's solution {@code s}; returns its seconds
     * per sweep.
     */
    private double peerRound(PrintWriter out, FlatMdp g, Path dir, int threads, int r, Solution s,
                             ValueIterationOptions base) throws Exception {
        Map<String, Object> m = peer(peerCsr, threads, dir.toString(), Integer.toString(g.stateCount()),
                "f64", Double.toString(base.stopThreshold()), Double.toString(base.gamma()));
        double c = number(m, "s_per_sweep");
        Path vf = dir.resolve("V_f64.f64");
        String agree = "no values written";
        if (Files.isRegularFile(vf)) {
            double[] cv = CsrFiles.readDoubles(vf);
            agree = cv.length == g.stateCount() ? String.format(Locale.ROOT, "max |V_java - V_c| = %.3g",
                    maxDiff(cv, s.values())) : "values of another size";
        }
        out.printf("    C CSR,  %d thread%s, round %d: %.2f ms per sweep (mean of %d); %s%n", threads,
                threads == 1 ? " " : "s", r + 1, c * 1e3, (long) number(m, "sweeps"), agree);
        return c;
    }

    /**
     * The read bandwidth of this machine, Java beside the C probe when given: best and median
     * GB/s of summing a {@code --probe-mb} array, one sequential stream per thread and four
     * interleaved streams per thread. Returns the best read figure (bytes/s) per entry of
     * {@code --threads}: the C probe's when it ran, else the Java one.
     */
    private double[] bandwidth(PrintWriter out) throws Exception {
        long want = (long) probeMb << 20;
        long cap = Runtime.getRuntime().maxMemory() / 3;
        int n = (int) Math.min(Integer.MAX_VALUE - 8, Math.min(want, cap) / 8);
        long[] a = new long[n];
        Arrays.fill(a, 1L);
        out.printf("    read bandwidth, summing %.0f MB (GB/s, best / median of %d passes):%n", 8.0 * n / 1e6,
                probePasses);
        double[] best = new double[threadCounts.length];
        for (int i = 0; i < threadCounts.length; i++) {
            int t = threadCounts[i];
            double[] one = ReadProbe.measure(a, t, 1, probePasses);
            double[] four = ReadProbe.measure(a, t, 4, probePasses);
            String c = "";
            best[i] = Math.max(one[0], four[0]);
            if (peerStream != null) {
                Map<String, Object> m = peer(peerStream, t, Integer.toString(n), Integer.toString(probePasses));
                double cb = number(m, "read_best");
                c = String.format(Locale.ROOT, "; C probe %.2f / %.2f (Java 4 streams / C = %.2f)", cb,
                        number(m, "read_med"), four[0] / 1e9 / cb);
                best[i] = cb * 1e9;
            }
            out.printf(Locale.ROOT, "      %d thread%s: Java 1 stream %.2f / %.2f, Java 4 streams %.2f / %.2f%s%n", t,
                    t == 1 ? " " : "s", one[0] / 1e9, one[1] / 1e9, four[0] / 1e9, four[1] / 1e9, c);
            out.flush();
        }
        return best;
    }

    /** Runs a peer program with OMP_NUM_THREADS = {@code threads}; its last output line parsed as JSON. */
    private Map<String, Object> peer(Path exe, int threads, String... args) throws IOException, InterruptedException {
        List<String> cmd = new ArrayList<>();
        cmd.add(exe.toString());
        cmd.addAll(List.of(args));
        ProcessBuilder pb = new ProcessBuilder(cmd).redirectErrorStream(true);
        pb.environment().put("OMP_NUM_THREADS", Integer.toString(threads));
        Process p;
        try {
            p = pb.start();
        } catch (IOException e) {
            throw new InvalidInputException(exe + ": cannot run (" + e.getMessage() + "); expected a compiled peer program");
        }
        String text = new String(p.getInputStream().readAllBytes(), java.nio.charset.StandardCharsets.UTF_8);
        int rc = p.waitFor();
        String[] lines = text.strip().split("\\R");
        String last = lines[lines.length - 1];
        if (rc != 0 || !last.startsWith("{")) {
            throw new InvalidInputException(exe + ": exit " + rc + ", expected one JSON line, got: " + last);
        }
        @SuppressWarnings("unchecked")
        Map<String, Object> m = Json.MAPPER.readValue(last, Map.class);
        return m;
    }

    private static double number(Map<String, Object> m, String key) {
        Object v = m.get(key);
        if (!(v instanceof Number num)) {
            throw new InvalidInputException("peer output: expected a number for \"" + key + "\", got " + v);
        }
        return num.doubleValue();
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
        List<SolverRun> runs = List.of(
                new SolverRun("flat VI (fromFactored + Jacobi)", Solver.VALUE_ITERATION, base),
                new SolverRun("flat VI (fromFactored + Gauss-Seidel)", Solver.VALUE_ITERATION,
                        base.withSweep(Sweep.GAUSS_SEIDEL)),
                new SolverRun("factored VI (Jacobi)", Solver.FACTORED_VALUE_ITERATION, base),
                new SolverRun("policy iteration (fromFactored + PI)", Solver.POLICY_ITERATION, base));
        for (SolverRun run : runs) {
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
                s = run.solver().solve(mm, run.options());
                if (rep >= 0) {
                    ns[rep] = System.nanoTime() - t0;
                    done = rep + 1;
                }
            }
            long[] m2 = Arrays.copyOf(ns, done);
            Arrays.sort(m2);
            out.printf("    %-40s %9.1f us median of %4d  (%d iterations, max |V - V_pi| = %.2g)%n", run.label(),
                    m2[m2.length / 2] / 1e3, done, s.iterations(), maxDiff(s.values(), ref.values()));
        }
    }

    /** One row of the small-model table: its label, the solver and the options it runs with. */
    private record SolverRun(String label, Solver solver, ValueIterationOptions options) {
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
