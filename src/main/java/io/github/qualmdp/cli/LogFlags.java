package io.github.qualmdp.cli;

import io.github.qualmdp.job.LogSettings;

import java.util.ArrayList;
import java.util.List;

import picocli.CommandLine.Option;

/**
 * How to read a transition log from outside (a robot's own): the names of its action and reward
 * columns, the CSV delimiter, the columns to ignore and the shape of the rows, gathered into
 * {@link LogSettings}, which checks them.
 */
public final class LogFlags {
    @Option(names = "--action-col", paramLabel = "NAME",
            description = "The log's nominal action column (default: ${DEFAULT-VALUE}).")
    String actionColumn = LogSettings.DEFAULTS.actionColumn();

    @Option(names = "--reward-col", paramLabel = "NAME",
            description = "The log's numeric reward column (default: ${DEFAULT-VALUE}).")
    String rewardColumn = LogSettings.DEFAULTS.rewardColumn();

    @Option(names = "--delimiter", paramLabel = "CHAR",
            description = "CSV field delimiter: one character, tab, comma, semicolon, pipe, or auto: the most frequent "
                    + "of , ; tab | in the header line (default: ${DEFAULT-VALUE}).")
    String delimiter = LogSettings.DEFAULTS.delimiter();

    @Option(names = "--ignore-cols", split = ",", paramLabel = "NAME",
            description = "Columns of the log to skip (timestamps, ids, …), comma-separated.")
    List<String> ignore = new ArrayList<>();

    @Option(names = "--skip-incomplete", description = "Skip the rows that have a missing value (an empty field, ?, "
            + "NaN) in a column that is read, instead of refusing the log; says how many and the first one's line.")
    boolean skipIncomplete;

    @Option(names = "--steps", description = "The log (CSV) is one row per time step, not per transition: each row "
            + "is paired with the next row of its episode into a transition that takes the earlier row's action and "
            + "reward (--reward-of t: the command sent in that state and that state's reward); an episode's last row "
            + "starts none, so its action and reward are not read. Every column that is not the action, the reward, the "
            + "episode or ignored is a state variable of its own name. An episode's rows must be consecutive, in time "
            + "order (one that starts again later is refused: pairing across another's rows would join a restart to an "
            + "old run), and an episode of one row is refused (a wrong --episode-col). With --skip-incomplete, a "
            + "transition that needs a missing value is skipped, never joining the rows around it.")
    boolean steps;

    @Option(names = "--episode-col", paramLabel = "NAME", description = "With --steps: the column naming each row's "
            + "episode; no transition crosses from one episode to the next. Without it the whole file is one episode.")
    String episodeColumn;

    @Option(names = "--terminal-col", paramLabel = "NAME", description = "The column (0/1 or true/false) saying "
            + "that the row's next state ended its episode: a terminal state, absorbing, with no reward after it (a "
            + "goal that ends an episodic task). With --steps, each transition takes the flag of its earlier row, like "
            + "its action and reward. A value that is not 0, 1, true or false is refused at its line. A log qualmdp "
            + "writes of a system with terminal states has such a column, named terminal. Without it no state is "
            + "terminal.")
    String terminalColumn;

    /** The settings these flags give. */
    public LogSettings settings() {
        return new LogSettings(actionColumn, rewardColumn, delimiter, ignore, skipIncomplete, steps, episodeColumn,
                terminalColumn);
    }
}
