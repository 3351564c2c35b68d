package io.github.qualmdp.files;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayList;
import java.util.Collection;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.atomic.AtomicLong;
import java.util.regex.Pattern;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.json.JsonMapper;

/**
 * The output folder of a command that writes several files ({@code run}, {@code learn},
 * {@code abstract}, {@code compare}): the name of every file in it, for writers and readers alike,
 * and the rules that keep a user's files safe.
 *
 * <ul>
 * <li>A run {@linkplain #open opens} the folder: takes its {@linkplain FolderLock lock}, writes the
 * in-progress marker {@value #IN_PROGRESS} (run id, pid, start time and every file the run may
 * leave, its record included), then deletes the files of the earlier run (those its record's
 * manifest lists with a matching digest, or its marker names among the {@linkplain #isOutputName
 * names qualmdp writes}) and the hidden temporaries that are
 * provably qualmdp's, and nothing else. A temporary ({@code .<name>.<digits>.tmp}) is qualmdp's
 * when the folder's qualmdp marker names {@code <name>} (a write outlives its temporary only when
 * killed, and a run writes nothing before its marker is in place), or when it is the marker's or a
 * record's and its content begins as one, through the format tag (in a folder that is qualmdp's:
 * is the start of that, possibly empty); a file merely named like a temporary stays, under
 * {@code force} too.
 * Verified caches ({@value #ORACLE}) are kept for the run to check and reuse.
 * The marker is written before anything is deleted, so a run killed before its marker is in place
 * has changed nothing but may leave the marker's temporary ({@code ..qualmdp-in-progress.json.<digits>.tmp})
 * beside a folder that still reads as the earlier run's, or alone in a folder the run created
 * (which then reads as {@linkplain State#INCOMPLETE incomplete}): the next run removes it.</li>
 * <li>It {@linkplain Session#commit commits} last: deletes what the earlier run left that this one
 * did not write, writes its {@link RunRecord} with the manifest of its files, removes the marker.
 * A killed run leaves the marker: the folder says it is incomplete, and the next run clears it.</li>
 * <li>A folder is qualmdp's when it holds a record that parses as a {@link RunRecord} (or a marker
 * of one). Any other non-empty folder needs {@code force}; so does a file the run would overwrite
 * that no record or marker names, or that changed since its record was written. {@code force}
 * never deletes such a file.</li>
 * </ul>
 */
public final class RunFolder {
    /** The record of {@code run}, {@code learn} and {@code abstract}, written last. */
    public static final String RECORD = "run.json";
    /** The record of {@code compare}, written last. */
    public static final String COMPARE_RECORD = "compare.json";
    /** The in-progress marker of a run that has not finished. */
    public static final String IN_PROGRESS = ".qualmdp-in-progress.json";
    /** The lock file of the writer of a folder. */
    public static final String LOCK = ".qualmdp.lock";

    /** The scenario that a run used, as given. */
    public static final String SCENARIO = "scenario.json";
    /** The exploration log. */
    public static final String EXPLORATION = "exploration.arff";
    /** The qualitative model. */
    public static final String MODEL = "model.json";
    /** The grid baseline. */
    public static final String GRID_MODEL = "grid-model.json";
    /** The refined model. */
    public static final String REFINED_MODEL = "refined-model.json";
    /** The oracle's cache. */
    public static final String ORACLE = "oracle.bin";
    /** The run's report. */
    public static final String REPORT = "report.md";
    /** The data's diagnostics (samples per q-state and action, unseen configurations, coverage). */
    public static final String DIAGNOSTICS = "diagnostics.json";
    /** The data's coverage of the plane of the area figures. */
    public static final String COVERAGE_PNG = "coverage.png";
    /** Step 1's input for the Weka GUI. */
    public static final String REWARD_ARFF = "reward.arff";
    /** Step 4's qualified data. */
    public static final String QUALIFIED_ARFF = "qualified.arff";
    /** The Q-tree as text. */
    public static final String QTREE_TXT = "qtree.txt";
    /** The Q-tree as JSON. */
    public static final String QTREE_JSON = "qtree.json";
    /** The comparison table, Markdown. */
    public static final String TABLE_MD = "table.md";
    /** The comparison table, CSV. */
    public static final String TABLE_CSV = "table.csv";
    /** The refinement ablation's summary. */
    public static final String ABLATION_MD = "ablation.md";
    /** The summaries of the sets of generated worlds, Markdown. */
    public static final String SUMMARY_MD = "summary.md";
    /** The summaries of the sets of generated worlds, CSV. */
    public static final String SUMMARY_CSV = "summary.csv";

