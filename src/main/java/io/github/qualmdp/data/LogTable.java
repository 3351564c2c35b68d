package io.github.qualmdp.data;

import io.github.qualmdp.files.InvalidInputException;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * The columns of a log being read, shared by the ARFF and the CSV reader: what each column is
 * (a state variable at t or t+1, the action, the reward, or ignored; {@link LogFormat}), its values
 * stored straight into primitive chunks as each row is read, and at the end the
 * {@link TransitionDataset}. A row is filled into a scratch row and committed whole. Before the
 * bulk of a file is stored, the memory it needs is estimated from the file's size and the rows read
 * so far, and a log that cannot fit is refused with the remedy.
 */
final class LogTable {
    /** What a column holds. */
    enum Role { IGNORED, STATE_T, STATE_T1, ACTION, REWARD, TERMINAL }

    /** How a column's values are stored. */
    enum Kind {
        /** Doubles. */
        NUMERIC,
        /** Codes of a dictionary of values. */
        NOMINAL,
        /** CSV only: numbers so far, kept as codes of their text until they are too many or one is not a number. */
        UNDECIDED,
        /** Not stored. */
        SKIPPED
    }

    /** Most distinct values of a nominal column. */
    static final int MAX_NOMINAL_VALUES = 100_000;
    /** Most distinct numbers a CSV column holds as text before it is taken as numeric. */
    static final int UNDECIDED_LIMIT = 1024;
    /** Most columns of a log. */
    static final int MAX_COLUMNS = 10_000;
    /** Rows read before the memory of the whole file is estimated. */
    static final int ESTIMATE_AFTER = 2048;

    final LogInput in;
    final String[] names;
    final Role[] role;
    final int[] var;
    final Kind[] kind;
    final Interner[] dict;
    private final Chunks.Doubles[] num;
    private final Chunks.Ints[] codes;
    private final List<String> bases = new ArrayList<>();
    private final int[] colT;
    private final int[] colT1;
    private final int colAction;
    private final int colReward;
    /** The terminal column ({@link LogFormat#terminalColumn()}), -1 when none. */
    private final int colTerminal;
    private final LogFormat format;
    /** The scratch row. */
    final double[] rowNum;
    final int[] rowCode;
    /** CSV: where a column first held a value that is not a number (line 0: never). */
    final long[] firstTextLine;
    final String[] firstText;
    private long rows;
    private long headerBytes;
    /** Rows skipped for a missing value ({@link LogFormat#skipIncomplete()}), and the line of the first. */
    private long skipped;
    private long firstSkippedLine;
    /** Where the skipped rows are told, once, when the data set is built. */
    java.util.function.Consumer<String> notes = s -> {
    };
    /** A value of the current row is missing and the format skips such rows (ARFF). */
    boolean rowMissing;
    /** CSV: the delimiter the reader uses (0 for ARFF). */
    char csvDelimiter;
    private final String kindOfColumn;
    /**
     * A log of one row per step, paired into this table's transitions: each column's name as the file
     * has it (a state variable's column for both its t and t+1 columns), for messages; null otherwise.
     */
    String[] shown;
    /** With {@link #shown}: the line of the step row that each column of the current row came from. */
    long[] valueLine;
    /** What a row of the table is in messages: "rows", or for a log of steps "transitions". */
    String rowsAre = "rows";

