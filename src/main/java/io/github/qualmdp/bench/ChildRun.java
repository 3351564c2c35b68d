package io.github.qualmdp.bench;

import io.github.qualmdp.cli.Main;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;

/**
 * A qualmdp command run in a child JVM and measured from outside: CPU time (user + system, every
 * thread of the JVM: the JIT compilers and the garbage collector included), wall time and peak
 * resident memory, through {@code /usr/bin/time} when it exists, else by polling the child's CPU
 * time (peak memory then unknown). What the benchmarks compare two builds by.
 */
public final class ChildRun {
    private static final Path TIME = Path.of("/usr/bin/time");

    /** One run: exit status, CPU and wall seconds, peak resident set (bytes, -1 when unknown), its output. */
    public record Result(int status, double cpuSeconds, double wallSeconds, long maxRssBytes, String out, String err) {
        String figures() {
            return String.format(Locale.ROOT, "cpu %6.2f s  wall %6.2f s  peak RSS %s  exit %d", cpuSeconds, wallSeconds,
                    maxRssBytes < 0 ? "?" : (maxRssBytes >> 20) + " MB", status);
        }
    }

    private ChildRun() {
    }

    /** {@code java [jvmArgs] -cp <this build> io.github.qualmdp.cli.Main args…}. */
    public static List<String> self(List<String> jvmArgs, List<String> args) {
        List<String> c = new ArrayList<>();
        c.add(javaBinary());
        c.addAll(jvmArgs);
        c.add("-cp");
        c.add(System.getProperty("java.class.path"));
        c.add(Main.class.getName());
        c.addAll(args);
        return c;
    }

    /** {@code java [jvmArgs] -jar jar args…}. */
    static List<String> jar(Path jar, List<String> jvmArgs, List<String> args) {
        List<String> c = new ArrayList<>();
        c.add(javaBinary());
        c.addAll(jvmArgs);
        c.add("-jar");
        c.add(jar.toString());
        c.addAll(args);
        return c;
    }

    private static String javaBinary() {
        return Path.of(System.getProperty("java.home"), "bin", "java").toString();
    }

    /** Runs {@code command} to its end, its output captured in files under {@code work}. */
    public static Result run(List<String> command, Path work) {
        try {
            Files.createDirectories(work);
            Path out = Files.createTempFile(work, "child-", ".out");
            Path err = Files.createTempFile(work, "child-", ".err");
            Path times = Files.createTempFile(work, "child-", ".time");
            try {
                boolean viaTime = Files.isExecutable(TIME);
                List<String> c = new ArrayList<>();
                if (viaTime) {
                    c.addAll(Arrays.asList(TIME.toString(), "-f", "%U %S %e %M", "-o", times.toString()));
                }
                c.addAll(command);
                ProcessBuilder pb = new ProcessBuilder(c).redirectOutput(out.toFile()).redirectError(err.toFile());
                pb.environment().remove("JAVA_TOOL_OPTIONS");
                long t0 = System.nanoTime();
                Process p = pb.start();
                double polled = 0;
                while (!p.waitFor(20, java.util.concurrent.TimeUnit.MILLISECONDS)) {
                    polled = p.toHandle().info().totalCpuDuration().map(Duration::toNanos).orElse(0L) / 1e9;
                }
                double wall = (System.nanoTime() - t0) / 1e9;
                int status = p.exitValue();
                double cpu = polled;
                long rss = -1;
                if (viaTime) {
                    List<String> lines = Files.readAllLines(times, StandardCharsets.UTF_8);
                    String last = lines.isEmpty() ? "" : lines.get(lines.size() - 1).trim();
                    String[] f = last.split("\\s+");
                    if (f.length == 4) {
                        cpu = Double.parseDouble(f[0]) + Double.parseDouble(f[1]);
                        wall = Double.parseDouble(f[2]);
                        rss = Long.parseLong(f[3]) << 10;
                    }
                }
                return new Result(status, cpu, wall, rss, Files.readString(out, StandardCharsets.UTF_8),
                        Files.readString(err, StandardCharsets.UTF_8));
            } finally {
                Files.deleteIfExists(out);
                Files.deleteIfExists(err);
                Files.deleteIfExists(times);
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot run " + command.get(0) + ": " + e.getMessage(), e);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted", e);
        }
    }

    /**
     * This build's CPU against the baseline's, as a reader says it: "1.25x less CPU" when it uses
     * less, "1.17x more CPU" when it uses more, then the percentage of the baseline's.
     */
    static String cpuAgainst(double mine, double theirs) {
        return mine <= theirs
                ? String.format(Locale.ROOT, "%.2fx less CPU (%.1f%% of the baseline's)", theirs / mine, 100 * mine / theirs)
                : String.format(Locale.ROOT, "%.2fx more CPU (%.1f%% of the baseline's)", mine / theirs, 100 * mine / theirs);
    }

    /** The median of {@code xs}. */
    static double median(double[] xs) {
        double[] s = xs.clone();
        Arrays.sort(s);
        return s.length % 2 == 1 ? s[s.length / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
    }
}