    /** Fig. 4: the area. */
    public static final String AREA_PNG = "area.png";
    /** Fig. 5: the reward tree. */
    public static final String REWARD_TREE_PNG = "reward-tree.png";
    /** Fig. 6 left: the q-state partition. */
    public static final String PARTITION_PNG = "partition.png";
    /** Fig. 6 right: the qualitative policy. */
    public static final String POLICY_PNG = "policy.png";
    /** The grid baseline's policy. */
    public static final String POLICY_GRID_PNG = "policy-grid.png";
    /** The oracle's policy. */
    public static final String POLICY_ORACLE_PNG = "policy-oracle.png";
    /** The qualitative value function. */
    public static final String VALUES_PNG = "values.png";
    /** The grid baseline's value function. */
    public static final String VALUES_GRID_PNG = "values-grid.png";
    /** The oracle's value function. */
    public static final String VALUES_ORACLE_PNG = "values-oracle.png";
    /** The grid's partition. */
    public static final String PARTITION_GRID_PNG = "partition-grid.png";
    /** The refined partition. */
    public static final String PARTITION_REFINED_PNG = "partition-refined.png";
    /** The refined policy. */
    public static final String POLICY_REFINED_PNG = "policy-refined.png";
    /** The refined value function. */
    public static final String VALUES_REFINED_PNG = "values-refined.png";
    /** Where the qualitative model's policy loses return against the oracle. */
    public static final String LOSS_PNG = "loss.png";
    /** Where the grid's policy loses return against the oracle. */
    public static final String LOSS_GRID_PNG = "loss-grid.png";
    /** Where the refined model's policy loses return against the oracle. */
    public static final String LOSS_REFINED_PNG = "loss-refined.png";
    /** Comparison: states per scenario and model. */
    public static final String COMPARISON_STATES_PNG = "comparison-states.png";
    /** Comparison: solve time per scenario and model. */
    public static final String COMPARISON_SOLVE_TIME_PNG = "comparison-solve-time.png";
    /** Comparison: normalized score per scenario and model. */
    public static final String COMPARISON_SCORE_PNG = "comparison-score.png";

    private static final List<String> RECORDS = List.of(RECORD, COMPARE_RECORD);
    private static final Pattern ACTION = Pattern.compile("[A-Za-z0-9._-]+");
    private static final Pattern SHA256 = Pattern.compile("[0-9a-f]{64}");
    private static final long MAX_RECORD_BYTES = 64L << 20;
    private static final AtomicLong RUNS = new AtomicLong();
    private static final ObjectMapper MAPPER = JsonMapper.builder()
            .disable(DeserializationFeature.FAIL_ON_UNKNOWN_PROPERTIES)
            .enable(SerializationFeature.INDENT_OUTPUT)
            .addModule(new com.fasterxml.jackson.databind.module.SimpleModule()
                    .addSerializer(Double.class, new FiniteOrNull())
                    .addSerializer(double.class, new FiniteOrNull()))
            .build();

    /**
     * An undefined number (a NaN score, an infinite spread) as {@code null}, as {@code --json} writes it,
     * not as the string {@code "NaN"} that strict JSON readers take for text.
     */
    private static final class FiniteOrNull extends com.fasterxml.jackson.databind.JsonSerializer<Double> {
        @Override
        public void serialize(Double v, com.fasterxml.jackson.core.JsonGenerator g,
                              com.fasterxml.jackson.databind.SerializerProvider p) throws java.io.IOException {
            if (v == null || !Double.isFinite(v)) {
                g.writeNull();
            } else {
                g.writeNumber(v);
            }
        }
    }
    /** How every in-progress marker begins as written, through its format tag. */
    private static final String MARKER_HEAD = head(new InProgress(InProgress.FORMAT, "", "", 0, "", List.of()),
            InProgress.FORMAT);
    /** How every run record begins as written, through its format tag. */
    private static final String RECORD_HEAD = head(RunRecord.of("", List.of(), null, null, null, null, null),
            RunRecord.FORMAT);

    private RunFolder() {
    }

    // ----------------------------------------------------------------------------------- names

    /** {@code qualified-<action>.arff}, with characters unsafe in file names replaced by {@code _}. */
    public static String qualified(String action) {
        return "qualified-" + action.replaceAll("[^A-Za-z0-9._-]", "_") + ".arff";
    }

    /**
     * The file of an action's DBN, {@code dbn-<action>.xml}.
     *
     * @throws IllegalArgumentException when the action's name is not letters, digits, {@code . _ -}
     */
    public static String dbn(String action) {
        if (action == null || !ACTION.matcher(action).matches()) {
            throw new IllegalArgumentException("action '" + action + "' cannot name a file: use letters, digits, . _ -");
        }
        return "dbn-" + action + ".xml";
    }

    /** The oracle cache of one scenario in a comparison folder, {@code oracle-<scenario>.bin}. */
    public static String compareOracle(String scenario) {
        return "oracle-" + clean(scenario) + ".bin";
    }

    /**
     * {@code name} reduced to letters, digits, {@code .}, {@code _} and {@code -}: a name safe as one
     * folder level. In an ASCII name anything else becomes {@code _} ({@code .} and {@code ..} become
     * {@code _}). A name with other characters keeps its letters and digits of any script, the rest
     * become {@code _}, and {@code -} and 8 hex digits of the name's SHA-256 follow, so that names that
     * differ only outside ASCII ({@code gøal-😀} and {@code gøal-😁}, a lone surrogate) keep apart.
     */
    public static String clean(String name) {
        if (name.chars().allMatch(c -> c < 0x80)) {
            String safe = name.replaceAll("[^A-Za-z0-9._-]", "_");
            return safe.isEmpty() || safe.equals(".") || safe.equals("..") ? "_" : safe;
        }
        StringBuilder b = new StringBuilder();
        for (int i = 0; i < name.length(); ) {
            int c = name.codePointAt(i);
            boolean whole = !Character.isSurrogate(name.charAt(i)) || Character.isSupplementaryCodePoint(c);
            b.append(whole && (Character.isLetterOrDigit(c) || c == '.' || c == '_' || c == '-')
                    ? new String(Character.toChars(c)) : "_");
            i += whole ? Character.charCount(c) : 1;
        }
        String safe = b.toString();
        if (safe.isEmpty() || safe.equals(".") || safe.equals("..")) {
            safe = "_";
        }
        // the hash of the name's UTF-16 units, so that a lone surrogate counts too
        StringBuilder units = new StringBuilder();
        name.chars().forEach(c -> units.append(String.format("%04x", c)));
        return safe + "-" + Hashes.sha256(units.toString()).substring(0, 8);
    }

