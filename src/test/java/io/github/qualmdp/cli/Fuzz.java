package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.stream.Stream;

import picocli.CommandLine;

/**
 * The checks that every fuzzed input must pass: the CLI ends within {@value #SECONDS} s, with exit
 * status 2 and exactly one line on standard error that names the input, no stack trace and no
 * internal error; or, for inputs that may happen to be valid, exit 0.
 */
final class Fuzz {
    /** The longest a single input may take. */
    static final int SECONDS = 10;

    private static final ExecutorService RUNNER = Executors.newSingleThreadExecutor(r -> {
        Thread t = new Thread(r, "fuzz-cli");
        t.setDaemon(true);
        return t;
    });

    private Fuzz() {
    }

    /**
     * One command line, reused (picocli resets every option before it parses): building one takes
     * tens of milliseconds, far more than answering a fuzzed input.
     */
    private static CommandLine cli;

    /** Runs the CLI on another thread; fails when it takes longer than {@link #SECONDS}. */
    static CliHarness.Result run(String... args) {
        Future<CliHarness.Result> f = RUNNER.submit(() -> {
            if (cli == null) {
                cli = Cli.commandLine();
            }
            StringWriter out = new StringWriter();
            StringWriter err = new StringWriter();
            cli.setOut(new PrintWriter(out, true));
            cli.setErr(new PrintWriter(err, true));
            int status = cli.execute(args);
            return new CliHarness.Result(status, out.toString(), err.toString());
        });
        try {
            return f.get(SECONDS, TimeUnit.SECONDS);
        } catch (TimeoutException e) {
            f.cancel(true);
            return fail("no answer within " + SECONDS + " s: " + String.join(" ", args));
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException(e);
        } catch (ExecutionException e) {
            return fail("the CLI threw " + e.getCause() + " for " + String.join(" ", args));
        }
    }

    /** Exit 2 and one line {@code qualmdp: <names>…} with no trace. */
    static void assertRefused(CliHarness.Result r, String names, String input) {
        assertEquals(2, r.status(), () -> "exit " + r.status() + " for " + input + "\n" + r.err());
        assertOneLine(r, names, input);
    }

    /** Exit 0, or a refusal as {@link #assertRefused}. */
    static void assertAnsweredOrRefused(CliHarness.Result r, String names, String input) {
        if (r.status() != 0) {
            assertRefused(r, names, input);
        }
    }

    private static void assertOneLine(CliHarness.Result r, String names, String input) {
        String err = r.err();
        assertTrue(err.endsWith("\n") && err.indexOf('\n') == err.length() - 1,
                () -> "not one line for " + input + ":\n" + err);
        assertTrue(err.startsWith("qualmdp: " + names), () -> "does not name " + names + " for " + input + ": " + err);
        assertFalse(err.contains("Exception") || err.contains("internal error") || err.contains("\tat "),
                () -> "a trace for " + input + ": " + err);
    }

    /** A fresh temporary folder. */
    static Path tempDir(String prefix) {
        try {
            return Files.createTempDirectory(prefix);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** Deletes a folder made by {@link #tempDir}. */
    static void delete(Path dir) {
        if (dir == null || !Files.exists(dir)) {
            return;
        }
        try (Stream<Path> s = Files.walk(dir)) {
            s.sorted(Comparator.reverseOrder()).forEach(p -> p.toFile().delete());
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
