package io.github.qualmdp.data;

import io.github.qualmdp.files.InvalidInputException;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;

/**
 * Reads an ARFF transition log in one pass into a {@link LogTable}, with Weka's ARFF syntax as
 * its {@code ArffLoader} reads it: {@code %} comments, values separated by commas or blanks, names
 * and values in single or double quotes with backslash escapes, sparse rows ({@code {i v, …}},
 * omitted values 0 or the first label). Attributes are numeric ({@code numeric}, {@code real},
 * {@code integer}) or nominal; a string or date attribute only when it is ignored. Not accepted,
 * each an error naming the line: a missing value {@code ?} (a transition needs every value), an
 * instance weight, a value that is not a strict number ({@link StrictNumbers}) or not a declared
 * label, a header without {@code @data}, duplicate names or labels, and anything beyond the limits
 * ({@link LogInput#MAX_TOKEN} per token, {@link LogInput#MAX_LINE} per line, {@link #MAX_HEADER}
 * bytes of header, {@link LogTable#MAX_COLUMNS} attributes, {@link LogTable#MAX_NOMINAL_VALUES}
 * labels).
 */
final class ArffLogReader {
    /** Most bytes of header. */
    static final long MAX_HEADER = 64L << 20;

    private static final int EOL = 0;
    private static final int WORD = 1;
    private static final int QUOTED = 2;
    private static final int OPEN = 3;
    private static final int CLOSE = 4;

    private final LogInput in;
    private final byte[] b;
    private int p;
    /** The current token: a word in {@code b[start..stop)}, a quoted one unescaped in {@code tok[0..tokLen)}. */
    private int type;
    private int start;
    private int stop;
    private final byte[] tok = new byte[LogInput.MAX_TOKEN];
    private int tokLen;
    /** The attribute whose value is read next (for messages), or null in the header. */
    private String context;

    /** A token beyond {@link LogInput#MAX_TOKEN}. */
    private static final class TokenTooLong extends InvalidInputException {
        private static final long serialVersionUID = 1L;

        TokenTooLong(String message) {
            super(message);
        }
    }

    private ArffLogReader(LogInput in) {
        this.in = in;
        this.b = in.buf;
    }

    static TransitionDataset read(Path file, LogFormat format, java.util.function.Consumer<String> notes) {
        try (LogInput in = new LogInput(file)) {
            return new ArffLogReader(in).read(format, notes);
        }
    }

    private TransitionDataset read(LogFormat format, java.util.function.Consumer<String> notes) {
        List<String> names = new ArrayList<>();
        List<LogTable.Kind> kinds = new ArrayList<>();
        List<List<byte[]>> labels = new ArrayList<>();
        List<List<String>> labelTexts = new ArrayList<>();
        boolean data = false;
        while (!data && in.nextLine()) {
            if (in.bytesRead() > MAX_HEADER) {
                throw in.error("the header is longer than " + MAX_HEADER + " bytes");
            }
            if (in.truncated) {
                throw in.lineTooLong();
            }
            p = in.pos;
            if (next() == EOL) {
                continue;
            }
            String keyword = type == WORD ? ascii(start, stop).toLowerCase(Locale.ROOT) : "";
            switch (keyword) {
                case "@relation" -> {
                    if (next() != WORD && type != QUOTED) {
                        throw in.error("@relation without a name");
                    }
                }
                case "@attribute" -> attribute(names, kinds, labels, labelTexts, format);
                case "@data" -> data = true;
                default -> throw in.error("expected @relation, @attribute or @data, found " + shown());
            }
        }
        if (!data) {
            throw InvalidInputException.at(in.file(), in.line == 0 ? "is empty, expected an ARFF header"
                    : "ends at line " + in.line + " before its @data line (is the header cut short?)");
        }
        if (names.isEmpty()) {
            throw in.error("@data before any @attribute");
        }
        LogTable t = new LogTable(in, names, kinds.toArray(new LogTable.Kind[0]), format, "attribute");
        t.notes = notes;
        for (int c = 0; c < names.size(); c++) {
            if (t.kind[c] == LogTable.Kind.NOMINAL) {
                List<byte[]> ls = labels.get(c);
                for (int i = 0; i < ls.size(); i++) {
                    t.dict[c].add(ls.get(i), 0, ls.get(i).length, labelTexts.get(c).get(i));
                }
            }
        }
        t.headerDone();
        try {
            rows(t);
        } catch (OutOfMemoryError e) {
            throw t.outOfMemory();
        }
        return t.build();
    }

