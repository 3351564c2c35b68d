package io.github.qualmdp.cli;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

/**
 * {@code qualmdp} in a child JVM on the test class path, as a user runs it, so that a test can
 * kill it ({@link Process#destroyForcibly()}, SIGKILL) or give it a small heap. Output goes to a
 * file, never to a pipe that could fill.
 */
final class ChildJvm {
    private ChildJvm() {
    }

    /** A finished child: its exit status and what it printed (stdout and stderr together). */
    record Result(int status, String output) {
    }

    static List<String> command(List<String> jvmOptions, String... args) {
        String java = ProcessHandle.current().info().command().orElse("java");
        List<String> c = new ArrayList<>(List.of(java, "-Djava.awt.headless=true", "-XX:+UseSerialGC",
                "-XX:TieredStopAtLevel=1", "-Xshare:auto"));
        c.addAll(jvmOptions);
        c.addAll(List.of("-cp", System.getProperty("java.class.path"), "io.github.qualmdp.cli.Main"));
        c.addAll(List.of(args));
        return c;
    }

    /** Starts qualmdp with {@code args}; its output goes to {@code log}. */
    static Process start(Path log, List<String> jvmOptions, String... args) {
        try {
            return new ProcessBuilder(command(jvmOptions, args)).redirectErrorStream(true)
                    .redirectOutput(log.toFile()).start();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** Runs qualmdp to its end (at most {@code seconds}). */
    static Result run(Path log, long seconds, List<String> jvmOptions, String... args) {
        Process p = start(log, jvmOptions, args);
        try {
            if (!p.waitFor(seconds, TimeUnit.SECONDS)) {
                p.destroyForcibly().waitFor();
                throw new AssertionError("qualmdp " + String.join(" ", args) + " did not end within " + seconds + " s");
            }
            return new Result(p.exitValue(), Files.readString(log));
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new AssertionError(e);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
