package io.github.qualmdp.job;

/**
 * The command line's words that more than one place spells: the command line's mixins declare their
 * options by these names, the settings' error messages name the options by them, and the viewer
 * builds the command line of its run from them (it runs {@code qualmdp run} in a child JVM, so that a
 * cancelled run can be stopped at once).
 */
public final class Flags {
    /** The class whose {@code main} is the command line. */
    public static final String MAIN_CLASS = "io.github.qualmdp.cli.Main";
    /** The command of the main job. */
    public static final String RUN = "run";
    /** The output folder or file. */
    public static final String OUT = "--out";
    /** Write over what qualmdp did not write. */
    public static final String FORCE = "--force";
    /** The grid baseline's cell. */
    public static final String GRID_CELL = "--grid-cell";
    /** The exploration seed. */
    public static final String SEED = "--seed";
    /** The transitions to explore. */
    public static final String TRANSITIONS = "--transitions";
    /** J48's minimum instances per leaf. */
    public static final String J48_MIN_LEAF = "--j48-min-leaf";
    /** K2's most parents per node. */
    public static final String MAX_PARENTS = "--max-parents";
    /** K2's score. */
    public static final String SCORE = "--score";

    private Flags() {
    }
}