    private void attribute(List<String> names, List<LogTable.Kind> kinds, List<List<byte[]>> labels,
                           List<List<String>> labelTexts, LogFormat format) {
        if (names.size() == LogTable.MAX_COLUMNS) {
            throw in.error("more than " + LogTable.MAX_COLUMNS + " attributes");
        }
        if (next() != WORD && type != QUOTED) {
            throw in.error("@attribute without a name");
        }
        String name = text("attribute name");
        boolean ignored = format.ignoredColumns().contains(name);
        int ty = next();
        List<byte[]> ls = new ArrayList<>();
        List<String> ts = new ArrayList<>();
        LogTable.Kind kind;
        if (ty == OPEN) {
            Set<String> seen = new HashSet<>();
            while (true) {
                int v = next();
                if (v == CLOSE) {
                    break;
                }
                if (v == EOL) {
                    throw in.error("the values of attribute " + LogInput.quote(name) + " are not closed by '}'");
                }
                if (v == OPEN) {
                    throw in.error("'{' inside the values of attribute " + LogInput.quote(name));
                }
                String label = text("value of attribute " + LogInput.quote(name));
                if (!seen.add(label)) {
                    throw in.error("attribute " + LogInput.quote(name) + " lists the value " + LogInput.quote(label)
                            + " twice");
                }
                if (ls.size() == LogTable.MAX_NOMINAL_VALUES) {
                    throw in.error("attribute " + LogInput.quote(name) + " has more than "
                            + LogTable.MAX_NOMINAL_VALUES + " values");
                }
                ls.add(bytes());
                ts.add(label);
            }
            if (ls.isEmpty()) {
                throw in.error("attribute " + LogInput.quote(name) + " has no values between '{' and '}'");
            }
            kind = LogTable.Kind.NOMINAL;
            if (next() != EOL) {
                throw in.error("unexpected " + shown() + " after the values of attribute " + LogInput.quote(name));
            }
        } else if (ty == WORD) {
            String tn = ascii(start, stop).toLowerCase(Locale.ROOT);
            switch (tn) {
                case "numeric", "real", "integer" -> {
                    kind = LogTable.Kind.NUMERIC;
                    if (next() != EOL) {
                        throw in.error("unexpected " + shown() + " after the type of attribute " + LogInput.quote(name));
                    }
                }
                case "string", "date" -> {
                    if (!ignored) {
                        throw in.error("attribute " + LogInput.quote(name) + " is of type " + tn
                                + "; a log's attributes are numeric or nominal (skip it with --ignore-cols " + name + ")");
                    }
                    kind = LogTable.Kind.SKIPPED;
                }
                default -> throw in.error("attribute " + LogInput.quote(name) + " has the unknown type " + shown()
                        + " (expected numeric, real, integer or {values})");
            }
        } else {
            throw in.error("attribute " + LogInput.quote(name) + " has no type");
        }
        names.add(name);
        kinds.add(kind);
        labels.add(ls);
        labelTexts.add(ts);
    }

    private void rows(LogTable t) {
        int w = t.width();
        while (in.nextLine()) {
            if (in.truncated) {
                throw tooLong(t);
            }
            p = in.pos;
            context = t.names[0];
            int ty = next();
            if (ty == EOL) {
                continue;
            }
            if (ty == OPEN) {
                sparse(t);
            } else {
                for (int c = 0; c < w; c++) {
                    if (c > 0) {
                        context = t.names[c];
                        ty = next();
                    }
                    if (ty == EOL) {
                        throw in.error(c + " values, expected " + w);
                    }
                    if (ty == OPEN || ty == CLOSE) {
                        throw in.error("unexpected '" + (ty == OPEN ? '{' : '}') + "' where the value of "
                                + LogInput.quote(t.names[c]) + " belongs");
                    }
                    value(t, c);
                }
                end(t);
            }
            if (t.rowMissing) {
                t.skipRow(in.line);
                continue;
            }
            t.commit();
        }
    }