    /** A scenario's default folder, {@code output/<name>} with the name {@linkplain #clean cleaned}. */
    public static Path defaultFolder(String scenarioName) {
        return Path.of("output", clean(scenarioName));
    }

    /**
     * True when {@code name} is a plain file name: not empty, not {@code .} or {@code ..}, no path
     * separator, NUL or other control character, at most {@value OutputFiles#MAX_NAME_BYTES} bytes.
     */
    public static boolean isPlainName(String name) {
        if (name == null || name.isEmpty() || name.equals(".") || name.equals("..")
                || name.getBytes(StandardCharsets.UTF_8).length > OutputFiles.MAX_NAME_BYTES) {
            return false;
        }
        return name.codePoints().noneMatch(c -> c == '/' || c == '\\' || Character.isISOControl(c)
                || c == 0x2028 || c == 0x2029);
    }

    /** The fixed names of the files that qualmdp commands write into their folders. */
    private static final Set<String> OUTPUT_NAMES = outputNames();

    private static Set<String> outputNames() {
        Set<String> n = new TreeSet<>(List.of(RECORD, COMPARE_RECORD, SCENARIO, EXPLORATION, MODEL, GRID_MODEL,
                REFINED_MODEL, ORACLE, REPORT, DIAGNOSTICS, REWARD_ARFF, QUALIFIED_ARFF, QTREE_TXT, QTREE_JSON, TABLE_MD,
                TABLE_CSV, ABLATION_MD, SUMMARY_MD, SUMMARY_CSV));
        n.addAll(runFigures(true, true, true, true, true));
        n.addAll(comparisonFigures());
        return Set.copyOf(n);
    }

    /**
     * True for a name that a qualmdp command writes into its folder: a name of this class's, a
     * {@linkplain #qualified qualified set}, a {@linkplain #dbn DBN} or a {@linkplain #isCache cache}.
     */
    public static boolean isOutputName(String name) {
        return OUTPUT_NAMES.contains(name) || isCache(name) || name.startsWith("qualified-") && name.endsWith(".arff")
                || name.startsWith("dbn-") && name.endsWith(".xml");
    }

    /** True for a cache: a file the run checks before it uses it, kept when a run starts. */
    public static boolean isCache(String name) {
        return name.equals(ORACLE) || (name.startsWith("oracle-") && name.endsWith(".bin"));
    }

    /**
     * The figures of a run folder, in the viewer's order: with the grid baseline's, the oracle's and
     * the refined model's when the folder holds them (and the area and the data's coverage).
     */
    public static List<String> runFigures(boolean grid, boolean oracle, boolean refined) {
        return runFigures(true, grid, oracle, refined, true);
    }

    /**
     * The figures of a folder in the viewer's order: {@code area} (a scenario's, fig. 4) and
     * {@code coverage} (the data's) when asked for, the models' and the oracle's when the folder
     * holds them, and with an oracle and an area the models' losses against it.
     */
    public static List<String> runFigures(boolean area, boolean grid, boolean oracle, boolean refined,
                                          boolean coverage) {
        List<String> f = new ArrayList<>();
        if (area) {
            f.add(AREA_PNG);
        }
        f.addAll(List.of(REWARD_TREE_PNG, PARTITION_PNG, POLICY_PNG));
        if (grid) {
            f.add(POLICY_GRID_PNG);
        }
        if (oracle) {
            f.add(POLICY_ORACLE_PNG);
        }
        f.add(VALUES_PNG);
        if (grid) {
            f.add(VALUES_GRID_PNG);
        }
        if (oracle) {
            f.add(VALUES_ORACLE_PNG);
        }
        if (grid) {
            f.add(PARTITION_GRID_PNG);
        }
        if (coverage) {
            f.add(COVERAGE_PNG);
        }
        if (refined) {
            f.addAll(List.of(PARTITION_REFINED_PNG, POLICY_REFINED_PNG, VALUES_REFINED_PNG));
        }
        if (oracle && area) {
            f.add(LOSS_PNG);
            if (grid) {
                f.add(LOSS_GRID_PNG);
            }
            if (refined) {
                f.add(LOSS_REFINED_PNG);
            }
        }
        return f;
    }

    /** The charts of a comparison folder. */
    public static List<String> comparisonFigures() {
        return List.of(COMPARISON_STATES_PNG, COMPARISON_SOLVE_TIME_PNG, COMPARISON_SCORE_PNG);
    }

    /**
     * The files of a learned model's folder: the Weka exports, the Q-tree, one DBN per action, the
     * qualitative model, and the grid and refined models when asked for.
     */
    public static List<String> modelFiles(List<String> actions, boolean grid, boolean refined) {
        List<String> f = new ArrayList<>(List.of(REWARD_ARFF, QUALIFIED_ARFF));
        actions.forEach(a -> f.add(qualified(a)));
        f.addAll(List.of(QTREE_TXT, QTREE_JSON));
        actions.forEach(a -> f.add(dbn(a)));
        f.add(MODEL);
        if (grid) {
            f.add(GRID_MODEL);
        }
        if (refined) {
            f.add(REFINED_MODEL);
        }
        return f;
    }