    /**
     * Assigns the columns' roles.
     *
     * @param names        column names, file order
     * @param declared     ARFF: each column's kind from the header; null for CSV (action nominal,
     *                     reward numeric, state variables undecided)
     * @param kindOfColumn "attribute" or "column", for messages
     */
    LogTable(LogInput in, List<String> names, Kind[] declared, LogFormat format, String kindOfColumn) {
        this.in = in;
        this.format = format;
        this.kindOfColumn = kindOfColumn;
        int w = names.size();
        this.names = names.toArray(new String[0]);
        Map<String, Integer> index = new HashMap<>();
        for (int c = 0; c < w; c++) {
            Integer before = index.put(this.names[c], c);
            if (before != null) {
                throw InvalidInputException.at(in.file(), kindOfColumn + "s " + (before + 1) + " and " + (c + 1)
                        + " are both named " + LogInput.quote(this.names[c]));
            }
        }
        Path file = in.file();
        Integer a = index.get(format.actionColumn());
        Integer r = index.get(format.rewardColumn());
        if (a == null) {
            throw InvalidInputException.at(file, "no " + kindOfColumn + " named " + LogInput.quote(format.actionColumn())
                    + " for the action" + didYouMean(format.actionColumn(), null) + " (" + listed() + "; name it with --action-col)");
        }
        if (r == null) {
            throw InvalidInputException.at(file, "no " + kindOfColumn + " named " + LogInput.quote(format.rewardColumn())
                    + " for the reward" + didYouMean(format.rewardColumn(), null) + " (" + listed() + "; name it with --reward-col"
                    + (declared == null ? ", or give the delimiter with --delimiter" : "") + ")");
        }
        colAction = a;
        colReward = r;
        colTerminal = terminalColumn(index, format, file);
        for (String ig : format.ignoredColumns()) {
            if (!index.containsKey(ig)) {
                throw InvalidInputException.at(file, "--ignore-cols: no " + kindOfColumn + " named " + LogInput.quote(ig)
                        + " (" + listed() + ")");
            }
        }
        role = new Role[w];
        var = new int[w];
        kind = new Kind[w];
        List<Integer> ts = new ArrayList<>();
        List<Integer> t1s = new ArrayList<>();
        List<String> unknown = new ArrayList<>();
        for (int c = 0; c < w; c++) {
            String n = this.names[c];
            var[c] = -1;
            if (c == colAction) {
                role[c] = Role.ACTION;
            } else if (c == colReward) {
                role[c] = Role.REWARD;
            } else if (c == colTerminal) {
                role[c] = Role.TERMINAL;
            } else if (format.ignoredColumns().contains(n)) {
                role[c] = Role.IGNORED;
            } else if (n.endsWith(StateVariable.AT_T)) {
                role[c] = Role.STATE_T;
                String twin = n + "1";
                Integer c1 = index.get(twin);
                if (c1 == null || format.ignoredColumns().contains(twin)) {
                    throw InvalidInputException.at(file, kindOfColumn + " " + LogInput.quote(n) + " has no partner "
                            + LogInput.quote(twin) + " (a state variable needs its value at t and at t+1)"
                            + (c1 == null ? didYouMean(twin, n) : ""));
                }
                String base = n.substring(0, n.length() - StateVariable.AT_T.length());
                if (base.isBlank()) {
                    throw InvalidInputException.at(file, kindOfColumn + " " + LogInput.quote(n)
                            + " has no variable name before _t");
                }
                var[c] = bases.size();
                bases.add(base);
                ts.add(c);
                t1s.add(c1);
            } else if (n.endsWith(StateVariable.AT_T1)) {
                role[c] = Role.STATE_T1;
                String twin = n.substring(0, n.length() - 1);
                if (!index.containsKey(twin) || format.ignoredColumns().contains(twin)) {
                    throw InvalidInputException.at(file, kindOfColumn + " " + LogInput.quote(n) + " has no partner "
                            + LogInput.quote(twin) + " (a state variable needs its value at t and at t+1)"
                            + (index.containsKey(twin) ? "" : didYouMean(twin, n)));
                }
            } else {
                unknown.add(n);
            }
        }
        if (!unknown.isEmpty()) {
            throw unknownColumns(file, unknown, bases.isEmpty());
        }
        for (int c = 0; c < w; c++) {
            if (role[c] == Role.STATE_T1) {
                var[c] = var[index.get(names.get(c).substring(0, names.get(c).length() - 1))];
            }
        }
        if (bases.isEmpty()) {
            throw InvalidInputException.at(file, "no state variables (" + kindOfColumn
                    + "s named name_t and name_t1; " + listed() + ")");
        }
        colT = ts.stream().mapToInt(Integer::intValue).toArray();
        colT1 = t1s.stream().mapToInt(Integer::intValue).toArray();
        dict = new Interner[w];
        num = new Chunks.Doubles[w];
        codes = new Chunks.Ints[w];
        for (int c = 0; c < w; c++) {
            Kind k;
            if (role[c] == Role.IGNORED) {
                k = Kind.SKIPPED;
            } else if (role[c] == Role.TERMINAL) {
                k = Kind.NUMERIC; // 0 or 1, whatever its declared type: the readers parse its flags (TerminalFlags)
            } else if (declared != null) {
                k = declared[c];
            } else {
                k = role[c] == Role.ACTION ? Kind.NOMINAL : role[c] == Role.REWARD ? Kind.NUMERIC : Kind.UNDECIDED;
            }
            if (role[c] == Role.ACTION && k != Kind.NOMINAL) {
                throw InvalidInputException.at(file, "the action " + kindOfColumn + " " + LogInput.quote(names.get(c))
                        + " is not nominal");
            }
            if (role[c] == Role.REWARD && k != Kind.NUMERIC) {
                throw InvalidInputException.at(file, "the reward " + kindOfColumn + " " + LogInput.quote(names.get(c))
                        + " is not numeric");
            }
            kind[c] = k;
            if (k == Kind.NUMERIC) {
                num[c] = new Chunks.Doubles();
            } else if (k == Kind.NOMINAL || k == Kind.UNDECIDED) {
                codes[c] = new Chunks.Ints();
                dict[c] = new Interner();
            }
        }
        if (declared != null) {
            for (int v = 0; v < colT.length; v++) {
                if (kind[colT[v]] != kind[colT1[v]]) {
                    throw InvalidInputException.at(file, kindOfColumn + "s " + LogInput.quote(names.get(colT[v])) + " and "
                            + LogInput.quote(names.get(colT1[v])) + " must both be numeric or both nominal");
                }
            }
        }
        rowNum = new double[w];
        rowCode = new int[w];
        firstTextLine = new long[w];
        firstText = new String[w];
    }

