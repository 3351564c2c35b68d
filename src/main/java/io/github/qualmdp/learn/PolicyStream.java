package io.github.qualmdp.learn;

import io.github.qualmdp.files.InvalidInputException;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.util.ArrayList;
import java.util.List;

/**
 * Policy queries as a stream, for a control loop ({@code qualmdp act --stream}): a header naming
 * the state variables (as a states CSV's, {@link PolicyQueries}), then one state a line, each
 * answered by its action's name alone on a line of its own. The answers written so far are
 * flushed whenever reading the next line would wait for input, so a caller that writes one state
 * and waits reads its answer at once, and a caller that pipes many states gets large writes.
 *
 * <p>A line that cannot be answered (a value outside the domain without clipping, a value that is
 * not a decimal or not one of its variable's values, the wrong number of fields, a blank line, a
 * byte that is not UTF-8) is answered {@link #BAD} and described on {@code err} in one line that
 * names the line and column; the stream goes on, unless it is strict: then the first such line
 * ends it with an {@link InvalidInputException}, unanswered. A bad header always ends it (without
 * it no line can be read), and so does a line longer than {@link PolicyQueries#MAX_LINE}. Every other line of input gets exactly one line of output, so the
 * caller stays in step.
 */
public final class PolicyStream {
    /** The answer to a line that cannot be answered. */
    public static final String BAD = "?";

    private final PolicyQueries queries;
    private final boolean strict;

    /**
     * A stream of {@code queries} (whose clipping rule it follows).
     *
     * @param strict whether the first bad line ends the stream (else it is answered {@link #BAD})
     */
    public PolicyStream(PolicyQueries queries, boolean strict) {
        this.queries = queries;
        this.strict = strict;
    }

    /** What a stream answered: lines answered with an action, of them clipped, and lines answered {@link #BAD}. */
    public record Answered(long rows, long clipped, long bad) {
    }

    /**
     * Answers {@code in} (UTF-8) on {@code out} until the end of input; {@code source} names the
     * input in messages on {@code err} (the CLI passes {@code stdin}).
     *
     * @throws InvalidInputException on a bad header, or on the first bad line when strict
     * @throws UncheckedIOException  when {@code in} cannot be read or {@code out} written
     */
    public Answered answer(InputStream in, String source, Writer out, Writer err) {
        Lines lines = new Lines(in, source, () -> flush(out));
        String header = queries.header(lines, source);
        List<String> cols = new ArrayList<>();
        int[] colOf = queries.columns(header, source, cols);
        int width = cols.size();
        double[] s = new double[colOf.length];
        List<String> f = new ArrayList<>(width);
        CompiledPolicy policy = queries.policy();
        List<String> names = policy.actionNames();
        long rows = 0;
        long clipped = 0;
        long bad = 0;
        try {
            while (true) {
                String action;
                long before = lines.number();
                try {
                    String line = lines.next();
                    if (line == null) {
                        break;
                    }
                    boolean c = parse(line, lines.number(), source, width, colOf, f, s);
                    action = names.get(policy.act(s));
                    rows++;
                    clipped += c ? 1 : 0;
                } catch (InvalidInputException e) {
                    if (strict || lines.number() == before) {
                        // strict, or a line too long to read to its end: the stream cannot stay in step
                        out.flush();
                        throw e;
                    }
                    bad++;
                    err.write("qualmdp: act: " + e.getMessage() + "\n");
                    err.flush();
                    action = BAD;
                }
                out.write(action);
                out.write('\n');
            }
            out.flush();
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write the answers: " + e.getMessage(), e);
        }
        return new Answered(rows, clipped, bad);
    }

    /** Reads one line's state into {@code s}; true when it was clipped. */
    private boolean parse(String line, long no, String source, int width, int[] colOf, List<String> f, double[] s) {
        if (line.isBlank()) {
            throw new InvalidInputException(source + ":" + no + ": blank line, expected the values of "
                    + queries.names());
        }
        if (!PolicyQueries.Fields.split(line, f)) {
            throw new InvalidInputException(source + ":" + no + ": unterminated quote");
        }
        if (f.size() != width) {
            throw new InvalidInputException(source + ":" + no + ": " + f.size() + " fields, the header has " + width);
        }
        boolean c = false;
        for (int v = 0; v < colOf.length; v++) {
            c |= queries.value(v, f.get(colOf[v]).trim(), s, source, no, colOf[v] + 1);
        }
        return c;
    }

    private static void flush(Writer out) {
        try {
            out.flush();
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write the answers: " + e.getMessage(), e);
        }
    }
}
