package io.github.qualmdp.cli;

import java.util.function.LongConsumer;

import me.tongfei.progressbar.ProgressBar;
import me.tongfei.progressbar.ProgressBarBuilder;
import me.tongfei.progressbar.ProgressBarStyle;

/**
 * A progress bar on the terminal for work that takes more than about a second; silent when
 * standard output is not a terminal (pipes, CI, tests). Use as try-with-resources and hand
 * {@link #step()} to the worker as its progress callback.
 */
public final class Progress implements AutoCloseable {
    private final ProgressBar bar;

    private Progress(ProgressBar bar) {
        this.bar = bar;
    }

    /** A bar named {@code task} counting to {@code total}, or a silent one off a terminal. */
    public static Progress start(String task, long total) {
        if (System.console() == null || System.getenv("CI") != null) {
            return new Progress(null);
        }
        ProgressBar b = new ProgressBarBuilder().setTaskName(task).setInitialMax(total)
                .setStyle(ProgressBarStyle.ASCII).setUpdateIntervalMillis(200).continuousUpdate().build();
        return new Progress(b);
    }

    /** A callback that sets the bar to the amount of work done so far. */
    public LongConsumer step() {
        return done -> {
            if (bar != null) {
                bar.stepTo(done);
            }
        };
    }

    @Override
    public void close() {
        if (bar != null) {
            bar.close();
        }
    }
}