    /** The index of the terminal column, -1 when the format names none; refuses a name not in the log. */
    private int terminalColumn(Map<String, Integer> index, LogFormat format, Path file) {
        String name = format.terminalColumn();
        if (name == null) {
            return -1;
        }
        Integer c = index.get(name);
        if (c == null) {
            throw InvalidInputException.at(file, "--terminal-col: no " + kindOfColumn + " named " + LogInput.quote(name)
                    + didYouMean(name, null) + " (" + listed() + ")");
        }
        return c;
    }

    /** Whether column {@code c} is the terminal column, whose values the readers parse as flags. */
    boolean isTerminal(int c) {
        return c == colTerminal;
    }

    /**
     * Every column that is neither a state variable nor the action nor the reward, in one error, so
     * that one --ignore-cols skips them all; a log without any {@code name_t} column is most likely
     * one row per time step, which is said, for the user to pair its rows (docs/logs.md).
     */
    private InvalidInputException unknownColumns(Path file, List<String> unknown, boolean noStateColumns) {
        StringBuilder quoted = new StringBuilder();
        StringBuilder flag = new StringBuilder();
        for (int i = 0; i < unknown.size(); i++) {
            String n = unknown.get(i);
            if (quoted.length() < 120) {
                quoted.append(i == 0 ? "" : ", ").append(LogInput.quote(n));
            } else if (quoted.charAt(quoted.length() - 1) != '…') {
                quoted.append(", …");
            }
            if (flag.length() < 120) {
                flag.append(i == 0 ? "" : ",").append(n);
            } else if (flag.charAt(flag.length() - 1) != '…') {
                flag.append(",…");
            }
        }
        String what = unknown.size() == 1 ? kindOfColumn + " " + quoted + " is" : kindOfColumn + "s " + quoted + " are";
        if (noStateColumns) {
            return InvalidInputException.at(file, "no " + kindOfColumn + " is a state variable at t and t+1 (name_t / "
                    + "name_t1): " + what + " not read; a log of one row per time step? Read it with --steps "
                    + "(and --episode-col NAME; docs/logs.md, 'A log of one row per step')");
        }
        return InvalidInputException.at(file, what + " neither a state variable (name_t / name_t1) nor the action "
                + LogInput.quote(format.actionColumn()) + " nor the reward " + LogInput.quote(format.rewardColumn())
                + "; skip " + (unknown.size() == 1 ? "it" : "them") + " with --ignore-cols " + flag);
    }