    // ---------------------------------------------------------------------------------- status

    /** What a folder is, as qualmdp sees it. */
    public enum State {
        /** No such folder. */
        ABSENT,
        /** An empty folder. */
        EMPTY,
        /** A finished run whose files all match its record's manifest. */
        COMPLETE,
        /**
         * A run that did not finish: its in-progress marker is there, or the folder holds nothing but
         * the temporary of one (a first run stopped at its first write; {@link Status#marker} null).
         */
        INCOMPLETE,
        /** A finished run's record, but a file it lists is missing or changed. */
        MODIFIED,
        /** Not qualmdp's: no record or marker that parses as qualmdp's. */
        FOREIGN
    }

    /**
     * The state of a folder with its record and marker (each null when absent or not qualmdp's) and
     * a sentence saying why.
     */
    public record Status(State state, RunRecord record, InProgress marker, String detail) {
        /** True when qualmdp wrote the folder (finished, unfinished or since modified). */
        public boolean ours() {
            return state == State.COMPLETE || state == State.INCOMPLETE || state == State.MODIFIED;
        }
    }

    /**
     * The state of {@code dir}, digests of every listed file checked.
     */
    public static Status status(Path dir) {
        if (!Files.isDirectory(dir)) {
            return new Status(State.ABSENT, null, null, dir + ": no such folder");
        }
        InProgress marker = readMarker(dir.resolve(IN_PROGRESS));
        RunRecord record = null;
        String recordName = null;
        for (String n : RECORDS) {
            RunRecord r = Files.exists(dir.resolve(n)) ? readRecord(dir.resolve(n)) : null;
            if (r != null) {
                record = r;
                recordName = n;
                break;
            }
        }
        if (marker != null) {
            return new Status(State.INCOMPLETE, record, marker, dir + ": the " + marker.command() + " started "
                    + marker.started() + " (pid " + marker.pid() + ") did not finish; run it again to replace it");
        }
        if (record != null) {
            for (RunRecord.FileEntry f : record.files()) {
                String why = mismatch(dir.resolve(f.name()), f);
                if (why != null) {
                    return new Status(State.MODIFIED, record, null, dir.resolve(f.name()) + ": " + why
                            + " (" + recordName + " lists it)");
                }
            }
            return new Status(State.COMPLETE, record, null, dir + ": a finished " + record.command());
        }
        List<String> names = list(dir);
        names.remove(LOCK);
        if (names.isEmpty()) {
            return new Status(State.EMPTY, null, null, dir + ": empty");
        }
        if (names.stream().allMatch(n -> OutputFiles.isTemporaryOf(n, IN_PROGRESS) && isOwnTemporary(dir, n, Set.of(), false))) {
            return new Status(State.INCOMPLETE, null, null, dir + ": a qualmdp run was stopped while it marked this"
                    + " folder in progress; run it again to replace it");
        }
        return new Status(State.FOREIGN, null, null, dir + ": holds no qualmdp record (" + RECORD + ")");
    }

    /** Why {@code file} does not match its manifest entry, or null when it does. */
    private static String mismatch(Path file, RunRecord.FileEntry f) {
        if (!Files.exists(file, LinkOption.NOFOLLOW_LINKS)) {
            return "missing";
        }
        if (!Files.isRegularFile(file, LinkOption.NOFOLLOW_LINKS)) {
            return "not a regular file";
        }
        try {
            if (Files.size(file) != f.bytes()) {
                return "changed since qualmdp wrote it (" + Files.size(file) + " bytes, recorded " + f.bytes() + ")";
            }
        } catch (IOException e) {
            return "unreadable: " + OutputFiles.reason(e);
        }
        try {
            if (!Hashes.sha256(file).equals(f.sha256())) {
                return "changed since qualmdp wrote it (its SHA-256 differs from the recorded one)";
            }
        } catch (UncheckedIOException e) {
            return "unreadable";
        }
        return null;
    }

    /**
     * The run record in {@code file}, or null when it is not one: not JSON, another format tag, a
     * manifest that names a file outside the folder (not a {@linkplain #isPlainName plain name}), a
     * reserved name twice, or a malformed digest.
     */
    public static RunRecord readRecord(Path file) {
        try {
            if (!Files.isRegularFile(file) || Files.size(file) > MAX_RECORD_BYTES) {
                return null;
            }
            RunRecord r = MAPPER.readValue(file.toFile(), RunRecord.class);
            if (r == null || !RunRecord.FORMAT.equals(r.format()) || r.command() == null) {
                return null;
            }
            Set<String> seen = new TreeSet<>();
            for (RunRecord.FileEntry f : r.files()) {
                if (f == null || !isPlainName(f.name()) || reserved(f.name()) || !seen.add(f.name())
                        || f.sha256() == null || !SHA256.matcher(f.sha256()).matches() || f.bytes() < 0) {
                    return null;
                }
            }
            return r;
        } catch (IOException | RuntimeException e) {
            return null;
        }
    }

    /** The in-progress marker in {@code file}, or null when it is not one. */
    public static InProgress readMarker(Path file) {
        try {
            if (!Files.isRegularFile(file) || Files.size(file) > MAX_RECORD_BYTES) {
                return null;
            }
            InProgress m = MAPPER.readValue(file.toFile(), InProgress.class);
            if (m == null || !InProgress.FORMAT.equals(m.format())) {
                return null;
            }
            for (String f : m.files()) {
                if (!isPlainName(f) || f.equals(LOCK)) {
                    return null;
                }
            }
            return m;
        } catch (IOException | RuntimeException e) {
            return null;
        }
    }

