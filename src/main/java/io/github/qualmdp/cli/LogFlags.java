package io.github.qualmdp.cli;

import io.github.qualmdp.data.LogFormat;
import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.files.InvalidInputException;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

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

    /** Most state variables, and most values of a nominal one, that {@link #describe} names. */
    static final int DESCRIBED = 12;

    /**
     * What the reader took each column for, in one line: the state variables (numeric, or nominal with
     * their first values), the action with its values, the reward and the ignored columns, so that a
     * column read as something not meant (a battery level as a state variable, a position as labels)
     * is seen before the model is learned from it.
     */
    String describe(String file, TransitionDataset log) {
        TransitionSchema s = log.schema();
        StringBuilder b = new StringBuilder(String.format(Locale.ROOT, "read %s: %,d transitions; state", file,
                log.size()));
        List<StateVariable> vars = s.variables();
        for (int i = 0; i < vars.size() && i < DESCRIBED; i++) {
            StateVariable v = vars.get(i);
            b.append(i == 0 ? " " : ", ").append(v.name()).append(v.isNumeric() ? " (numeric)"
                    : " (nominal: " + first(v.values()) + ")");
        }
        if (vars.size() > DESCRIBED) {
            b.append(", … (").append(vars.size()).append(" in all)");
        }
        b.append("; action ").append(s.actionName()).append(" (").append(first(s.actions())).append(")");
        b.append("; reward ").append(s.rewardName());
        b.append("; ignored ").append(ignore.isEmpty() ? "none" : String.join(", ", ignore));
        return b.toString();
    }

    private static String first(List<String> values) {
        List<String> shown = values.size() > DESCRIBED ? values.subList(0, DESCRIBED) : values;
        return String.join(", ", shown) + (values.size() > DESCRIBED ? ", … " + values.size() + " values" : "");
    }

    /** The log format the flags describe. */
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
            return new LogFormat(actionColumn, rewardColumn, d, ignore, skipIncomplete, steps, episodeColumn);
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException("--action-col/--reward-col/--ignore-cols/--episode-col: " + e.getMessage());
        }
    }
}
