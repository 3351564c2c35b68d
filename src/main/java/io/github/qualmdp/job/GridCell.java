package io.github.qualmdp.job;

import io.github.qualmdp.files.InvalidInputException;

/** The cell of the uniform-grid baseline: its one default and its one check. */
public final class GridCell {
    /** The default cell, in the units of the state variables (metres for the robot world). */
    public static final double DEFAULT = 0.5;

    private GridCell() {
    }

    /**
     * {@code cell}, checked to be finite and above 0; else an input error whose message starts with
     * {@code what} (the flag, as the command spells it in its errors).
     */
    public static double check(String what, double cell) {
        if (!(cell > 0) || !Double.isFinite(cell)) {
            throw new InvalidInputException(what + " must be a finite number > 0, got " + cell);
        }
        return cell;
    }
}