    /**
     * {@code "; is it 'X'?"} for the one column whose name is {@code want} but for case or for one
     * character (a header typo: {@code pose_y_tl} for {@code pose_y_t1}), other than {@code asking}
     * (the column whose partner is missing); empty when there is none or more than one.
     */
    private String didYouMean(String want, String asking) {
        String found = null;
        for (String n : names) {
            if (!n.equals(want) && !n.equals(asking) && !spoken(n) && (n.equalsIgnoreCase(want) || want.length() >= 3 && oneEditApart(n, want))) {
                if (found != null) {
                    return "";
                }
                found = n;
            }
        }
        return found == null ? "" : "; is it " + LogInput.quote(found) + "?";
    }

    /** Whether column {@code n} already has a role: the action, the reward, ignored, or one of a pair t / t+1. */
    private boolean spoken(String n) {
        List<String> all = List.of(names);
        return n.equals(format.actionColumn()) || n.equals(format.rewardColumn()) || format.ignoredColumns().contains(n)
                || n.endsWith(StateVariable.AT_T1) && all.contains(n.substring(0, n.length() - 1))
                || n.endsWith(StateVariable.AT_T) && all.contains(n + "1");
    }

    /** Whether one character replaced, inserted or deleted turns {@code a} into {@code b}. */
    static boolean oneEditApart(String a, String b) {
        int la = a.length();
        int lb = b.length();
        if (Math.abs(la - lb) > 1) {
            return false;
        }
        int i = 0;
        while (i < la && i < lb && a.charAt(i) == b.charAt(i)) {
            i++;
        }
        if (la == lb) {
            return a.substring(Math.min(i + 1, la)).equals(b.substring(Math.min(i + 1, lb)));
        }
        return la < lb ? a.substring(i).equals(b.substring(i + 1)) : a.substring(i + 1).equals(b.substring(i));
    }

    private String listed() {
        StringBuilder b = new StringBuilder("the " + kindOfColumn + "s are ");
        for (int c = 0; c < names.length && b.length() < 200; c++) {
            b.append(c == 0 ? "" : ", ").append(names[c]);
        }
        if (b.length() >= 200) {
            b.append(", …");
        }
        return b.toString();
    }

    /** The header ends here: what the memory estimate leaves out. */
    void headerDone() {
        headerBytes = in.bytesRead();
    }

    int width() {
        return names.length;
    }

    /**
     * Returns value {@code v} of column {@code c}, refused if the column is the reward and {@code v}
     * exceeds the largest reward magnitude ({@link TransitionDataset#MAX_REWARD}): the solvers sum
     * rewards over a horizon and square returns, and ±1e308 overflows to infinity there. The bytes it
     * was read from are quoted only for the message, since this runs once per value read.
     */
    double reward(int c, double v, byte[] src, int off, int len) {
        if (role[c] == Role.REWARD && !(Math.abs(v) <= TransitionDataset.MAX_REWARD)) {
            throw error(c, LogInput.quote(src, off, len) + " is beyond the largest reward magnitude, " + TransitionDataset.MAX_REWARD
                    + " (sums over a horizon and squares of returns must stay finite); rescale the rewards");
        }
        return v;
    }

