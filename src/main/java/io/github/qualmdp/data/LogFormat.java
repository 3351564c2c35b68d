package io.github.qualmdp.data;

import java.util.HashSet;
import java.util.List;
import java.util.Objects;
import java.util.Set;

/**
 * How to read a transition log: the name of the action column, the name of the reward column,
 * the CSV delimiter (null: detected from the header line among {@code , ; TAB |}) and the columns
 * to ignore (timestamps, ids, anything that is not a state variable, the action or the reward).
 * {@link #DEFAULT}: {@code action}, {@code reward}, detected, none.
 *
 * @param actionColumn   the nominal action column
 * @param rewardColumn   the numeric reward column
 * @param delimiter      the CSV field delimiter, or null to detect it (ARFF ignores it)
 * @param ignoredColumns columns read past and dropped; each must exist in the log
 * @param skipIncomplete a row with a missing value (an empty CSV field, {@code ?}, a CSV {@code NaN})
 *                       in a column that is read is skipped and counted, instead of being an error
 * @param steps          the log is one row per time step (CSV only): each row is paired with the next row
 *                       of its episode into a transition that takes the earlier row's action and reward;
 *                       every column that is not the action, the reward, the episode or ignored is a state
 *                       variable of its own name
 * @param episodeColumn  with {@code steps}, the column that names each row's episode; null: the whole file
 *                       is one episode
 * @param terminalColumn the column that says, 0/1 or true/false, whether the row's next state ended its
 *                       episode (a terminal state: absorbing, no reward after it); of a log of steps, the
 *                       earlier row's, like the action and the reward; null: no row is terminal
 */
