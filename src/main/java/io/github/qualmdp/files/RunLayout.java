package io.github.qualmdp.files;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import java.util.regex.Pattern;

/**
 * The layout of a run folder: the name of every file that {@code run}, {@code learn},
 * {@code abstract} and {@code compare} write, for writers and readers alike, the figures of a folder
 * in the viewer's order, and which names are qualmdp's. {@link RunStatus} reads a folder's record
 * and marker, {@link RunFolder} writes a run into it.
 */
public final class RunLayout {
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


    /** The records a folder may hold, in the order a reader looks for them. */
    static final List<String> RECORDS = List.of(RECORD, COMPARE_RECORD);
    private static final Pattern ACTION = Pattern.compile("[A-Za-z0-9._-]+");

    private RunLayout() {
    }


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

}