    /**
     * True when {@code name} in {@code dir} is a temporary that qualmdp can prove it left: a regular
     * file named as a temporary of {@link OutputFiles#write} and either of a name in {@code listed}
     * (what the caller has proved qualmdp's: the names a qualmdp marker in the folder lists) or of
     * the marker or a record with content that begins as one ({@link #MARKER_HEAD},
     * {@link #RECORD_HEAD}: the JSON they are written with, through their format tag), or, in a
     * folder that is {@code qualmdps}, with content that is the start of that (a write stopped
     * before it reached the tag). Anything else named like a temporary may be a user's file.
     */
    static boolean isOwnTemporary(Path dir, String name, Set<String> listed, boolean qualmdps) {
        boolean byName = listed.stream().anyMatch(f -> OutputFiles.isTemporaryOf(name, f));
        String head = OutputFiles.isTemporaryOf(name, IN_PROGRESS) ? MARKER_HEAD
                : RECORDS.stream().anyMatch(r -> OutputFiles.isTemporaryOf(name, r)) ? RECORD_HEAD : null;
        Path p = dir.resolve(name);
        if (!byName && head == null || !Files.isRegularFile(p, LinkOption.NOFOLLOW_LINKS)) {
            return false;
        }
        if (byName) {
            return true;
        }
        byte[] want = head.getBytes(StandardCharsets.UTF_8);
        try (java.io.InputStream in = Files.newInputStream(p, LinkOption.NOFOLLOW_LINKS)) {
            byte[] got = in.readNBytes(want.length);
            return got.length == want.length ? java.util.Arrays.equals(got, want)
                    : qualmdps && java.util.Arrays.equals(got, 0, got.length, want, 0, got.length);
        } catch (IOException e) {
            return false;
        }
    }

    /** How {@code value}'s JSON begins, up to and including its format tag {@code format}. */
    private static String head(Object value, String format) {
        String text = json(value);
        return text.substring(0, text.indexOf(format) + format.length());
    }

    private static boolean reserved(String name) {
        return name.equals(LOCK) || name.equals(IN_PROGRESS) || RECORDS.contains(name);
    }