public record LogFormat(String actionColumn, String rewardColumn, Character delimiter, List<String> ignoredColumns,
                        boolean skipIncomplete, boolean steps, String episodeColumn, String terminalColumn) {
    /** {@code action}, {@code reward}, delimiter detected, nothing ignored. */
    public static final LogFormat DEFAULT = new LogFormat(TransitionSchema.ACTION, TransitionSchema.REWARD, null,
            List.of());

    /** A format that refuses a row with a missing value. */
    public LogFormat(String actionColumn, String rewardColumn, Character delimiter, List<String> ignoredColumns) {
        this(actionColumn, rewardColumn, delimiter, ignoredColumns, false);
    }

    /** A format of one row per transition. */
    public LogFormat(String actionColumn, String rewardColumn, Character delimiter, List<String> ignoredColumns,
                     boolean skipIncomplete) {
        this(actionColumn, rewardColumn, delimiter, ignoredColumns, skipIncomplete, false, null);
    }

    /** A format without a terminal column. */
    public LogFormat(String actionColumn, String rewardColumn, Character delimiter, List<String> ignoredColumns,
                     boolean skipIncomplete, boolean steps, String episodeColumn) {
        this(actionColumn, rewardColumn, delimiter, ignoredColumns, skipIncomplete, steps, episodeColumn, null);
    }

    /** Delimiters tried, in this order of preference, when none is given. */
    public static final String DETECTED_DELIMITERS = ",;\t|";

    public LogFormat {
        checkName("action column", actionColumn);
        checkName("reward column", rewardColumn);
        ignoredColumns = List.copyOf(ignoredColumns);
        if (actionColumn.equals(rewardColumn)) {
            throw new IllegalArgumentException("the action and the reward column are both named '" + actionColumn + "'");
        }
        Set<String> seen = new HashSet<>();
        for (String c : ignoredColumns) {
            checkName("ignored column", c);
            if (!seen.add(c)) {
                throw new IllegalArgumentException("column '" + c + "' is ignored twice");
            }
            if (c.equals(actionColumn) || c.equals(rewardColumn)) {
                throw new IllegalArgumentException("column '" + c + "' cannot be ignored: it is the "
                        + (c.equals(actionColumn) ? "action" : "reward") + " column");
            }
        }
        if (episodeColumn != null) {
            checkName("episode column", episodeColumn);
            if (!steps) {
                throw new IllegalArgumentException("an episode column is only read in a log of one row per step");
            }
            if (episodeColumn.equals(actionColumn) || episodeColumn.equals(rewardColumn)
                    || ignoredColumns.contains(episodeColumn)) {
                throw new IllegalArgumentException("column '" + episodeColumn + "' cannot be the episode: it is the "
                        + (episodeColumn.equals(actionColumn) ? "action" : episodeColumn.equals(rewardColumn) ? "reward"
                        : "an ignored") + " column");
            }
        }
        if (terminalColumn != null) {
            checkName("terminal column", terminalColumn);
            if (terminalColumn.equals(actionColumn) || terminalColumn.equals(rewardColumn)
                    || terminalColumn.equals(episodeColumn) || ignoredColumns.contains(terminalColumn)) {
                throw new IllegalArgumentException("column '" + terminalColumn + "' cannot be the terminal column: it is "
                        + "the " + (terminalColumn.equals(actionColumn) ? "action" : terminalColumn.equals(rewardColumn)
                        ? "reward" : terminalColumn.equals(episodeColumn) ? "episode" : "an ignored") + " column");
            }
        }
        if (delimiter != null) {
            char d = delimiter;
            if (d == '"' || d == '\n' || d == '\r' || d == '.' || d == '-' || d == '+' || Character.isLetterOrDigit(d)
                    || d == ' ') {
                throw new IllegalArgumentException("'" + d + "' cannot be a CSV delimiter");
            }
        }
    }

    private static void checkName(String what, String name) {
        Objects.requireNonNull(name, what);
        if (name.isBlank()) {
            throw new IllegalArgumentException("the " + what + " name is blank");
        }
    }

    /** This format with another delimiter (null: detect). */
    public LogFormat withDelimiter(Character d) {
        return new LogFormat(actionColumn, rewardColumn, d, ignoredColumns, skipIncomplete, steps, episodeColumn,
                terminalColumn);
    }

    /** This format with the given columns ignored. */
    public LogFormat withIgnored(List<String> columns) {
        return new LogFormat(actionColumn, rewardColumn, delimiter, columns, skipIncomplete, steps, episodeColumn,
                terminalColumn);
    }

    /** This format, skipping rows with a missing value or not. */
    public LogFormat withSkipIncomplete(boolean skip) {
        return new LogFormat(actionColumn, rewardColumn, delimiter, ignoredColumns, skip, steps, episodeColumn,
                terminalColumn);
    }

    /** This format of one row per time step, episodes named by {@code episode} (null: one episode). */
    public LogFormat withSteps(String episode) {
        return new LogFormat(actionColumn, rewardColumn, delimiter, ignoredColumns, skipIncomplete, true, episode,
                terminalColumn);
    }

    /**
     * The record's text, without the terminal column when there is none: the same text as before
     * that column existed, which run records quote.
     */
    @Override
    public String toString() {
        return "LogFormat[actionColumn=" + actionColumn + ", rewardColumn=" + rewardColumn + ", delimiter=" + delimiter
                + ", ignoredColumns=" + ignoredColumns + ", skipIncomplete=" + skipIncomplete + ", steps=" + steps
                + ", episodeColumn=" + episodeColumn + (terminalColumn == null ? "" : ", terminalColumn=" + terminalColumn)
                + "]";
    }

    /** This format with terminal column {@code column} (null: none). */
    public LogFormat withTerminal(String column) {
        return new LogFormat(actionColumn, rewardColumn, delimiter, ignoredColumns, skipIncomplete, steps, episodeColumn,
                column);
    }

    /**
     * A delimiter as a user writes it: a single character, or {@code tab}, {@code comma},
     * {@code semicolon}, {@code pipe}, {@code \t}; {@code auto} is null (detect).
     *
     * @throws IllegalArgumentException for anything else
     */
    public static Character parseDelimiter(String s) {
        return switch (s) {
            case "auto" -> null;
            case "tab", "\\t", "\t" -> '\t';
            case "comma" -> ',';
            case "semicolon" -> ';';
            case "pipe" -> '|';
            default -> {
                if (s.length() != 1) {
                    throw new IllegalArgumentException("'" + s + "': expected one character, tab, comma, semicolon, "
                            + "pipe or auto");
                }
                yield s.charAt(0);
            }
        };
    }
}
