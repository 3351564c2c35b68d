package io.github.qualmdp.learn;

/**
 * Where the pipeline reports its stages (exploration, reward tree, K2, solve, oracle, evaluation,
 * refinement rounds, figures) so that a person can follow a long run: {@link #begin} a stage with
 * the amount of work it will do, report {@link Stage#progress} on it, close it when done. The
 * command line draws a bar per stage on a terminal and a line per stage off it; {@link #NONE}
 * reports nothing. Implementations must accept calls from any one thread at a time.
 */
public interface Stages {
    /** Reports nothing. */
    Stages NONE = (name, total) -> Stage.NONE;

    /**
     * Stage {@code name} begins.
     *
     * @param name  what the stage does, in a few words ({@code "K2"}, {@code "explore"})
     * @param total the units of work it will do (0 when unknown)
     */
    Stage begin(String name, long total);

    /** A stage under way: its progress, and its end on {@link #close}. */
    interface Stage extends AutoCloseable {
        /** A stage that reports nothing. */
        Stage NONE = new Stage() {
            @Override
            public void progress(long done) {
            }

            @Override
            public void close() {
            }
        };

        /** {@code done} units of the stage's total are done. */
        void progress(long done);

        /** The stage is over. */
        @Override
        void close();
    }
}
