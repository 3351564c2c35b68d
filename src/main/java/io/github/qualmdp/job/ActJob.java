package io.github.qualmdp.job;

import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.learn.ModelJson;
import io.github.qualmdp.learn.PolicyQueries;

import java.io.BufferedWriter;
import java.io.Writer;
import java.nio.file.Path;
import java.util.Objects;

/**
 * A learned model's policy on given continuous states, answered by {@link PolicyQueries}: the use
 * case of {@code qualmdp act}. A states CSV in, the same rows with an {@code action} column out; or
 * one state, answered by the action's name.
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
     */
    public record Settings(Path model, Path states, String state, Path out, boolean force, boolean clip) {
        public Settings {
            Objects.requireNonNull(model, "model");
            if ((states == null) == (state == null)) {
                throw new InvalidInputException("act: give one of --states and --state");
            }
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

    private static void write(Writer w, String text) {
        try {
            w.write(text);
            w.flush();
        } catch (java.io.IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }
}
