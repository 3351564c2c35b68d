package io.github.qualmdp.cli;

import io.github.qualmdp.job.Reporter;

import java.io.PrintStream;
import java.io.PrintWriter;
import java.util.Locale;

import me.tongfei.progressbar.ConsoleProgressBarConsumer;
import me.tongfei.progressbar.ProgressBar;
import me.tongfei.progressbar.ProgressBarBuilder;
import me.tongfei.progressbar.ProgressBarStyle;

/**
 * The command line's {@link Reporter}: on a terminal a bar per stage (on standard error), off one a
 * line per finished stage on standard error ({@code qualmdp: K2 (qualitative, 4 actions): 0.4 s})
 * once the command is {@linkplain #live live}, nothing with {@code --quiet}. Standard output keeps
 * the results alone.
 */
final class Progress implements Reporter {
    private enum Mode { QUIET, BARS, LINES }

    private final Mode mode;
    private final PrintWriter err;
    private volatile boolean live;

    private Progress(Mode mode, PrintWriter err) {
        this.mode = mode;
        this.err = err;
    }

    /** Bars on a terminal, lines to {@code err} off one, nothing when {@code quiet}. */
    static Progress of(PrintWriter err, boolean quiet) {
        if (quiet) {
            return new Progress(Mode.QUIET, err);
        }
        boolean terminal = System.console() != null && System.getenv("CI") == null;
        return new Progress(terminal ? Mode.BARS : Mode.LINES, err);
    }

    /** Reports nothing. */
    static Progress quiet(PrintWriter err) {
        return new Progress(Mode.QUIET, err);
    }

    /**
     * From now on, lines are printed: a command calls this once its inputs are checked and its
     * folder is open, so that a refused input is the one line on standard error.
     */
    @Override
    public Progress live() {
        live = true;
        return this;
    }

    @Override
    public Stage begin(String name, long total) {
        return switch (mode) {
            case QUIET -> Stage.NONE;
            case LINES -> live ? new Line(name, total) : Stage.NONE;
            case BARS -> new Bar(name, total);
        };
    }

    /** A line said now (a note), unless quiet. */
    @Override
    public void note(String text) {
        if (mode != Mode.QUIET && (live || mode == Mode.BARS)) {
            err.println("qualmdp: " + text);
            err.flush();
        }
    }

    /** A warning, {@code qualmdp: warning: TEXT}, even when quiet. */
    @Override
    public void warn(String text) {
        err.println("qualmdp: warning: " + text);
        err.flush();
    }

    private final class Line implements Stage {
        private final String name;
        private final long t0 = System.nanoTime();

        Line(String name, long total) {
            this.name = total > 1 && !name.contains(" (") ? name + " (" + total + ")" : name;
        }

        @Override
        public void progress(long done) {
        }

        @Override
        public void close() {
            err.printf(Locale.ROOT, "qualmdp: %s: %.1f s%n", name, (System.nanoTime() - t0) / 1e9);
            err.flush();
        }
    }

    private static final class Bar implements Stage {
        private final ProgressBar bar;
        private final long total;

        Bar(String name, long total) {
            this.total = total;
            this.bar = new ProgressBarBuilder().setTaskName(name).setInitialMax(total > 0 ? total : -1)
                    .setStyle(ProgressBarStyle.ASCII).setUpdateIntervalMillis(200).continuousUpdate()
                    .setConsumer(new ConsoleProgressBarConsumer(new PrintStream(System.err, true))).build();
        }

        @Override
        public void progress(long done) {
            bar.stepTo(done);
        }

        @Override
        public void close() {
            if (total > 0) {
                bar.stepTo(total);
            }
            bar.close();
        }
    }
}
