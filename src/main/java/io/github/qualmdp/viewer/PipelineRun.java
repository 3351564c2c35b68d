package io.github.qualmdp.viewer;

import io.github.qualmdp.job.Flags;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;

/**
 * {@code qualmdp run} as a child process of the viewer: the same command line as the terminal's,
 * on the viewer's own Java and class path, so a run from the window and one from the shell write
 * the same files; cancelling destroys the process (a cancelled run leaves its folder marked
 * incomplete, and the next run clears it). The command line is spelt with the names of
 * {@link Flags}, the ones the command line's options are declared by.
 */
public final class PipelineRun {
    private final Process process;
    private final List<String> output = new ArrayList<>();

    private PipelineRun(Process process) {
        this.process = process;
    }

    /** The command line that runs {@code r}: this JVM's {@code java}, class path and {@code Main}. */
    public static List<String> command(RunRequest r) {
        String java = ProcessHandle.current().info().command().orElse("java");
        List<String> c = new ArrayList<>(List.of(java, "-Djava.awt.headless=true", "-cp",
                System.getProperty("java.class.path"), Flags.MAIN_CLASS));
        c.addAll(r.args());
        return c;
    }

    /** Starts {@code r}; standard error goes with standard output. */
    public static PipelineRun start(RunRequest r) throws IOException {
        ProcessBuilder b = new ProcessBuilder(command(r)).redirectErrorStream(true);
        return new PipelineRun(b.start());
    }

    /** Reads the output to the end, passing every line to {@code lines}; returns the exit status. */
    public int await(Consumer<String> lines) throws InterruptedException, IOException {
        try (BufferedReader in = new BufferedReader(new InputStreamReader(process.getInputStream(),
                StandardCharsets.UTF_8))) {
            for (String l; (l = in.readLine()) != null; ) {
                synchronized (output) {
                    output.add(l);
                }
                lines.accept(l);
            }
        }
        return process.waitFor();
    }

    /** Stops the run. */
    public void cancel() {
        process.destroy();
        try {
            if (!process.waitFor(3, java.util.concurrent.TimeUnit.SECONDS)) {
                process.destroyForcibly();
            }
        } catch (InterruptedException e) {
            process.destroyForcibly();
            Thread.currentThread().interrupt();
        }
    }

    /** The lines printed so far. */
    public List<String> output() {
        synchronized (output) {
            return List.copyOf(output);
        }
    }
}