    /** {@code file:line: attribute 'name': message}. */
    InvalidInputException error(int c, String message) {
        String m = kindOfColumn + " " + LogInput.quote(shown == null ? names[c] : shown[c]) + ": " + message;
        return valueLine == null ? in.error(m) : InvalidInputException.at(in.file(), valueLine[c], m);
    }

    /** The line the current row's value of column {@code c} was read from. */
    long lineOf(int c) {
        return valueLine == null ? in.line : valueLine[c];
    }

    /**
     * Turns an undecided CSV column into a numeric one (too many distinct numbers for a nominal
     * variable): its dictionary's numbers are parsed once and the stored codes become doubles.
     */
    void makeNumeric(int c) {
        Interner d = dict[c];
        double[] map = new double[d.size()];
        for (int i = 0; i < map.length; i++) {
            byte[] b = d.bytes(i);
            map[i] = StrictNumbers.parse(b, 0, b.length);
        }
        num[c] = codes[c].mapToDoubles(map);
        codes[c] = null;
        dict[c] = null;
        kind[c] = Kind.NUMERIC;
    }

    /** Stores the scratch row. */
    void commit() {
        for (int c = 0; c < names.length; c++) {
            switch (kind[c]) {
                case NUMERIC -> num[c].add(rowNum[c]);
                case NOMINAL, UNDECIDED -> codes[c].add(rowCode[c]);
                default -> {
                }
            }
        }
        rows++;
        if (rows == ESTIMATE_AFTER) {
            checkMemory();
        }
    }

    long rows() {
        return rows;
    }

    /** Whether a row with a missing value is skipped rather than refused. */
    boolean skipIncomplete() {
        return format.skipIncomplete();
    }

    /** Counts the row of {@code line} as skipped for a missing value. */
    void skipRow(long line) {
        if (skipped++ == 0) {
            firstSkippedLine = line;
        }
        rowMissing = false;
    }

    /** Bytes a row takes in the finished data set, plus the largest column while it is copied out. */
    private long bytesPerRow() {
        return 16L * bases.size() + 12 + 8;
    }

    /**
     * Estimates the rows of the whole file from its size and the rows so far, and refuses one that
     * cannot be held.
     */
    void checkMemory() {
        long size;
        try {
            size = Files.size(in.file());
        } catch (java.io.IOException e) {
            return;
        }
        long dataBytes = Math.max(1, in.bytesRead() - headerBytes);
        double perRow = (double) dataBytes / Math.max(1, rows);
        long estimate = (long) ((size - headerBytes) / perRow);
        refuseIfTooLarge(estimate, size);
    }

    private void refuseIfTooLarge(long estimatedRows, long fileBytes) {
        if (estimatedRows > Integer.MAX_VALUE - 16) {
            throw InvalidInputException.at(in.file(), String.format(Locale.ROOT,
                    "holds about %,d rows (%s); at most %,d rows can be learned from at once",
                    estimatedRows, megabytes(fileBytes), Integer.MAX_VALUE - 16));
        }
        long need = estimatedRows * bytesPerRow();
        Runtime rt = Runtime.getRuntime();
        long free = rt.maxMemory() - (rt.totalMemory() - rt.freeMemory());
        if (need > free) {
            throw InvalidInputException.at(in.file(), String.format(Locale.ROOT,
                    "about %,d rows (%s) need about %s of memory to hold, but only %s are free; "
                            + "give Java more memory, e.g. java -Xmx%dg -jar qualmdp.jar …",
                    estimatedRows, megabytes(fileBytes), megabytes(need), megabytes(free), suggestedGigabytes(need)));
        }
    }

    /** A heap that holds a log of {@code need} bytes and what learning builds on it (about twice as much again). */
    static long suggestedGigabytes(long need) {
        return Math.max(1, (long) Math.ceil(3.0 * need / (1L << 30)));
    }

    static String megabytes(long bytes) {
        if (bytes >= 10L << 30) {
            return String.format(Locale.ROOT, "%.0f GB", bytes / (double) (1L << 30));
        }
        if (bytes >= 1L << 30) {
            return String.format(Locale.ROOT, "%.1f GB", bytes / (double) (1L << 30));
        }
        return String.format(Locale.ROOT, "%.0f MB", bytes / (double) (1L << 20));
    }

