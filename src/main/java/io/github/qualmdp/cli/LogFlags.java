package io.github.qualmdp.cli;

import io.github.qualmdp.data.LogFormat;
import io.github.qualmdp.files.InvalidInputException;

import java.util.ArrayList;
import java.util.List;

import picocli.CommandLine.Option;

/**
 * How to read a transition log from outside (a robot's own): the names of its action and reward
 * columns, the CSV delimiter and the columns to ignore. {@link #format()} is the validated
 * {@link LogFormat}.
 */
public final class LogFlags {
    @Option(names = "--action-col", paramLabel = "NAME",
            description = "The log's nominal action column (default: ${DEFAULT-VALUE}).")
    String actionColumn = LogFormat.DEFAULT.actionColumn();

    @Option(names = "--reward-col", paramLabel = "NAME",
            description = "The log's numeric reward column (default: ${DEFAULT-VALUE}).")
    String rewardColumn = LogFormat.DEFAULT.rewardColumn();

    @Option(names = "--delimiter", paramLabel = "CHAR",
            description = "CSV field delimiter: one character, tab, comma, semicolon, pipe, or auto: the most frequent "
                    + "of , ; tab | in the header line (default: ${DEFAULT-VALUE}).")
    String delimiter = "auto";

    @Option(names = "--ignore-cols", split = ",", paramLabel = "NAME",
            description = "Columns of the log to skip (timestamps, ids, …), comma-separated.")
    List<String> ignore = new ArrayList<>();

    /** The log format the flags describe. */
    public LogFormat format() {
        Character d;
        try {
            d = LogFormat.parseDelimiter(delimiter);
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException("--delimiter: " + e.getMessage());
        }
        try {
            return new LogFormat(actionColumn, rewardColumn, d, ignore);
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException("--action-col/--reward-col/--ignore-cols: " + e.getMessage());
        }
    }
}
