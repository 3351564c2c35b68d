package io.github.qualmdp.files;

import java.util.List;
import java.util.Map;
import java.util.Objects;

import com.fasterxml.jackson.annotation.JsonInclude;
import com.fasterxml.jackson.annotation.JsonProperty;

/**
 * The record of a finished command in its folder ({@code run.json}, {@code compare.json}), written
 * last by {@link RunFolder.Session#commit}: what ran (command, run id, start and end), on what
 * (the inputs with their digests), with which settings, what came out, how long it took, and the
 * manifest ({@code files}: every file of the run with its size and SHA-256). A folder is qualmdp's
 * when its record parses as this type with format {@value #FORMAT} and the files match the
 * manifest. Absent fields are left out of the JSON.
 *
 * @param format   {@value #FORMAT}
 * @param command  {@code run}, {@code learn}, {@code abstract} or {@code compare}
 * @param runId    unique id of the run (also in its in-progress marker)
 * @param started  start time (ISO-8601 instant)
 * @param finished end time (ISO-8601 instant)
 * @param inputs   the scenario(s) and data the run read
 * @param seed     the exploration seed (null when unknown)
 * @param settings the run's settings
 * @param versions qualmdp, Java and Weka versions
 * @param timingsMillis named stage durations, in milliseconds
 * @param results  scores and sizes of the models (null when the command scores nothing)
 * @param files    the manifest
 */
@JsonInclude(JsonInclude.Include.NON_NULL)
public record RunRecord(String format, String command, String runId, String started, String finished,
                        List<Input> inputs, Long seed, Settings settings, Provenance.Versions versions,
                        Map<String, Long> timingsMillis, Results results, List<FileEntry> files) {
    /** The format tag of this record. */
    public static final String FORMAT = "qualmdp-run/2";

    public RunRecord {
        Objects.requireNonNull(format, "format");
        Objects.requireNonNull(command, "command");
        inputs = inputs == null ? List.of() : List.copyOf(inputs);
        files = files == null ? List.of() : List.copyOf(files);
        timingsMillis = timingsMillis == null ? null
                : java.util.Collections.unmodifiableMap(new java.util.LinkedHashMap<>(timingsMillis));
    }

    /** A record without manifest and times, to be completed by {@link RunFolder.Session#commit}. */
    public static RunRecord of(String command, List<Input> inputs, Long seed, Settings settings,
                               Provenance.Versions versions,
                               Map<String, Long> timingsMillis, Results results) {
        return new RunRecord(FORMAT, command, null, null, null, inputs, seed, settings, versions, timingsMillis,
                results, List.of());
    }

    /** This record with the run's id, times and manifest. */
    public RunRecord completed(String id, String start, String end, List<FileEntry> manifest) {
        return new RunRecord(format, command, id, start, end, inputs, seed, settings, versions, timingsMillis,
                results, manifest);
    }

    /**
     * An input of the run: a scenario or a data file.
     *
     * @param kind   {@code scenario} or {@code data}
     * @param name   the scenario's name or the data file's path as given
     * @param sha256 SHA-256 of the scenario (its canonical text) or of the file's bytes
     * @param rows   the data's rows (null for a scenario)
     */
    @JsonInclude(JsonInclude.Include.NON_NULL)
    public record Input(String kind, String name, String sha256, Integer rows) {
    }

    /**
     * The settings of a run; what a command does not use is null (left out).
     *
     * @param transitions   transitions explored
     * @param episodeLength steps per exploration episode
     * @param seeds         exploration seeds (compare)
     * @param discount      discount factor
     * @param gridCell      cell of the grid baseline in metres (null: no grid)
     * @param oracle        the oracle's settings
     * @param evaluation    the evaluation's settings
     * @param solveRepeats  solves timed per model
     * @param refine        the refinement's settings (null: none)
     * @param learn         the learning options, as recorded in the models' provenance
     * @param log           how the log was read (its action and reward columns, delimiter, ignored
     *                      columns, skipped rows); null for a log the run wrote itself
     */
    @JsonInclude(JsonInclude.Include.NON_NULL)
    public record Settings(Integer transitions, Integer episodeLength, List<Long> seeds, Double discount,
                           Double gridCell, String oracle, String evaluation, Integer solveRepeats, String refine,
                           Provenance.Options learn, String log) {
    }

    /**
     * Scores of a run: the oracle's and the random walk's mean return (null when not evaluated) and
     * the models by their label ({@code qualitative}, {@code grid}, {@code refined}), in that order.
     */
    @JsonInclude(JsonInclude.Include.NON_NULL)
    public record Results(Double oracleJ, Double randomJ, Map<String, ModelResult> models) {
        public Results {
            models = models == null ? Map.of() : java.util.Collections.unmodifiableMap(new java.util.LinkedHashMap<>(models));
        }
    }

    /**
     * One model's sizes, times and (when evaluated) return and normalized score.
     *
     * @param qStates      q-states (cells for the grid)
     * @param states       factored states
     * @param nonZeros     transitions of the flat MDP
     * @param iterations   value-iteration sweeps
     * @param learnSeconds time to learn
     * @param solveSeconds time to solve
     * @param j            mean discounted return in the simulator (null: not evaluated)
     * @param score        normalized score (null: not evaluated)
     */
    @JsonInclude(JsonInclude.Include.NON_NULL)
    public record ModelResult(int qStates, int states, long nonZeros, int iterations,
                              double learnSeconds, double solveSeconds, @JsonProperty("J") Double j, Double score) {
    }

    /**
     * A file of the run: its name in the folder, size in bytes and SHA-256.
     */
    public record FileEntry(String name, long bytes, String sha256) {
    }
}
