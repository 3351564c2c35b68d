package io.github.qualmdp.job;

import io.github.qualmdp.learn.Stages;

/**
 * Where a job reports while it works: its stages ({@link Stages}), notes for a person following the
 * run, and warnings about the input. The command line prints them on standard error; a job's
 * results are in what it returns, never here.
 */
public interface Reporter extends Stages {
    /** Reports nothing. */
    Reporter SILENT = new Reporter() {
        @Override
        public Stage begin(String name, long total) {
            return Stage.NONE;
        }

        @Override
        public Reporter live() {
            return this;
        }

        @Override
        public void note(String text) {
        }

        @Override
        public void warn(String text) {
        }
    };

    /**
     * Every input is accepted (and the output folder open): from now on stages and notes are shown, so
     * that a refused input stays the one line of its error.
     *
     * @return this reporter
     */
    Reporter live();

    /** A note for a person following the run (not shown when quiet). */
    void note(String text);

    /** A warning about the input, {@code text} naming the file it concerns (shown even when quiet). */
    void warn(String text);
}
