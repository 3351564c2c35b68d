package io.github.qualmdp.job;

import io.github.qualmdp.data.LogFormat;
import io.github.qualmdp.files.InvalidInputException;

import java.util.List;

/**
 * How to read a transition log from outside (a robot's own) as a user gives it: the names of its
 * action and reward columns, the CSV delimiter, the columns to ignore, whether to skip incomplete
 * rows, and whether it is one row per time step (and its episode column). {@link #format()} is the
 * validated {@link LogFormat}.
 *
 * @param actionColumn   the nominal action column
 * @param rewardColumn   the numeric reward column
 * @param delimiter      the CSV delimiter: one character, a name ({@code tab}, {@code comma}, …) or {@code auto}
 * @param ignore         columns to skip
 * @param skipIncomplete skip rows with a missing value instead of refusing the log
 * @param steps          one row per time step, not per transition
 * @param episodeColumn  with {@code steps}: the column naming each row's episode (null: one episode)
 * @param terminalColumn the 0/1 column saying the row's next state ended its episode (null: none)
 */
public record LogSettings(String actionColumn, String rewardColumn, String delimiter, List<String> ignore,
                          boolean skipIncomplete, boolean steps, String episodeColumn, String terminalColumn) {
    /** The defaults: qualmdp's own column names, the delimiter detected, nothing ignored. */
    public static final LogSettings DEFAULTS = new LogSettings(LogFormat.DEFAULT.actionColumn(),
            LogFormat.DEFAULT.rewardColumn(), "auto", List.of(), false, false, null, null);

    public LogSettings {
        ignore = List.copyOf(ignore);
    }

    /** Settings without a terminal column. */
    public LogSettings(String actionColumn, String rewardColumn, String delimiter, List<String> ignore,
                       boolean skipIncomplete, boolean steps, String episodeColumn) {
        this(actionColumn, rewardColumn, delimiter, ignore, skipIncomplete, steps, episodeColumn, null);
    }

    /** The log format these settings describe. */
    public LogFormat format() {
        Character d;
        try {
            d = LogFormat.parseDelimiter(delimiter);
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException("--delimiter: " + e.getMessage());
        }
        try {
            if (episodeColumn != null && !steps) {
                throw new IllegalArgumentException("--episode-col names the episode of a log of one row per step: "
                        + "give --steps too");
            }
            LogFormat f = new LogFormat(actionColumn, rewardColumn, d, ignore, skipIncomplete, steps, episodeColumn);
            if (terminalColumn == null) {
                return f;
            }
            try {
                return f.withTerminal(terminalColumn);
            } catch (IllegalArgumentException e) {
                throw new InvalidInputException("--terminal-col: " + e.getMessage());
            }
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException("--action-col/--reward-col/--ignore-cols/--episode-col: " + e.getMessage());
        }
    }
}
