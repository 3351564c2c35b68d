package io.github.qualmdp.job;

import io.github.qualmdp.eval.Experiment;
import io.github.qualmdp.eval.GridOracle;
import io.github.qualmdp.eval.Oracle;
import io.github.qualmdp.eval.OracleCache;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.RunLayout;
import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.learn.Limits;
import io.github.qualmdp.refine.RefineOptions;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scorable;
import io.github.qualmdp.sim.World;
import io.github.qualmdp.sim.control.ControlSystem;

import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Objects;
import java.util.Set;

/**
 * What a {@link CompareJob} measures and where it writes, checked once, here: no system twice (its
 * rows and oracle cache would mix), the oracle cache a folder whose files of a cache's name are
 * caches (unless {@code force}), every scenario's oracle, shapes and grid within the limits, and
 * every run's exploration, evaluation and solve count valid, all before a folder is opened.
 *
 * @param entries     the systems, each with its seeds and its generated set, in the order they run
 * @param sets        the labels of the generated sets, in order (a set may be empty)
 * @param out         the output folder
 * @param force       write into a folder (or over cache files) that qualmdp did not write
 * @param oracleCache the folder of the robot worlds' oracle caches (null: the output folder)
 * @param transitions transitions per exploration (null: a scenario's own, {@value #DEFAULT_SYSTEM_TRANSITIONS}
 *                    for a control system)
 * @param gridCell    the grid baseline's cell on a robot world
 * @param repeat      solves per model to time (null: {@value #DEFAULT_REPEAT} for a named scenario,
 *                    {@value #DEFAULT_GENERATED_REPEAT} for a generated one)
 * @param model       the learning settings
 * @param evaluation  the oracle's and the evaluation's settings
 * @param refine      the refinement (null: no refined row)
 * @param ablation    with refinement, also refine with each criterion alone and score it
 */