    private static List<String> list(Path dir) {
        List<String> out = new ArrayList<>();
        try (DirectoryStream<Path> s = Files.newDirectoryStream(dir)) {
            for (Path p : s) {
                out.add(p.getFileName().toString());
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot list " + dir + ": " + OutputFiles.reason(e), e);
        }
        return out;
    }

    /**
     * The in-progress marker: the run's id, command, process id and start time, and every file it
     * may leave in the folder (what the next run clears when this one does not finish).
     */
    public record InProgress(String format, String command, String runId, long pid, String started,
                             List<String> files) {
        /** The format tag of the marker. */
        public static final String FORMAT = "qualmdp-in-progress/1";

        public InProgress {
            files = files == null ? List.of() : List.copyOf(files);
        }
    }

    // --------------------------------------------------------------------------------- writing

    /**
     * Opens {@code dir} for {@code command}, which will write the files {@code planned} (a superset
     * of what it writes is fine) and last its record {@code recordName} ({@link #RECORD} or
     * {@link #COMPARE_RECORD}); creates the folder when missing. Checks everything before any work:
     * the folder can be written, no other run holds it, and no file of the user's would be
     * overwritten (unless {@code force}); then marks it in progress and clears the earlier run.
     *
     * @throws InvalidInputException naming the folder or file and what to do
     */
    public static Session open(Path dir, String command, String recordName, Collection<String> planned,
                               boolean force) {
        return open(dir, command, recordName, planned, force, List.of());
    }

    /**
     * As {@link #open(Path, String, String, Collection, boolean)}, for a command that reads
     * {@code inputs}: refuses one that is a file of the folder this run deletes or overwrites (a
     * file of the earlier run, a planned file or the record), whatever {@code force}, before
     * anything is deleted.
     *
     * @throws InvalidInputException naming the input and the folder
     */
    public static Session open(Path dir, String command, String recordName, Collection<String> planned,
                               boolean force, Collection<Path> inputs) {
        if (!RECORDS.contains(recordName)) {
            throw new IllegalArgumentException("not a record name: " + recordName);
        }
        Set<String> plan = new LinkedHashSet<>();
        for (String p : planned) {
            if (!isPlainName(p) || reserved(p)) {
                throw new IllegalArgumentException("not a file of a run: " + p);
            }
            plan.add(p);
        }
        if (Files.exists(dir) && !Files.isDirectory(dir)) {
            throw new InvalidInputException(dir + ": is a file, expected a folder");
        }
        OutputFiles.checkFolder(dir);
        boolean created = false;
        if (!Files.isDirectory(dir)) {
            try {
                Files.createDirectories(dir);
                created = true;
            } catch (IOException e) {
                throw new InvalidInputException(dir + ": cannot create the folder: " + OutputFiles.reason(e), e);
            }
        }
        FolderLock lock;
        try {
            lock = FolderLock.acquire(dir, command);
        } catch (RuntimeException e) {
            removeIfEmpty(dir, created);
            throw e;
        }
        try {
            return new Session(dir, command, recordName, plan, force, created, lock, inputs);
        } catch (RuntimeException | Error e) {
            lock.closeAndRemoveIfCreated();
            removeIfEmpty(dir, created);
            throw e;
        }
    }

    private static void removeIfEmpty(Path dir, boolean created) {
        if (created) {
            try {
                if (list(dir).equals(List.of(LOCK))) {
                    Files.deleteIfExists(dir.resolve(LOCK));
                }
                Files.deleteIfExists(dir);
            } catch (IOException e) {
                // not empty or not ours to remove: leave it
            }
        }
    }

    /** One run writing into its folder: see {@link RunFolder}. Not thread-safe. */
    public static final class Session implements AutoCloseable {
        private final Path dir;
        private final String command;
        private final String recordName;
        private final Set<String> planned;
        private final Set<String> old;
        private final Set<String> claimed = new LinkedHashSet<>();
        private final boolean created;
        private final FolderLock lock;
        private final InProgress marker;
        private boolean committed;
        private boolean closed;

        private Session(Path dir, String command, String recordName, Set<String> planned, boolean force,
                        boolean created, FolderLock lock, Collection<Path> inputs) {
            this.dir = dir;
            this.command = command;
            this.recordName = recordName;
            this.planned = planned;
            this.created = created;
            this.lock = lock;
            List<String> entries = list(dir);
            entries.remove(LOCK);
            InProgress earlier = readMarker(dir.resolve(IN_PROGRESS));
            Set<String> ours = new TreeSet<>();
            boolean qualmdps = earlier != null;
            // a marker is read, not trusted: a name no qualmdp command writes (a user's notes.txt that a
            // tampered marker lists) is never the killed run's to delete
            List<String> killed = earlier == null ? List.of()
                    : earlier.files().stream().filter(RunFolder::isOutputName).toList();
            ours.addAll(killed);
            Map<String, String> changed = new LinkedHashMap<>();
            // a marker is written whole (temporary, then move): a file of its name that does not parse
            // as one is not qualmdp's, and is replaced only under force
            boolean foreignMarker = earlier == null && Files.exists(dir.resolve(IN_PROGRESS), LinkOption.NOFOLLOW_LINKS);
            if (foreignMarker) {
                changed.put(IN_PROGRESS, "not a qualmdp in-progress marker (it does not parse as one)");
            }
            String foreignRecord = null;
            for (String n : RECORDS) {
                Path p = dir.resolve(n);
                if (!Files.exists(p, LinkOption.NOFOLLOW_LINKS)) {
                    continue;
                }
                RunRecord r = readRecord(p);
                if (r == null) {
                    if (!ours.contains(n)) {
                        foreignRecord = n;
                    }
                    continue;
                }
                qualmdps = true;
                ours.add(n);
                for (RunRecord.FileEntry f : r.files()) {
                    String why = Files.exists(dir.resolve(f.name()), LinkOption.NOFOLLOW_LINKS)
                            ? mismatch(dir.resolve(f.name()), f) : null;
                    if (why == null || isCache(f.name())) {
                        ours.add(f.name()); // a cache is checked by its own digests when it is read
                    } else {
                        changed.put(f.name(), why + " (" + n + " lists it)");
                    }
                }
            }
            // a qualmdp temporary outlives its write only under a marker (a killed run's, naming every
            // file it may leave) or as the marker's own (a run killed while writing it, proved by its
            // content): a temporary of a name only a record lists was not left by qualmdp
            Set<String> listed = new TreeSet<>(killed);
            ours.retainAll(entries);
            changed.keySet().removeAll(ours);
            checkInputs(inputs, ours);
            Set<String> writes = new TreeSet<>(planned);
            writes.add(recordName);
            for (String n : writes) {
                if (Files.isDirectory(dir.resolve(n), LinkOption.NOFOLLOW_LINKS)) {
                    // found now, not when the run has cleared the earlier one and comes to write it
                    throw new InvalidInputException(dir.resolve(n) + ": is a folder, expected a file (this " + command
                            + " writes one of that name); move it away or choose another --out");
                }
            }
            List<String> strays = new ArrayList<>();
            List<String> others = new ArrayList<>();
            for (String e : entries) {
                if (isOwnTemporary(dir, e, listed, qualmdps)) {
                    strays.add(e);
                } else if (!ours.contains(e) && (foreignMarker || !e.equals(IN_PROGRESS))) {
                    others.add(e);
                }
            }
            if (!qualmdps && !others.isEmpty() && !force) {
                throw new InvalidInputException(dir + ": folder is not empty and holds no qualmdp record ("
                        + (foreignRecord == null ? "no " + RECORD : foreignRecord + " is not one")
                        + "); pass --force to write into it anyway (files qualmdp did not write are never deleted)");
            }
            Set<String> conflicts = new TreeSet<>(planned);
            conflicts.add(recordName);
            conflicts.add(IN_PROGRESS);
            conflicts.retainAll(others);
            if (!conflicts.isEmpty() && !force) {
                String f = conflicts.iterator().next();
                String why = changed.getOrDefault(f, "not written by qualmdp (no record or marker here names it)");
                throw new InvalidInputException(dir.resolve(f) + ": " + why + "; pass --force to overwrite it");
            }
            Set<String> leaves = new TreeSet<>(planned);
            leaves.removeAll(conflicts);
            leaves.addAll(ours);
            if (!conflicts.contains(recordName)) {
                // written last: a kill while it is written, or before the marker goes, leaves it
                leaves.add(recordName);
            }
            leaves.remove(IN_PROGRESS);
            this.old = ours;
            this.marker = new InProgress(InProgress.FORMAT, command, runId(), ProcessHandle.current().pid(),
                    Instant.now().toString(), List.copyOf(leaves));
            writeJson(dir.resolve(IN_PROGRESS), marker);
            try {
                for (String n : RECORDS) {
                    if (ours.contains(n)) {
                        Files.deleteIfExists(dir.resolve(n));
                    }
                }
                for (String n : ours) {
                    if (!isCache(n) && !n.equals(IN_PROGRESS)) {
                        Files.deleteIfExists(dir.resolve(n));
                    }
                }
                for (String n : strays) {
                    OutputFiles.deleteIfStale(dir.resolve(n));
                }
            } catch (IOException e) {
                throw new UncheckedIOException("cannot clear the earlier run in " + dir + ": "
                        + OutputFiles.reason(e), e);
            }
        }

        /** Refuses an input that is a file of this folder that the run deletes ({@code ours}) or writes. */
        private void checkInputs(Collection<Path> inputs, Set<String> ours) {
            for (Path in : inputs) {
                Path real;
                try {
                    real = in.toRealPath();
                    if (!real.getParent().equals(dir.toRealPath())) {
                        continue;
                    }
                } catch (IOException e) {
                    continue; // no such input: its reader says so
                }
                String n = real.getFileName().toString();
                if (ours.contains(n) || planned.contains(n) || n.equals(recordName)) {
                    throw new InvalidInputException(in + ": is a file of the output folder " + dir + ", which this "
                            + command + " replaces; copy it out of the folder or choose another --out");
                }
            }
        }

        private static String runId() {
            return ProcessHandle.current().pid() + "-" + System.currentTimeMillis() + "-" + RUNS.incrementAndGet();
        }

        /** The folder. */
        public Path dir() {
            return dir;
        }

        /** This run's marker. */
        public InProgress marker() {
            return marker;
        }

        /**
         * The path of the run's file {@code name}, which becomes part of the run (listed in the
         * manifest if it exists at commit).
         *
         * @throws IllegalStateException when {@code name} was not planned at {@link #open}
         */
        public Path file(String name) {
            if (!planned.contains(name)) {
                throw new IllegalStateException(name + " is not a planned file of this " + command);
            }
            claimed.add(name);
            return dir.resolve(name);
        }

        /** Claims files written into the folder by a writer that names them itself (see {@link #file}). */
        public void wrote(Collection<Path> files) {
            for (Path p : files) {
                if (!Objects.equals(p.toAbsolutePath().getParent(), dir.toAbsolutePath())) {
                    throw new IllegalStateException(p + " is not in " + dir);
                }
                file(p.getFileName().toString());
            }
        }

        /**
         * Finishes the run: deletes the earlier run's leftovers that this one did not write, writes
         * {@code record} completed with this run's id, times and manifest as the folder's record,
         * and removes the in-progress marker.
         *
         * @return the record written
         */
        public RunRecord commit(RunRecord record) {
            List<RunRecord.FileEntry> manifest = new ArrayList<>();
            for (String n : new TreeSet<>(claimed)) {
                Path p = dir.resolve(n);
                if (Files.isRegularFile(p, LinkOption.NOFOLLOW_LINKS)) {
                    try {
                        manifest.add(new RunRecord.FileEntry(n, Files.size(p), Hashes.sha256(p)));
                    } catch (IOException e) {
                        throw new UncheckedIOException("cannot read " + p + ": " + OutputFiles.reason(e), e);
                    }
                }
            }
            try {
                for (String n : old) {
                    if (!claimed.contains(n) && !n.equals(IN_PROGRESS)) {
                        Files.deleteIfExists(dir.resolve(n));
                    }
                }
            } catch (IOException e) {
                throw new UncheckedIOException("cannot clear the earlier run in " + dir + ": "
                        + OutputFiles.reason(e), e);
            }
            RunRecord done = record.completed(marker.runId(), marker.started(), Instant.now().toString(), manifest);
            writeJson(dir.resolve(recordName), done);
            try {
                Files.deleteIfExists(dir.resolve(IN_PROGRESS));
            } catch (IOException e) {
                throw new UncheckedIOException("cannot remove " + dir.resolve(IN_PROGRESS) + ": "
                        + OutputFiles.reason(e), e);
            }
            committed = true;
            return done;
        }

        /**
         * Ends the session. A run that did not commit leaves its marker (the folder is incomplete)
         * unless none of its files is there: then the marker goes, and the folder too when the
         * session created it and it is empty.
         */
        @Override
        public void close() {
            if (closed) {
                return;
            }
            try {
                end();
                closed = true;
            } catch (OutOfMemoryError e) {
                // the failed command still holds its memory: finish once it has let go (retryUnclosed)
                UNCLOSED.add(this);
                throw e;
            }
        }

        private void end() {
            try {
                if (!committed) {
                    boolean any = marker.files().stream().anyMatch(n -> Files.exists(dir.resolve(n),
                            LinkOption.NOFOLLOW_LINKS));
                    if (!any) {
                        Files.deleteIfExists(dir.resolve(IN_PROGRESS));
                    }
                }
            } catch (IOException e) {
                // the marker stays: the folder says it is incomplete
            } finally {
                lock.close();
                if (!committed) {
                    removeIfEmpty(dir, created);
                }
            }
        }
    }

    /**
     * Rewrites some files of a finished run in place ({@code qualmdp figures}): under the folder's
     * lock and its in-progress marker (a kill leaves the folder marked incomplete), {@code writer}
     * writes files whose names are among {@code names} and returns them; the files of {@code names}
     * that the record lists and the writer did not write are deleted; the record keeps everything
     * else and lists the new files with their digests.
     *
     * @param writes the names among {@code names} that the writer is to write: one that exists and
     *               that the record does not list (a user's) refuses the amendment unless {@code force}
     * @return the record written
     * @throws InvalidInputException when the folder is not a finished qualmdp run whose files match
     *         its record, or a file of {@code writes} is not the record's (unless {@code force}: then
     *         only a missing record refuses)
     */
    public static RunRecord amend(Path dir, String command, Collection<String> names, Collection<String> writes,
                                  boolean force, java.util.function.Supplier<List<Path>> writer) {
        Status st0 = status(dir);
        if (st0.state() != State.COMPLETE && !(force && st0.state() == State.MODIFIED)) {
            throw new InvalidInputException(st0.detail() + (st0.state() == State.MODIFIED
                    ? "; pass --force to redraw anyway" : ""));
        }
        try (FolderLock lock = FolderLock.acquire(dir, command)) {
            Status st = status(dir);
            if (st.state() != State.COMPLETE && !(force && st.state() == State.MODIFIED)) {
                throw new InvalidInputException(st.detail());
            }
            if (!force && Files.exists(dir.resolve(IN_PROGRESS), LinkOption.NOFOLLOW_LINKS)) {
                // status is COMPLETE or MODIFIED, so this file is no qualmdp marker
                throw new InvalidInputException(dir.resolve(IN_PROGRESS) + ": not a qualmdp in-progress marker"
                        + " (it does not parse as one); pass --force to overwrite it");
            }
            String recordName = Files.exists(dir.resolve(RECORD)) && readRecord(dir.resolve(RECORD)) != null ? RECORD
                    : COMPARE_RECORD;
            RunRecord r = st.record();
            if (!force) {
                // a file of a name to write that the record does not list is a user's (a figure that an
                // older version did not draw, say): the same rule as a run's
                Set<String> listed = new TreeSet<>();
                r.files().forEach(f -> listed.add(f.name()));
                for (String n : new TreeSet<>(writes)) {
                    if (!listed.contains(n) && Files.exists(dir.resolve(n), LinkOption.NOFOLLOW_LINKS)) {
                        throw new InvalidInputException(dir.resolve(n) + ": not written by qualmdp (" + recordName
                                + " does not list it); pass --force to overwrite it");
                    }
                }
            }
            Set<String> all = new TreeSet<>(names);
            r.files().forEach(f -> all.add(f.name()));
            all.add(recordName);
            InProgress marker = new InProgress(InProgress.FORMAT, command, r.runId(), ProcessHandle.current().pid(),
                    Instant.now().toString(), List.copyOf(all));
            writeJson(dir.resolve(IN_PROGRESS), marker);
            Set<String> written = new TreeSet<>();
            for (Path p : writer.get()) {
                String n = p.getFileName().toString();
                if (!names.contains(n) || !Objects.equals(p.toAbsolutePath().getParent(), dir.toAbsolutePath())) {
                    throw new IllegalStateException(p + " is not one of the files to rewrite in " + dir);
                }
                written.add(n);
            }
            List<RunRecord.FileEntry> manifest = new ArrayList<>();
            try {
                for (RunRecord.FileEntry f : r.files()) {
                    if (!names.contains(f.name())) {
                        manifest.add(f);
                    } else if (!written.contains(f.name())) {
                        Files.deleteIfExists(dir.resolve(f.name()));
                    }
                }
                for (String n : written) {
                    Path p = dir.resolve(n);
                    manifest.add(new RunRecord.FileEntry(n, Files.size(p), Hashes.sha256(p)));
                }
            } catch (IOException e) {
                throw new UncheckedIOException("cannot update " + dir + ": " + OutputFiles.reason(e), e);
            }
            manifest.sort(java.util.Comparator.comparing(RunRecord.FileEntry::name));
            RunRecord done = new RunRecord(r.format(), r.command(), r.runId(), r.started(), r.finished(), r.inputs(),
                    r.seed(), r.settings(), r.versions(), r.timingsMillis(), r.results(), manifest);
            writeJson(dir.resolve(recordName), done);
            try {
                Files.deleteIfExists(dir.resolve(IN_PROGRESS));
            } catch (IOException e) {
                throw new UncheckedIOException("cannot remove " + dir.resolve(IN_PROGRESS) + ": "
                        + OutputFiles.reason(e), e);
            }
            return done;
        }
    }

    private static final java.util.Queue<Session> UNCLOSED = new java.util.concurrent.ConcurrentLinkedQueue<>();

    /**
     * Ends the sessions whose {@link Session#close} ran out of memory (while the failed command
     * still held its data); to be called once the command has returned.
     */
    public static void retryUnclosed() {
        for (Session s; (s = UNCLOSED.poll()) != null; ) {
            s.close();
        }
    }

    private static void writeJson(Path file, Object value) {
        try {
            OutputFiles.writeString(file, true, MAPPER.writeValueAsString(value) + "\n");
        } catch (JsonProcessingException e) {
            throw new IllegalStateException(e);
        }
    }

    /** {@code value} as the indented JSON that records are written in. */
    public static String json(Object value) {
        try {
            return MAPPER.writeValueAsString(value) + "\n";
        } catch (JsonProcessingException e) {
            throw new IllegalStateException(e);
        }
    }
}