    private void sparse(LogTable t) {
        int w = t.width();
        java.util.Arrays.fill(t.rowNum, 0);
        java.util.Arrays.fill(t.rowCode, 0);
        boolean[] given = new boolean[w];
        while (true) {
            int ty = next();
            if (ty == CLOSE) {
                break;
            }
            if (ty != WORD) {
                throw in.error("a sparse row needs 'index value' pairs and a closing '}'");
            }
            double idx = StrictNumbers.parse(b, start, stop - start);
            if (!(idx >= 0 && idx < w && idx == Math.rint(idx))) {
                throw in.error("sparse index " + shown() + " is not an attribute index in [0, " + w + ")");
            }
            int c = (int) idx;
            context = t.names[c];
            if (given[c]) {
                throw in.error("sparse row gives attribute " + c + " twice");
            }
            given[c] = true;
            ty = next();
            if (ty != WORD && ty != QUOTED) {
                throw in.error("sparse index " + c + " has no value");
            }
            value(t, c);
        }
        end(t);
    }

    private void end(LogTable t) {
        int ty = next();
        if (ty == OPEN) {
            throw in.error("instance weights ({…}) are not supported in a transition log");
        }
        if (ty != EOL) {
            throw in.error("more than " + t.width() + " values");
        }
    }

    private void value(LogTable t, int c) {
        if (t.kind[c] == LogTable.Kind.SKIPPED) {
            return;
        }
        byte[] src = type == QUOTED ? tok : b;
        int off = type == QUOTED ? 0 : start;
        int len = type == QUOTED ? tokLen : stop - start;
        if (type == WORD && len == 1 && b[off] == '?') {
            if (t.skipIncomplete()) {
                t.rowMissing = true;
                return;
            }
            throw t.error(c, "missing value '?' (a transition needs every value)");
        }
        if (t.isTerminal(c)) {
            int f = TerminalFlags.parse(src, off, len);
            if (f < 0) {
                throw t.error(c, LogInput.quote(src, off, len) + ": " + TerminalFlags.EXPECTED);
            }
            t.rowNum[c] = f;
            return;
        }
        switch (t.kind[c]) {
            case NUMERIC -> {
                double v = StrictNumbers.parse(src, off, len);
                if (Double.isNaN(v)) {
                    throw t.error(c, LogInput.quote(src, off, len) + " is not a number");
                }
                if (Double.isInfinite(v)) {
                    throw t.error(c, LogInput.quote(src, off, len) + " is beyond the range of a double");
                }
                t.rowNum[c] = t.reward(c, v, src, off, len);
            }
            case NOMINAL -> {
                int code = t.dict[c].find(src, off, len);
                if (code < 0) {
                    throw t.error(c, LogInput.quote(src, off, len) + " is not one of its values "
                            + values(t.dict[c]));
                }
                t.rowCode[c] = code;
            }
            default -> {
            }
        }
    }

    private static String values(Interner d) {
        StringBuilder s = new StringBuilder("{");
        for (int i = 0; i < d.size() && s.length() < 60; i++) {
            s.append(i == 0 ? "" : ",").append(d.text(i));
        }
        return s.append(s.length() >= 60 ? ",…}" : "}").toString();
    }

    /** A line beyond {@link LogInput#MAX_LINE}: names a token that is too long in it, else the line. */
    private InvalidInputException tooLong(LogTable t) {
        p = in.pos;
        int c = 0;
        try {
            do {
                context = c < t.width() ? t.names[c] : null;
                c++;
            } while (next() != EOL);
        } catch (TokenTooLong e) {
            return c > t.width() ? in.error("more than " + t.width() + " values") : e;
        } catch (InvalidInputException e) {
            // a quote cut off by the end of the buffer: the line is the problem
        }
        return in.lineTooLong();
    }

