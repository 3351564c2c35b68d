package io.github.qualmdp.job;

import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.learn.ModelJson;
import io.github.qualmdp.learn.PolicyQueries;
import io.github.qualmdp.learn.PolicyStream;

import java.io.BufferedWriter;
import java.io.InputStream;
import java.io.Writer;
import java.nio.file.Path;
import java.util.Objects;

/**
 * A learned model's policy on given continuous states, answered by {@link PolicyQueries}: the use
 * case of {@code qualmdp act}. A states CSV in, the same rows with an {@code action} column out; or
 * one state, answered by the action's name; or a stream of states on standard input, each line
 * answered by its action's name as soon as it is read ({@link PolicyStream}).
 */
public final class ActJob {
    /**
     * What to answer and where.
     *
     * @param model  a model file written by run or learn
     * @param states a states CSV (null when {@code state} is given)
     * @param state  one state, {@code VAR=VALUE,…} (null when {@code states} is given)
     * @param out    where to write the answers (null: {@code stdout} of {@link #run})
     * @param force  overwrite an existing {@code out}
     * @param clip   clip states outside the model's domain to it instead of refusing them
     * @param stream answer states read from standard input line by line ({@link #stream})
     * @param strict in a stream, stop at the first bad line instead of answering it {@code ?}
     */
    public record Settings(Path model, Path states, String state, Path out, boolean force, boolean clip,
            boolean stream, boolean strict) {
        public Settings {
            Objects.requireNonNull(model, "model");
            int given = (states == null ? 0 : 1) + (state == null ? 0 : 1) + (stream ? 1 : 0);
            if (given != 1) {
                throw new InvalidInputException("act: give one of --states, --state and --stream");
            }
            if (stream && out != null) {
                throw new InvalidInputException("act: --out does not go with --stream: a stream answers on standard "
                        + "output, each line as soon as it is read");
            }
            if (strict && !stream) {
                throw new InvalidInputException("act: --strict goes with --stream only (--states and --state always "
                        + "stop at the first bad value)");
            }
        }

        /** Settings for a states file or one state, not a stream. */
        public Settings(Path model, Path states, String state, Path out, boolean force, boolean clip) {
            this(model, states, state, out, force, clip, false, false);
        }
    }

    /** What was answered: the rows (1 for one state) and how many of them were clipped. */
    public record Result(long rows, long clipped) {
    }

    private final Settings st;

    public ActJob(Settings settings) {
        this.st = Objects.requireNonNull(settings, "settings");
    }

    /** Answers, writing to {@link Settings#out()} (atomically: nothing on an error) or else to {@code stdout}. */
    public Result run(Writer stdout) {
        if (st.stream()) {
            throw new IllegalStateException("act: a stream is answered by stream(), which reads standard input");
        }
        Path out = st.out();
        if (out != null) {
            java.util.Map<String, Path> inputs = new java.util.LinkedHashMap<>();
            inputs.put("--states", st.states());
            inputs.put("--model", st.model());
            OutputFiles.checkWritable(out, st.force(), inputs);
        }
        PolicyQueries q = new PolicyQueries(ModelJson.readPolicy(st.model()), st.clip());
        if (st.state() != null) {
            PolicyQueries.State s = q.parseState(st.state(), "--state");
            String answer = q.action(s.values()) + "\n";
            if (out == null) {
                write(stdout, answer);
            } else {
                OutputFiles.writeString(out, st.force(), answer);
            }
            return new Result(1, s.clipped() ? 1 : 0);
        }
        PolicyQueries.Answered[] done = new PolicyQueries.Answered[1];
        if (out == null) {
            done[0] = q.answer(st.states(), new BufferedWriter(stdout, 1 << 16));
        } else {
            OutputFiles.writeText(out, st.force(), w -> done[0] = q.answer(st.states(), new BufferedWriter(w, 1 << 16)));
        }
        return new Result(done[0].rows(), done[0].clipped());
    }

    /**
     * Answers a stream ({@link PolicyStream}): states from {@code in}, actions to {@code stdout},
     * a line on {@code stderr} for each state answered {@code ?}.
     */
    public PolicyStream.Answered stream(InputStream in, Writer stdout, Writer stderr) {
        if (!st.stream()) {
            throw new IllegalStateException("act: the settings ask for no stream");
        }
        PolicyQueries q = new PolicyQueries(ModelJson.readPolicy(st.model()), st.clip());
        return new PolicyStream(q, st.strict()).answer(in, "stdin", new BufferedWriter(stdout, 1 << 16), stderr);
    }

    private static void write(Writer w, String text) {
        try {
            w.write(text);
            w.flush();
        } catch (java.io.IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }
}