public record CompareSettings(List<Entry> entries, List<String> sets, Path out, boolean force, Path oracleCache,
                              Integer transitions, double gridCell, Integer repeat, ModelSettings model,
                              EvaluationSettings evaluation, RefineOptions refine, boolean ablation) {
    /** Exploration seeds of a named scenario when none are given. */
    public static final List<Long> DEFAULT_SEEDS = List.of(1L, 2L, 3L);
    /** Solves per model to time for a named scenario when none is given. */
    public static final int DEFAULT_REPEAT = 11;
    /**
     * Solves per model to time for a generated world when none is given: a set reports the median
     * over its worlds of the solve-time ratio, which needs no 11 solves a world.
     */
    public static final int DEFAULT_GENERATED_REPEAT = 3;
    /** Transitions a control system's exploration takes when none are given. */
    public static final int DEFAULT_SYSTEM_TRANSITIONS = SimulatedSystem.Control.DEFAULT_TRANSITIONS;

    /** What the legend adds when control systems are measured: where their models differ from the robot world's. */
    public static final String SYSTEMS_LEGEND = "- **control systems**: each explored from its own starts for its own "
            + "episode length, at its family's discount; the grid has round(20^(2/d)) cells a side over each of its d "
            + "variables' bounds (not --grid-cell); the motion prior and the refinement's obstacle and reward-extent "
            + "criteria are used only where the log passes the motion check (a move's displacement independent of where "
            + "it starts), which control logs fail; the oracle is value iteration on the true dynamics over the "
            + "family's grid.\n";

    /**
     * A system to measure, with its exploration seeds and the generated set it belongs to.
     *
     * @param system the robot world of a scenario or a control system
     * @param seeds  the exploration seeds
     * @param set    the label of its generated set, or null for a named scenario
     */
    public record Entry(SimulatedSystem system, List<Long> seeds, String set) {
        public Entry {
            Objects.requireNonNull(system, "system");
            seeds = List.copyOf(seeds);
        }

        /** The system's name (a row of the table). */
        public String name() {
            return system.name();
        }
    }

    public CompareSettings {
        entries = List.copyOf(entries);
        sets = List.copyOf(sets);
        Objects.requireNonNull(out, "out");
        Objects.requireNonNull(model, "model");
        Objects.requireNonNull(evaluation, "evaluation");
        Set<String> seen = new HashSet<>();
        for (Entry e : entries) {
            if (!seen.add(e.name())) {
                throw new InvalidInputException("compare: scenario " + e.name()
                        + " is given twice (its rows and oracle cache would mix)");
            }
        }
        if (oracleCache != null && Files.exists(oracleCache) && !Files.isDirectory(oracleCache)) {
            throw new InvalidInputException(oracleCache + ": is a file, expected a folder (--oracle-cache)");
        }
        if (oracleCache != null && oracleCache.toAbsolutePath().normalize().equals(out.toAbsolutePath().normalize())) {
            oracleCache = null; // the output folder's own caches, which its manifest lists
        }
        GridCell.check("compare: grid cell", gridCell);
        model.options(0.9); // the learning flags, checked before any system
        for (Entry e : entries) {
            if (e.system() instanceof SimulatedSystem.Robot r) {
                requireFeasible(r.scenario(), oracleCache, force, gridCell, model, evaluation);
            }
        }
        for (Entry e : entries) {
            for (long seed : e.seeds()) {
                checkRun(e, seed, transitions, gridCell, repeat, model, evaluation, refine);
            }
        }
    }

    /** The folder's files that the comparison may write (the oracle caches of its scenarios among them). */
    public List<String> files() {
        List<String> files = new ArrayList<>(List.of(RunLayout.TABLE_MD, RunLayout.TABLE_CSV, RunLayout.ABLATION_MD,
                RunLayout.SUMMARY_MD, RunLayout.SUMMARY_CSV));
        files.addAll(RunLayout.comparisonFigures());
        if (oracleCache == null) {
            for (Entry e : entries) {
                if (e.system() instanceof SimulatedSystem.Robot r) {
                    files.add(RunLayout.compareOracle(r.scenario().name()));
                }
            }
        }
        return files;
    }

    /** The legend of the tables. */
    public String legend() {
        return CompareJob.legend(this);
    }

    /** The settings of the run of robot world {@code e} with exploration seed {@code seed}. */
    Experiment.Settings experiment(Entry e, long seed) {
        Scenario s = ((SimulatedSystem.Robot) e.system()).scenario();
        return experiment(s, seed, transitions, gridCell, solveRepeats(e, repeat), model, evaluation, refine);
    }

    /**
     * The settings of the run of control system {@code e} with exploration seed {@code seed}: its
     * exploration episode length, the grid baseline's cells per variable
     * ({@link Experiment#defaultGridCells}), the system's oracle grid.
     */
    Experiment.SystemSettings systemSettings(Entry e, long seed) {
        SimulatedSystem.Control c = (SimulatedSystem.Control) e.system();
        return systemSettings(c, seed, transitions, solveRepeats(e, repeat), model, evaluation, refine);
    }

    private static void checkRun(Entry e, long seed, Integer transitions, double gridCell, Integer repeat,
                                 ModelSettings model, EvaluationSettings evaluation, RefineOptions refine) {
        if (e.system() instanceof SimulatedSystem.Robot r) {
            experiment(r.scenario(), seed, transitions, gridCell, solveRepeats(e, repeat), model, evaluation, refine);
        } else if (e.system() instanceof SimulatedSystem.Control c) {
            systemSettings(c, seed, transitions, solveRepeats(e, repeat), model, evaluation, refine);
        }
    }

    private static Experiment.Settings experiment(Scenario s, long seed, Integer transitions, double gridCell,
                                                  int repeats, ModelSettings model, EvaluationSettings evaluation,
                                                  RefineOptions refine) {
        try {
            return new Experiment.Settings(transitions != null ? transitions : s.exploration().transitions(),
                    s.exploration().episodeLength(), seed, gridCell, evaluation.oracle(s), evaluation.evaluation(),
                    repeats, model.options(s.discount())).withRefine(refine);
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException("compare: " + e.getMessage());
        }
    }

    private static Experiment.SystemSettings systemSettings(SimulatedSystem.Control c, long seed, Integer transitions,
                                                            int repeats, ModelSettings model,
                                                            EvaluationSettings evaluation, RefineOptions refine) {
        ControlSystem cs = c.system();
        try {
            return new Experiment.SystemSettings(transitions != null ? transitions : DEFAULT_SYSTEM_TRANSITIONS,
                    cs.episodeLength(), seed, Experiment.defaultGridCells(cs), cs.oracleCells(),
                    GridOracle.Options.defaults(), evaluation.evaluation(), repeats, model.options(c.discount()), refine);
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException("compare: " + e.getMessage());
        }
    }

    private static int solveRepeats(Entry e, Integer repeat) {
        return repeat != null ? repeat : e.set() == null ? DEFAULT_REPEAT : DEFAULT_GENERATED_REPEAT;
    }

    /**
     * Refuses a scenario whose oracle, shapes or grid exceed the limits, and a file of its cache's
     * name in {@code oracleCache} that the run would replace but that is no qualmdp oracle cache (a
     * user's file, a link, a damaged cache), unless {@code force}.
     */
    private static void requireFeasible(Scenario s, Path oracleCache, boolean force, double gridCell,
                                        ModelSettings model, EvaluationSettings evaluation) {
        if (oracleCache != null) {
            Path cache = oracleCache.resolve(RunLayout.compareOracle(s.name()));
            if (Files.isDirectory(cache, LinkOption.NOFOLLOW_LINKS)) {
                throw new InvalidInputException(cache + ": is a folder, expected an oracle cache file (--oracle-cache)");
            }
            if (!force && Files.exists(cache, LinkOption.NOFOLLOW_LINKS) && !OracleCache.isCache(cache)) {
                throw new InvalidInputException(cache + ": exists and is not a qualmdp oracle cache"
                        + (Files.isSymbolicLink(cache) ? " (a symbolic link)" : "") + "; pass --force to overwrite it");
            }
        }
        Oracle.Options oracle = evaluation.oracle(s);
        Oracle.requireFeasible(s, oracle);
        Limits limits = model.options(s.discount()).limits();
        Scorable.require(s, oracle.cell(), limits.shapes(), limits.obstacles(), "--limit NAME=N raises it");
        Learner.requireGridFeasible(Learner.gridCells(new double[] {s.area().xMin(), s.area().yMin()},
                new double[] {s.area().xMax(), s.area().yMax()}, gridCell), World.ACTIONS.size(), gridCell);
    }
}
