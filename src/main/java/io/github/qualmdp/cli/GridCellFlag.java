package io.github.qualmdp.cli;

import io.github.qualmdp.job.Flags;
import io.github.qualmdp.job.GridCell;

import picocli.CommandLine.Option;

/** {@code --grid-cell}: the cell of the uniform-grid baseline, one description and one default ({@link GridCell}). */
public final class GridCellFlag {
    /** The name of the option. */
    public static final String NAME = Flags.GRID_CELL;

    @Option(names = NAME, paramLabel = "M", description = "Cell size of the grid baseline, in the units of the log's "
            + "numeric variables, the same on each (0.5 is 50 cm of a log in metres; say 500 for millimetres) "
            + "(default: ${DEFAULT-VALUE}).")
    double cell = GridCell.DEFAULT;
}
