package io.github.qualmdp.job;

import io.github.qualmdp.export.JavaSource;
import io.github.qualmdp.export.PolicyProgram;
import io.github.qualmdp.export.SourceLanguage;
import io.github.qualmdp.files.Hashes;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.learn.ModelJson;
import io.github.qualmdp.learn.ModelView;
import io.github.qualmdp.learn.Provenances;

import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Objects;

/**
 * A model's policy as a self-contained source file ({@code qualmdp export-policy}): the model read
 * and checked as {@code act} reads it, its program ({@link PolicyProgram}) written in one
 * {@link SourceLanguage}, atomically, never over a file without {@code --force}.
 */
public final class ExportPolicyJob {
    /**
     * What to export and where.
     *
     * @param model a model file written by run or learn
     * @param lang  the language ({@code python}, {@code c}, {@code java})
     * @param out   the source file; for Java its name must be the class's
     * @param force overwrite an existing {@code out}
     */
    public record Settings(Path model, String lang, Path out, boolean force) {
        public Settings {
            Objects.requireNonNull(model, "model");
            Objects.requireNonNull(lang, "lang");
            Objects.requireNonNull(out, "out");
            try {
                SourceLanguage.of(lang);
            } catch (IllegalArgumentException e) {
                throw new InvalidInputException("--lang " + e.getMessage());
            }
            if (lang.equalsIgnoreCase("java") && (!JavaSource.isClassName(unit(out))
                    || !String.valueOf(out.getFileName()).endsWith(".java"))) {
                throw new InvalidInputException("--out " + out + ": a Java file is named after its class, so its name "
                        + "must be a Java identifier and end in .java (e.g. QualmdpPolicy.java)");
            }
        }
    }

    /** What was written: the file, its size in bytes, the factored states and q-states of the policy. */
    public record Result(Path out, long bytes, int states, int qStates) {
    }

    private final Settings st;

    public ExportPolicyJob(Settings settings) {
        this.st = Objects.requireNonNull(settings, "settings");
    }

    /** Writes the file. */
    public Result run() {
        Map<String, Path> inputs = new LinkedHashMap<>();
        inputs.put("--model", st.model());
        OutputFiles.checkWritable(st.out(), st.force(), inputs);
        ModelView view = ModelJson.readView(st.model());
        PolicyProgram p = PolicyProgram.of(view.policy(), String.valueOf(st.model().getFileName()),
                Hashes.sha256(st.model()), Provenances.qualmdpVersion(), view.kind());
        String text = SourceLanguage.of(st.lang()).write(p, unit(st.out()));
        OutputFiles.writeString(st.out(), st.force(), text);
        return new Result(st.out(), text.getBytes(java.nio.charset.StandardCharsets.UTF_8).length,
                view.policy().states(), view.qstates().size());
    }

    /** The file's name without its extension. */
    static String unit(Path out) {
        String n = String.valueOf(out.getFileName());
        int dot = n.lastIndexOf('.');
        return dot > 0 ? n.substring(0, dot) : n;
    }
}