    // ---- tokens

    private static boolean separator(byte c) {
        return c == ' ' || c == '\t' || c == ',' || c == '\r';
    }

    /** Bytes that end a word: separators, comment, braces, quotes. */
    private static final boolean[] STOP = new boolean[256];

    static {
        for (char c : " \t,\r%{}'\"".toCharArray()) {
            STOP[c] = true;
        }
    }

    /** Reads the next token of the current line; returns its type. */
    private int next() {
        int e = in.end;
        while (p < e && separator(b[p])) {
            p++;
        }
        if (p >= e || b[p] == '%') {
            p = e;
            return type = EOL;
        }
        byte c = b[p];
        if (c == '{') {
            p++;
            return type = OPEN;
        }
        if (c == '}') {
            p++;
            return type = CLOSE;
        }
        if (c == '\'' || c == '"') {
            quoted(c);
            return type = QUOTED;
        }
        start = p;
        boolean[] stopAt = STOP;
        while (p < e && !stopAt[b[p] & 0xff]) {
            p++;
        }
        stop = p;
        if (stop - start > LogInput.MAX_TOKEN) {
            throw tooLong(LogInput.start(b, start, stop - start));
        }
        return type = WORD;
    }

    private void quoted(byte q) {
        int e = in.end;
        int from = p;
        p++;
        tokLen = 0;
        while (true) {
            if (p >= e) {
                throw in.error("a quote " + LogInput.quote(b, from, Math.min(e - from, LogInput.MAX_TOKEN))
                        + " is not closed on its line");
            }
            byte c = b[p++];
            if (c == q) {
                return;
            }
            if (c == '\\' && p < e) {
                c = b[p++];
                switch (c) {
                    case 'n' -> c = '\n';
                    case 't' -> c = '\t';
                    case 'r' -> c = '\r';
                    case 'a' -> c = 7;
                    case 'b' -> c = '\b';
                    case 'f' -> c = '\f';
                    case 'v' -> c = 11;
                    default -> {
                        if (c >= '0' && c <= '7') {
                            int v = c - '0';
                            int max = c <= '3' ? 2 : 1;
                            for (int k = 0; k < max && p < e && b[p] >= '0' && b[p] <= '7'; k++) {
                                v = v * 8 + (b[p++] - '0');
                            }
                            c = (byte) v;
                        }
                    }
                }
            }
            if (tokLen == tok.length) {
                throw tooLong(LogInput.start(tok, 0, tokLen));
            }
            tok[tokLen++] = c;
        }
    }

    private TokenTooLong tooLong(String shown) {
        return new TokenTooLong(in.error((context == null ? "" : "attribute " + LogInput.quote(context) + ": ")
                + "a value longer than " + LogInput.MAX_TOKEN + " bytes: " + shown).getMessage());
    }

    private String ascii(int from, int to) {
        return new String(b, from, to - from, StandardCharsets.ISO_8859_1);
    }

    private byte[] bytes() {
        return type == QUOTED ? java.util.Arrays.copyOf(tok, tokLen) : java.util.Arrays.copyOfRange(b, start, stop);
    }

    /** The current word or quoted token as text, checked (UTF-8, no control characters). */
    private String text(String what) {
        String[] problem = new String[1];
        byte[] src = type == QUOTED ? tok : b;
        int off = type == QUOTED ? 0 : start;
        int len = type == QUOTED ? tokLen : stop - start;
        String s = LogInput.text(src, off, len, problem);
        if (s == null) {
            throw in.error("the " + what + " " + LogInput.quote(src, off, len) + " holds " + problem[0]);
        }
        if (s.isEmpty()) {
            throw in.error("an empty " + what);
        }
        return s;
    }

    private String shown() {
        return switch (type) {
            case WORD -> LogInput.quote(b, start, stop - start);
            case QUOTED -> LogInput.quote(tok, 0, tokLen);
            case OPEN -> "'{'";
            case CLOSE -> "'}'";
            default -> "the end of the line";
        };
    }
}