    /** The refusal when the heap ran out while reading anyway. */
    InvalidInputException outOfMemory() {
        long fileBytes;
        try {
            fileBytes = Files.size(in.file());
        } catch (java.io.IOException e) {
            fileBytes = 0;
        }
        long need = Math.max(1, rows) * bytesPerRow() * Math.max(1, fileBytes) / Math.max(1, in.bytesRead());
        return InvalidInputException.at(in.file(), String.format(Locale.ROOT,
                "ran out of memory after %,d rows (%s file); give Java more memory, e.g. java -Xmx%dg -jar qualmdp.jar …",
                rows, megabytes(fileBytes), suggestedGigabytes(need)));
    }

    /**
     * The data set: nominal variables get the values of their t column, then those only seen at t+1;
     * an undecided CSV column is numeric.
     *
     * @param actionLabels the action's values in index order (ARFF: declared; CSV: first seen)
     */
    TransitionDataset build() {
        Path file = in.file();
        if (rows == 0) {
            throw InvalidInputException.at(file, skipped == 0 ? "holds no data rows"
                    : "holds no complete " + rowsAre.substring(0, rowsAre.length() - 1) + ": each of its " + skipped
                    + " " + rowsAre + " has a missing value");
        }
        if (skipped > 0) {
            notes.accept(String.format(Locale.ROOT, "skipped %,d of %,d %s for a missing value (--skip-incomplete), "
                    + "the first at line %d", skipped, skipped + rows, rowsAre, firstSkippedLine));
        }
        int k = bases.size();
        for (int v = 0; v < k; v++) {
            int ct = colT[v];
            int c1 = colT1[v];
            for (int c : new int[] {ct, c1}) {
                if (kind[c] == Kind.UNDECIDED) {
                    makeNumeric(c);
                }
            }
            if (kind[ct] != kind[c1]) {
                int text = kind[ct] == Kind.NOMINAL ? ct : c1;
                int number = text == ct ? c1 : ct;
                if (shown != null) {
                    throw InvalidInputException.at(file, firstTextLine[text], kindOfColumn + " "
                            + LogInput.quote(shown[text]) + " holds " + LogInput.quote(firstText[text])
                            + ", not a number, while its values in the rows that " + (text == ct ? "end" : "start")
                            + " a transition are all numbers: a state variable is numeric or nominal"
                            + (firstText[text].matches("[+-]?[0-9]+,[0-9]+") ? " (a decimal comma? numbers need a '.')" : ""));
                }
                throw InvalidInputException.at(file, firstTextLine[text], kindOfColumn + " " + LogInput.quote(names[text])
                        + " holds " + LogInput.quote(firstText[text]) + ", not a number, while "
                        + LogInput.quote(names[number]) + " is numeric: both must be numeric or both nominal"
                        + (firstText[text].matches("[+-]?[0-9]+,[0-9]+") ? " (a decimal comma? numbers need a '.')" : ""));
            }
        }
        for (int v = 0; v < k; v++) {
            refuseDecimalCommas(colT[v], colT1[v]);
        }
        List<StateVariable> vars = new ArrayList<>();
        double[][] mapT = new double[k][];
        double[][] mapT1 = new double[k][];
        for (int v = 0; v < k; v++) {
            int ct = colT[v];
            int c1 = colT1[v];
            if (kind[ct] == Kind.NUMERIC) {
                vars.add(StateVariable.numeric(bases.get(v)));
                continue;
            }
            List<String> union = new ArrayList<>(dict[ct].texts());
            Map<String, Integer> at = new HashMap<>();
            for (int i = 0; i < union.size(); i++) {
                at.put(union.get(i), i);
            }
            for (String s : dict[c1].texts()) {
                if (!at.containsKey(s)) {
                    at.put(s, union.size());
                    union.add(s);
                }
            }
            if (union.size() > MAX_NOMINAL_VALUES) {
                throw InvalidInputException.at(file, "state variable " + LogInput.quote(bases.get(v)) + " has "
                        + union.size() + " values, more than " + MAX_NOMINAL_VALUES);
            }
            mapT[v] = map(dict[ct].texts(), at);
            mapT1[v] = map(dict[c1].texts(), at);
            vars.add(StateVariable.nominal(bases.get(v), union));
        }
        for (StateVariable v : vars) {
            if (v.name().equals(QSTATE_FACTOR)) {
                throw InvalidInputException.at(file, "columns " + LogInput.quote(v.atT()) + " and "
                        + LogInput.quote(v.atT1()) + ": the state variable name " + QSTATE_FACTOR + " is the q-state "
                        + "factor's (Q_t, Q_t1 in qualified.arff and the DBNs); rename the columns");
            }
        }
        List<String> actions = dict[colAction].texts();
        TransitionSchema schema;
        try {
            schema = new TransitionSchema(vars, format.actionColumn(), actions, format.rewardColumn());
        } catch (IllegalArgumentException e) {
            throw InvalidInputException.at(file, e.getMessage());
        }
        double[][] t = new double[k][];
        double[][] t1 = new double[k][];
        for (int v = 0; v < k; v++) {
            t[v] = column(colT[v], mapT[v]);
            t1[v] = column(colT1[v], mapT1[v]);
        }
        int[] action = codes[colAction].toArray();
        double[] reward = num[colReward].toArray();
        TransitionDataset data = TransitionDataset.ofColumns(schema, t, t1, action, reward);
        return colTerminal < 0 ? data : data.withTerminals(num[colTerminal].toArray());
    }

