package io.github.qualmdp.data;

import io.github.qualmdp.files.InvalidInputException;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * Reads a CSV transition log in one pass into a {@link LogTable}: a header line of column names,
 * then one transition per line. The delimiter is given ({@link LogFormat#delimiter()}) or detected
 * as the most frequent of {@code , ; TAB |} in the header; fields are trimmed and may be quoted
 * ({@code "a,b"}, {@code ""} for a quote, on one line). The action column is nominal, the reward
 * numeric; a state variable's column is nominal when one of its values is not a number (its values
 * in order of first appearance), numeric otherwise — a column that held more than
 * {@link LogTable#UNDECIDED_LIMIT} distinct numbers is numeric from then on, and a later word in it
 * is an error. Every error names the file, the line and the column; an empty field, {@code ?} or
 * {@code NaN} (any case) is a missing value, which is an error.
 */
final class CsvLogReader {
    private final LogInput in;
    private final byte[] b;
    private char delimiter;
    private final byte[] tok = new byte[LogInput.MAX_TOKEN];
    /** The current field: in {@code src[off..off+len)}. */
    private byte[] src;
    private int off;
    private int len;
    private int p;

    private CsvLogReader(LogInput in) {
        this.in = in;
        this.b = in.buf;
    }

    static TransitionDataset read(Path file, LogFormat format, java.util.function.Consumer<String> notes) {
        try (LogInput in = new LogInput(file)) {
            return new CsvLogReader(in).read(format, notes);
        }
    }

    private TransitionDataset read(LogFormat format, java.util.function.Consumer<String> notes) {
        boolean header = false;
        while (in.nextLine()) {
            if (in.truncated) {
                throw in.error("the header line is longer than " + LogInput.MAX_LINE + " bytes");
            }
            if (!in.blank()) {
                header = true;
                break;
            }
        }
        if (!header) {
            throw InvalidInputException.at(in.file(), 1, "empty file, expected a header line of column names");
        }
        delimiter = format.delimiter() != null ? format.delimiter() : detect();
        List<byte[]> raw = new ArrayList<>();
        p = in.pos;
        while (true) {
            if (raw.size() == LogTable.MAX_COLUMNS) {
                throw in.error("more than " + LogTable.MAX_COLUMNS + " columns");
            }
            boolean more = field(raw.size(), null);
            raw.add(java.util.Arrays.copyOfRange(src, off, off + len));
            if (!more) {
                break;
            }
        }
        if (raw.size() == 1) {
            throw in.error("the header holds one column, " + LogInput.quote(raw.get(0), 0, raw.get(0).length)
                    + (format.delimiter() == null ? ": no delimiter (, ; tab |) found; give it with --delimiter"
                    : ": no delimiter " + shownDelimiter() + " in it; --delimiter sets another or auto"));
        }
        List<String> names = new ArrayList<>();
        String[] problem = new String[1];
        for (byte[] f : raw) {
            String name = LogInput.text(f, 0, f.length, problem);
            if (name == null) {
                throw in.error("the name of column " + (names.size() + 1) + ", " + LogInput.quote(f, 0, f.length)
                        + ", holds " + problem[0]);
            }
            if (name.isEmpty()) {
                throw in.error("column " + (names.size() + 1) + " has no name");
            }
            names.add(name);
        }
        if (format.steps()) {
            return readSteps(format, names, notes);
        }
        LogTable t = new LogTable(in, names, null, format, "column");
        t.csvDelimiter = delimiter;
        t.notes = notes;
        t.headerDone();
        try {
            rows(t);
        } catch (OutOfMemoryError e) {
            throw t.outOfMemory();
        }
        return t.build();
    }

    /** A log of one row per step: the file's column names, set once its header is read (for messages). */
    private String[] stepNames;

    /**
     * A log of one row per time step ({@link LogFormat#steps()}): every row is paired with the next
     * row of its episode into one transition, {@code v_t} from the earlier row, {@code v_t1} from the
     * later, the action and the reward from the earlier (the command sent in that state, and that
     * state's reward); the last row of an episode starts no transition, so its action and reward are
     * not read. The transitions go into a {@link LogTable} of the transition columns
     * {@code v_t…, action, v_t1…, reward}, exactly as the same pairs written as a transition log
     * would, so that both give the same data set. An episode's rows must be consecutive, and an
     * episode needs two rows; a row's episode must be given. With {@link LogFormat#skipIncomplete()} a
     * transition that needs a missing value is skipped, not the row: a row whose state has one starts
     * and ends no transition, a row whose action or reward has one starts none.
     */
    private TransitionDataset readSteps(LogFormat format, List<String> names, java.util.function.Consumer<String> notes) {
        int w = names.size();
        java.util.Map<String, Integer> index = new java.util.HashMap<>();
        for (int c = 0; c < w; c++) {
            Integer before = index.put(names.get(c), c);
            if (before != null) {
                throw in.error("columns " + (before + 1) + " and " + (c + 1) + " are both named "
                        + LogInput.quote(names.get(c)));
            }
        }
        String listed = "the columns are " + shortList(names);
        Integer a = index.get(format.actionColumn());
        Integer r = index.get(format.rewardColumn());
        String ep = format.episodeColumn();
        if (a == null) {
            throw in.error("no column named " + LogInput.quote(format.actionColumn()) + " for the action (" + listed
                    + "; name it with --action-col)");
        }
        if (r == null) {
            throw in.error("no column named " + LogInput.quote(format.rewardColumn()) + " for the reward (" + listed
                    + "; name it with --reward-col, or give the delimiter with --delimiter)");
        }
        if (ep != null && !index.containsKey(ep)) {
            throw in.error("--steps: no column named " + LogInput.quote(ep) + " for the episode (" + listed
                    + "; name it with --episode-col, or leave --episode-col out when the whole file is one episode)");
        }
        for (String ig : format.ignoredColumns()) {
            if (!index.containsKey(ig)) {
                throw in.error("--ignore-cols: no column named " + LogInput.quote(ig) + " (" + listed + ")");
            }
        }
        int episode = ep == null ? -1 : index.get(ep);
        int end = terminalOfSteps(format, index, listed);
        List<Integer> state = new ArrayList<>();
        for (int c = 0; c < w; c++) {
            if (c != a && c != r && c != episode && c != end && !format.ignoredColumns().contains(names.get(c))) {
                state.add(c);
            }
        }
        if (state.isEmpty()) {
            throw in.error("--steps: no state variables: every column is the action, the reward, the episode or "
                    + "ignored (" + listed + ")");
        }
        for (int c : state) {
            String n = names.get(c);
            Integer c1 = index.get(n + "1");
            if (n.endsWith(StateVariable.AT_T) && c1 != null && state.contains(c1)) {
                throw in.error("--steps: the columns " + LogInput.quote(n) + " and " + LogInput.quote(n + "1")
                        + " are a state variable at t and t+1: this is a log of one row per transition; read it "
                        + "without --steps");
            }
        }
        int k = state.size();
        // the transition columns: v_t…, action, v_t1…, reward (and the terminal flag); each from a step column of
        // the earlier row or the later
        List<String> pairNames = new ArrayList<>();
        int width = 2 * k + 2 + (end >= 0 ? 1 : 0);
        int[] from = new int[width];
        boolean[] earlier = new boolean[width];
        String[] shown = new String[width];
        if (end >= 0) {
            from[width - 1] = end; // the flag of the earlier row: its next state ended the episode
            earlier[width - 1] = true;
        }
        for (int v = 0; v < k; v++) {
            from[v] = state.get(v);
            earlier[v] = true;
            from[k + 1 + v] = state.get(v);
        }
        from[k] = a;
        earlier[k] = true;
        from[2 * k + 1] = r;
        earlier[2 * k + 1] = true;
        for (int c = 0; c < from.length; c++) {
            String n = names.get(from[c]);
            shown[c] = n;
            pairNames.add(c == k || c >= 2 * k + 1 ? n : n + (earlier[c] ? StateVariable.AT_T : StateVariable.AT_T1));
        }
        stepNames = names.toArray(new String[0]);
        LogTable t = new LogTable(in, pairNames, null, format.withIgnored(List.of()), "column");
        t.csvDelimiter = delimiter;
        t.notes = notes;
        t.shown = shown;
        t.valueLine = new long[from.length];
        t.rowsAre = "transitions";
        t.headerDone();
        try {
            steps(t, w, episode, from, earlier);
        } catch (OutOfMemoryError e) {
            throw t.outOfMemory();
        }
        return t.build();
    }

    /** The step column of the terminal flag, -1 when none is named; refuses a name not in the header. */
    private int terminalOfSteps(LogFormat format, java.util.Map<String, Integer> index, String listed) {
        String name = format.terminalColumn();
        if (name == null) {
            return -1;
        }
        Integer c = index.get(name);
        if (c == null) {
            throw in.error("--terminal-col: no column named " + LogInput.quote(name) + " (" + listed + ")");
        }
        return c;
    }

    private static String shortList(List<String> names) {
        StringBuilder b = new StringBuilder();
        for (int c = 0; c < names.size() && b.length() < 200; c++) {
            b.append(c == 0 ? "" : ", ").append(names.get(c));
        }
        return b.length() >= 200 ? b + ", …" : b.toString();
    }

    private void steps(LogTable t, int w, int episode, int[] from, boolean[] earlier) {
        String[] problem = new String[1];
        StepRow prev = new StepRow(w);
        StepRow cur = new StepRow(w);
        boolean any = false;
        long rowsOfEpisode = 0;
        String current = null;
        java.util.Map<String, Long> ended = new java.util.HashMap<>();
        while (in.nextLine()) {
            if (in.blank()) {
                continue;
            }
            cur.used = 0;
            cur.line = in.line;
            p = in.pos;
            for (int c = 0; c < w; c++) {
                rowField(c, w, null);
                cur.set(c, src, off, len);
            }
            if (in.truncated) {
                throw in.lineTooLong();
            }
            if (episode >= 0) {
                src = cur.buf;
                off = cur.off[episode];
                len = cur.len[episode];
                if (missing()) {
                    throw in.error("column " + LogInput.quote(stepNames[episode]) + ": missing episode "
                            + LogInput.quote(src, off, len) + " (a step row needs its episode to be paired, even with "
                            + "--skip-incomplete)");
                }
            }
            if (any && (episode < 0 || prev.sameField(cur, episode))) {
                rowsOfEpisode++;
                transition(t, prev, cur, from, earlier, problem);
            } else {
                if (any) {
                    endEpisode(prev, current, rowsOfEpisode, episode);
                    ended.put(current, prev.line);
                }
                if (episode >= 0) {
                    current = LogInput.text(cur.buf, cur.off[episode], cur.len[episode], problem);
                    if (current == null) {
                        throw in.error("column " + LogInput.quote(stepNames[episode]) + ": the value "
                                + LogInput.quote(cur.buf, cur.off[episode], cur.len[episode]) + " holds " + problem[0]);
                    }
                    Long at = ended.get(current);
                    if (at != null) {
                        throw in.error("column " + LogInput.quote(stepNames[episode]) + ": episode "
                                + LogInput.quote(current) + " starts again here after its rows ended at line " + at
                                + "; an episode's rows must be consecutive, in time order, so that each is paired "
                                + "with the next step (sort the log by episode, then time)");
                    }
                }
                rowsOfEpisode = 1;
            }
            StepRow x = prev;
            prev = cur;
            cur = x;
            any = true;
        }
        if (any) {
            endEpisode(prev, current, rowsOfEpisode, episode);
        }
    }

    /** Refuses an episode of one row: it gives no transition, most likely a wrong episode column. */
    private void endEpisode(StepRow last, String current, long rowsOfEpisode, int episode) {
        if (rowsOfEpisode > 1) {
            return;
        }
        if (episode < 0) {
            throw InvalidInputException.at(in.file(), last.line, "--steps: the log holds one step row; a transition "
                    + "pairs a row with the next one, so it needs two rows or more");
        }
        throw InvalidInputException.at(in.file(), last.line, "column " + LogInput.quote(stepNames[episode])
                + ": episode " + LogInput.quote(current) + " has one row, this one; a transition pairs a row with the "
                + "next row of its episode, so an episode needs two rows or more (is " + LogInput.quote(stepNames[episode])
                + " the episode, not a time stamp or a step counter?)");
    }

    /** Stores the transition from step row {@code a} to step row {@code b} (or skips it for a missing value). */
    private void transition(LogTable t, StepRow a, StepRow b, int[] from, boolean[] earlier, String[] problem) {
        if (t.skipIncomplete()) {
            for (int c = 0; c < from.length; c++) {
                StepRow r = earlier[c] ? a : b;
                src = r.buf;
                off = r.off[from[c]];
                len = r.len[from[c]];
                if (missing()) {
                    t.skipRow(b.line);
                    return;
                }
            }
        }
        for (int c = 0; c < from.length; c++) {
            StepRow r = earlier[c] ? a : b;
            src = r.buf;
            off = r.off[from[c]];
            len = r.len[from[c]];
            t.valueLine[c] = r.line;
            cell(t, c, problem);
        }
        t.commit();
    }

    /** The most frequent candidate outside quotes in the header line (the first on a tie). */
    private char detect() {
        String cands = LogFormat.DETECTED_DELIMITERS;
        int[] count = new int[cands.length()];
        boolean quoted = false;
        for (int i = in.pos; i < in.end; i++) {
            byte c = b[i];
            if (c == '"') {
                quoted = !quoted;
            } else if (!quoted) {
                int k = cands.indexOf(c);
                if (k >= 0) {
                    count[k]++;
                }
            }
        }
        int best = 0;
        for (int k = 1; k < count.length; k++) {
            if (count[k] > count[best]) {
                best = k;
            }
        }
        return cands.charAt(best);
    }

    private String shownDelimiter() {
        return delimiter == '\t' ? "(tab)" : "'" + delimiter + "'";
    }

    private void rows(LogTable t) {
        int w = t.width();
        String[] problem = new String[1];
        while (in.nextLine()) {
            if (in.blank()) {
                continue;
            }
            if (t.skipIncomplete() && incomplete(t, w)) {
                t.skipRow(in.line);
                continue;
            }
            p = in.pos;
            for (int c = 0; c < w; c++) {
                rowField(c, w, t);
                cell(t, c, problem);
            }
            if (in.truncated) {
                throw in.lineTooLong();
            }
            t.commit();
        }
    }

    /** Reads field {@code c} of a data row of {@code w} fields, refusing a row of another number of fields. */
    private void rowField(int c, int w, LogTable t) {
        boolean more = field(c, t);
        if (!more && c < w - 1) {
            if (in.truncated) {
                throw in.lineTooLong();
            }
            throw in.error((c + 1) + (c == 0 ? " field" : " fields") + ", the header has " + w
                    + (c == 0 ? " (is the delimiter " + shownDelimiter() + " right? --delimiter sets it)" : ""));
        }
        if (more && c == w - 1) {
            throw in.error("more than " + w + " fields, the header has " + w);
        }
        if (!more && in.truncated) {
            throw in.lineTooLong();
        }
    }

    private void cell(LogTable t, int c, String[] problem) {
        LogTable.Kind k = t.kind[c];
        if (k == LogTable.Kind.SKIPPED) {
            return;
        }
        if (len == 0 || len == 1 && src[off] == '?') {
            throw t.error(c, len == 0 ? "missing value (an empty field; a transition needs every value)"
                    : "missing value '?' (a transition needs every value)");
        }
        if (isNaN()) {
            // a logger's missing number: in a column still undecided it would otherwise become a label
            throw t.error(c, "missing value " + LogInput.quote(src, off, len) + " (a NaN; a transition needs every "
                    + "value: drop the row or fill it in)");
        }
        if (t.isTerminal(c)) {
            t.rowNum[c] = flag(t, c);
            return;
        }
        switch (k) {
            case NUMERIC -> t.rowNum[c] = number(t, c);
            case NOMINAL -> t.rowCode[c] = intern(t, c, problem);
            case UNDECIDED -> {
                double v = StrictNumbers.parse(src, off, len);
                if (Double.isInfinite(v)) {
                    throw t.error(c, LogInput.quote(src, off, len) + " is beyond the range of a double");
                }
                if (Double.isNaN(v)) {
                    t.kind[c] = LogTable.Kind.NOMINAL;
                    t.firstTextLine[c] = t.lineOf(c);
                    t.rowCode[c] = intern(t, c, problem);
                    t.firstText[c] = t.dict[c].text(t.rowCode[c]);
                    return;
                }
                Interner d = t.dict[c];
                int code = d.find(src, off, len);
                if (code < 0) {
                    if (d.size() == LogTable.UNDECIDED_LIMIT) {
                        t.makeNumeric(c);
                        t.rowNum[c] = v;
                        return;
                    }
                    code = d.add(src, off, len, new String(src, off, len, java.nio.charset.StandardCharsets.ISO_8859_1));
                }
                t.rowCode[c] = code;
            }
            default -> {
            }
        }
    }

    /**
     * Whether the line, of the header's number of fields, has a missing value in a column that is
     * read; looked at before any value is stored, so that a skipped row adds no label to a column.
     * A line of another number of fields is not incomplete: it is refused as it would be anyway.
     */
    private boolean incomplete(LogTable t, int w) {
        p = in.pos;
        boolean missing = false;
        for (int c = 0; c < w; c++) {
            boolean more = field(c, t);
            if (more != (c < w - 1)) {
                return false;
            }
            if (t.kind[c] != LogTable.Kind.SKIPPED && missing()) {
                missing = true;
            }
        }
        return missing && !in.truncated;
    }

    /** The field is a missing value: empty, {@code ?} or a {@code NaN}. */
    private boolean missing() {
        return len == 0 || len == 1 && src[off] == '?' || isNaN();
    }

    /** The field is {@code NaN} in any case, with an optional sign, as loggers write a missing number. */
    private boolean isNaN() {
        int i = off;
        int n = len;
        if (n == 4 && (src[i] == '-' || src[i] == '+')) {
            i++;
            n--;
        }
        return n == 3 && (src[i] | 0x20) == 'n' && (src[i + 1] | 0x20) == 'a' && (src[i + 2] | 0x20) == 'n';
    }

    private double flag(LogTable t, int c) {
        int f = TerminalFlags.parse(src, off, len);
        if (f < 0) {
            throw t.error(c, LogInput.quote(src, off, len) + ": " + TerminalFlags.EXPECTED);
        }
        return f;
    }

    private double number(LogTable t, int c) {
        double v = StrictNumbers.parse(src, off, len);
        if (Double.isNaN(v)) {
            String hint = "";
            if (t.dict[c] == null && t.role[c] != LogTable.Role.REWARD && t.rows() >= LogTable.UNDECIDED_LIMIT) {
                hint = " (the column held more than " + LogTable.UNDECIDED_LIMIT
                        + " distinct numbers before this line, so it is numeric)";
            }
            if (delimiter != ',' && decimalComma()) {
                hint = " (a decimal comma? numbers need a '.')";
            }
            throw t.error(c, LogInput.quote(src, off, len) + " is not a number" + hint);
        }
        if (Double.isInfinite(v)) {
            throw t.error(c, LogInput.quote(src, off, len) + " is beyond the range of a double");
        }
        return t.reward(c, v, src, off, len);
    }

    private boolean decimalComma() {
        boolean comma = false;
        for (int i = off; i < off + len; i++) {
            byte x = src[i];
            if (x == ',') {
                comma = true;
            } else if (!(x >= '0' && x <= '9' || x == '-' || x == '+')) {
                return false;
            }
        }
        return comma;
    }

    private int intern(LogTable t, int c, String[] problem) {
        Interner d = t.dict[c];
        int code = d.find(src, off, len);
        if (code >= 0) {
            return code;
        }
        String text = LogInput.text(src, off, len, problem);
        if (text == null) {
            throw t.error(c, "the value " + LogInput.quote(src, off, len) + " holds " + problem[0]);
        }
        if (d.size() == LogTable.MAX_NOMINAL_VALUES) {
            throw t.error(c, "more than " + LogTable.MAX_NOMINAL_VALUES + " distinct values (an id or a timestamp? "
                    + "skip it with --ignore-cols " + t.names[c] + ")");
        }
        return d.add(src, off, len, text);
    }

    /**
     * Reads field {@code c} from {@code p} into {@code src/off/len}, trimmed and unquoted.
     *
     * @return true when a delimiter follows (more fields on the line)
     */
    private boolean field(int c, LogTable t) {
        int e = in.end;
        byte d = (byte) delimiter;
        while (p < e && (b[p] == ' ' || b[p] == '\t' && d != '\t')) {
            p++;
        }
        if (p < e && b[p] == '"') {
            int from = p;
            p++;
            int n = 0;
            while (true) {
                if (p >= e) {
                    if (in.truncated) {
                        throw tooLongOrLine(c, t, n);
                    }
                    throw fieldError(c, t, "the quote " + LogInput.quote(b, from, e - from) + " is not closed on its line");
                }
                byte x = b[p++];
                if (x == '"') {
                    if (p < e && b[p] == '"') {
                        p++;
                    } else {
                        break;
                    }
                }
                if (n == tok.length) {
                    throw fieldError(c, t, "a field longer than " + LogInput.MAX_TOKEN + " bytes: "
                            + LogInput.start(tok, 0, n));
                }
                tok[n++] = x;
            }
            src = tok;
            off = 0;
            len = n;
            while (p < e && (b[p] == ' ' || b[p] == '\t' && d != '\t')) {
                p++;
            }
            if (p < e && b[p] != d) {
                throw fieldError(c, t, "text after the closing quote: " + LogInput.quote(b, p, e - p));
            }
        } else {
            int from = p;
            while (p < e && b[p] != d) {
                p++;
            }
            int to = p;
            while (to > from && (b[to - 1] == ' ' || b[to - 1] == '\t' && d != '\t')) {
                to--;
            }
            src = b;
            off = from;
            len = to - from;
            if (len > LogInput.MAX_TOKEN) {
                throw fieldError(c, t, "a field longer than " + LogInput.MAX_TOKEN + " bytes: " + LogInput.start(b, from, len));
            }
        }
        if (p < e) {
            p++; // the delimiter
            return true;
        }
        return false;
    }

    private InvalidInputException tooLongOrLine(int c, LogTable t, int n) {
        if (n >= LogInput.MAX_TOKEN) {
            return fieldError(c, t, "a field longer than " + LogInput.MAX_TOKEN + " bytes");
        }
        return in.lineTooLong();
    }

    private InvalidInputException fieldError(int c, LogTable t, String message) {
        if (t != null && c < t.width()) {
            return t.error(c, message);
        }
        if (stepNames != null && c < stepNames.length) {
            return in.error("column " + LogInput.quote(stepNames[c]) + ": " + message);
        }
        return in.error((t == null ? "header, column " + (c + 1) : "field " + (c + 1)) + ": " + message);
    }
}
