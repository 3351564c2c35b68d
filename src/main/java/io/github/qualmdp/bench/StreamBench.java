package io.github.qualmdp.bench;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.OutputStream;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;

/**
 * The costs a robot's controller pays for the policy, measured from outside on child JVMs of this
 * build, side by side in one run: today's {@code act --state} (a JVM a call), {@code act --states}
 * on a file, and {@code act --stream}: its start-up, the round trip of one line (write a state,
 * read its action) and states piped in batch (a writer thread feeds the pipe while this thread
 * reads the answers). Wall times: what the controller waits for.
 */
final class StreamBench {
    private final Path model;
    private final Path csv;
    private final Path work;

    /**
     * @param model the model answered
     * @param csv   states with a header (the variables' names), one a line
     * @param work  a folder for the children's captured output
     */
    StreamBench(Path model, Path csv, Path work) {
        this.model = model;
        this.csv = csv;
        this.work = work;
    }

    /** Runs the three and prints one line each on {@code out}. */
    void run(int calls, int roundTrips, PrintWriter out) throws IOException {
        List<String> lines = Files.readAllLines(csv, StandardCharsets.UTF_8);
        String[] names = lines.get(0).split(",");
        String[] first = lines.get(1).split(",");
        StringBuilder state = new StringBuilder();
        for (int i = 0; i < names.length; i++) {
            state.append(i == 0 ? "" : ",").append(names[i]).append('=').append(first[i]);
        }
        double[] call = new double[calls];
        for (int i = 0; i < calls; i++) {
            ChildRun.Result r = ChildRun.run(ChildRun.self(List.of(), List.of("act", "--model", model.toString(),
                    "--state", state.toString())), work);
            check(r.status(), r.err());
            call[i] = r.wallSeconds();
        }
        double perCall = ChildRun.median(call);
        int rows = lines.size() - 1;
        out.printf(Locale.ROOT, "today's act --state (a JVM a call): median %.3f s over %d calls (%.1f calls/s)%n",
                perCall, calls, 1 / perCall);
        ChildRun.Result file = ChildRun.run(ChildRun.self(List.of(), List.of("act", "--model", model.toString(),
                "--states", csv.toString())), work);
        check(file.status(), file.err());
        double net = Math.max(1e-3, file.wallSeconds() - perCall);
        out.printf(Locale.ROOT, "today's act --states on %,d states: %.3f s, %.3f s after a call's start-up "
                + "(%,.0f states/s)%n", rows, file.wallSeconds(), net, rows / net);
        stream(lines, roundTrips, out);
        out.flush();
    }

    private void stream(List<String> lines, int roundTrips, PrintWriter out) throws IOException {
        int rows = lines.size() - 1;
        Process p = new ProcessBuilder(ChildRun.self(List.of(), List.of("act", "--model", model.toString(), "--stream")))
                .redirectError(ProcessBuilder.Redirect.DISCARD).start();
        try (OutputStream w = p.getOutputStream();
                BufferedReader r = new BufferedReader(new InputStreamReader(p.getInputStream(), StandardCharsets.UTF_8))) {
            long t0 = System.nanoTime();
            w.write((lines.get(0) + "\n" + lines.get(1) + "\n").getBytes(StandardCharsets.UTF_8));
            w.flush();
            answer(r);
            double startup = (System.nanoTime() - t0) / 1e9;
            Thread feeder = new Thread(() -> feed(w, lines), "bench-act-feeder");
            long b0 = System.nanoTime();
            feeder.start();
            for (int i = 0; i < rows; i++) {
                answer(r);
            }
            double batch = (System.nanoTime() - b0) / 1e9;
            feeder.join();
            double[] trip = new double[roundTrips];
            for (int i = 0; i < roundTrips; i++) {
                byte[] line = (lines.get(1 + i % rows) + "\n").getBytes(StandardCharsets.UTF_8);
                long s = System.nanoTime();
                w.write(line);
                w.flush();
                answer(r);
                trip[i] = (System.nanoTime() - s) / 1e6;
            }
            w.close();
            double[] sorted = trip.clone();
            Arrays.sort(sorted);
            out.printf(Locale.ROOT, "act --stream: start-up %.3f s to the first answer; %,d states piped in batch %.3f s (%,.0f states/s); "
                    + "then one-line round trips: median %.3f ms, 99th percentile %.3f ms, slowest %.3f ms over %d%n", startup,
                    rows, batch, rows / batch, ChildRun.median(trip),
                    sorted[Math.min(sorted.length - 1, (int) (0.99 * sorted.length))], sorted[sorted.length - 1], roundTrips);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted", e);
        } finally {
            p.destroy();
        }
    }

    private static void feed(OutputStream w, List<String> lines) {
        try {
            StringBuilder b = new StringBuilder();
            for (int i = 1; i < lines.size(); i++) {
                b.append(lines.get(i)).append('\n');
                if (b.length() > 1 << 15) {
                    w.write(b.toString().getBytes(StandardCharsets.UTF_8));
                    b.setLength(0);
                }
            }
            w.write(b.toString().getBytes(StandardCharsets.UTF_8));
            w.flush();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    private static String answer(BufferedReader r) throws IOException {
        String a = r.readLine();
        if (a == null || a.equals("?")) {
            throw new IllegalStateException("act --stream answered " + a + " to a state inside the domain");
        }
        return a;
    }

    private static void check(int status, String err) {
        if (status != 0) {
            throw new IllegalStateException("act exited " + status + ": " + err.strip());
        }
    }
}