    /** The name of the q-state factor of the qualified data ({@code qtree.Abstraction.Q}), not a state variable's. */
    static final String QSTATE_FACTOR = "Q";

    /** A number written with a decimal comma, as a European spreadsheet exports it ({@code 8140,5}). */
    private static final java.util.regex.Pattern DECIMAL_COMMA = java.util.regex.Pattern.compile("[+-]?[0-9]+,[0-9]+");

    /**
     * Refuses a CSV state column that was read as nominal only because its numbers have decimal
     * commas (a file separated by {@code ;} or tabs, as a European export writes it): every value of
     * the variable at t and at t+1 a number, with a dot or with a comma, and its first word one with a
     * comma. Read as nominal, a position
     * would become thousands of unordered labels, which no reward tree can split by value.
     */
    private void refuseDecimalCommas(int ct, int c1) {
        if (kind[ct] != Kind.NOMINAL || kind[c1] != Kind.NOMINAL || csvDelimiter == ',') {
            return;
        }
        int c = -1;
        for (int x : new int[] {ct, c1}) {
            if (firstText[x] != null && DECIMAL_COMMA.matcher(firstText[x]).matches()
                    && (c < 0 || firstTextLine[x] < firstTextLine[c])) {
                c = x;
            }
            for (String s : dict[x].texts()) {
                if (!DECIMAL_COMMA.matcher(s).matches() && Double.isNaN(StrictNumbers.parse(s))) {
                    return;
                }
            }
        }
        if (c < 0) {
            return;
        }
        throw InvalidInputException.at(in.file(), firstTextLine[c], kindOfColumn + " " + LogInput.quote(names[c])
                + ": " + LogInput.quote(firstText[c]) + " has a decimal comma, so the column would be read as nominal "
                + "labels, not numbers; numbers need a '.' (convert the file's decimal commas first)");
    }

    private double[] column(int c, double[] map) {
        double[] out = map == null ? num[c].toArray() : codes[c].toDoubles(map);
        num[c] = null;
        codes[c] = null;
        return out;
    }

    private static double[] map(List<String> from, Map<String, Integer> to) {
        double[] m = new double[from.size()];
        for (int i = 0; i < m.length; i++) {
            m[i] = to.get(from.get(i));
        }
        return m;
    }
}
