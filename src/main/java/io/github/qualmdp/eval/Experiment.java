package io.github.qualmdp.eval;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.learn.ModelKind;
import io.github.qualmdp.learn.Stages;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.scenario.Area;
import io.github.qualmdp.refine.RefineOptions;
import io.github.qualmdp.refine.Refinement;
import io.github.qualmdp.refine.Refiner;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.sim.DynamicSystem;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.function.LongConsumer;

/**
 * One measured run on a scenario: random exploration with a seed, the qualitative MDP and the
 * uniform-grid baseline learned from the same samples, the oracle, and every policy scored in
 * the simulator with common random numbers. Everything but the timings is a function of the
 * scenario and the settings.
 */
public final class Experiment {
    private Experiment() {
    }

    /** The most solves per model that a run times. */
    public static final int MAX_SOLVE_REPEATS = 1_000;

    /**
     * Settings of a run: exploration size, episode length and seed; the grid baseline's cell;
     * the oracle and evaluation settings; how many times each model is solved to time it (the
     * median is reported); the learning options (their discount is replaced by the scenario's, a
     * missing domain by its area; their motion prior serves the grid and refined models, never the
     * paper's qualitative model);
     * the refinement of the qualitative model (null: none, no "refined" model).
     */
    public record Settings(int transitions, int episodeLength, long seed, double gridCell, Oracle.Options oracle,
                           Evaluator.Options evaluation, int solveRepeats, LearnOptions learn, RefineOptions refine) {
        /** Settings without refinement. */
        public Settings(int transitions, int episodeLength, long seed, double gridCell, Oracle.Options oracle,
                        Evaluator.Options evaluation, int solveRepeats, LearnOptions learn) {
            this(transitions, episodeLength, seed, gridCell, oracle, evaluation, solveRepeats, learn, null);
        }

        /** These settings with refinement {@code r} (null: none). */
        public Settings withRefine(RefineOptions r) {
            return new Settings(transitions, episodeLength, seed, gridCell, oracle, evaluation, solveRepeats, learn, r);
        }

        public Settings {
            if (transitions < 1) {
                throw new IllegalArgumentException("transitions must be >= 1, got " + transitions);
            }
            io.github.qualmdp.scenario.Exploration.requireFits("--transitions", transitions);
            if (episodeLength < 1) {
                throw new IllegalArgumentException("episode length must be >= 1, got " + episodeLength);
            }
            if (!(gridCell > 0) || !Double.isFinite(gridCell)) {
                throw new IllegalArgumentException("grid cell must be a finite number > 0, got " + gridCell);
            }
            if (solveRepeats < 1 || solveRepeats > MAX_SOLVE_REPEATS) {
                // each repeat is a full solve, timed into an array: a billion is hours and gigabytes
                throw new IllegalArgumentException("--repeat (solves per model to time) must be 1 to "
                        + MAX_SOLVE_REPEATS + ", got " + solveRepeats);
            }
        }

        /** The scenario's exploration block, a 0.5 m grid, default oracle and evaluation, 5 solves. */
        public static Settings defaults(Scenario s) {
            return new Settings(s.exploration().transitions(), s.exploration().episodeLength(),
                    s.exploration().seed(), 0.5, Oracle.Options.defaults(s), Evaluator.Options.defaults(), 5,
                    LearnOptions.defaults(s.discount()));
        }
    }

    /** The label of the refined model's row. */
    public static final String REFINED = ModelKind.REFINED.label();

    /**
     * What a run produced: the data, the models, the oracle, the measurements and timings (ms);
     * {@code refinement} is null when the settings ask for none.
     */
    public record Outcome(Scenario scenario, World world, TransitionDataset data, LearnedModel qualitative,
                          LearnedModel grid, Oracle oracle, ScenarioResult result, Map<String, Long> timingsMillis,
                          Refinement refinement) implements Measurement {
        /** An outcome without refinement. */
        public Outcome(Scenario scenario, World world, TransitionDataset data, LearnedModel qualitative,
                       LearnedModel grid, Oracle oracle, ScenarioResult result, Map<String, Long> timingsMillis) {
            this(scenario, world, data, qualitative, grid, oracle, result, timingsMillis, null);
        }

        @Override
        public String name() {
            return scenario.name();
        }

        @Override
        public String description() {
            return scenario.description();
        }

        @Override
        public String starts() {
            return "uniformly drawn free starts";
        }

        @Override
        public double discount() {
            return scenario.discount();
        }

        @Override
        public io.github.qualmdp.files.RunRecord.Input input() {
            return RunRecords.scenario(scenario);
        }
    }

    /**
     * Runs every stage as {@link #run(Scenario, Settings, Path, Stages)} does, reporting the
     * exploration's progress to {@code exploreProgress} alone.
     */
    public static Outcome run(Scenario scenario, Settings st, Path oracleCache, LongConsumer exploreProgress) {
        return run(scenario, st, oracleCache, (name, total) -> name.equals(EXPLORE) ? new Stages.Stage() {
            @Override
            public void progress(long done) {
                exploreProgress.accept(done);
            }

            @Override
            public void close() {
            }
        } : Stages.Stage.NONE);
    }

    /** The name of the exploration stage reported to {@link Stages}. */
    public static final String EXPLORE = "explore";

    /**
     * Runs every stage, each reported to {@code stages}; the oracle comes from {@code oracleCache}
     * when it holds it (null: no cache). The oracle depends on the scenario alone: it is solved on its
     * own thread while the models are learned (its timing is its own duration), and joined before the
     * evaluation (the stage {@code "wait for the oracle"}); stages are reported from the calling
     * thread only.
     */
    public static Outcome run(Scenario scenario, Settings st, Path oracleCache, Stages stages) {
        Map<String, Long> ms = new LinkedHashMap<>();
        World world = new World(scenario);
        ExecutorService side = Executors.newSingleThreadExecutor(r -> {
            Thread th = new Thread(r, "oracle");
            th.setDaemon(true);
            return th;
        });
        Future<Timed<Oracle>> pending;
        try {
            pending = side.submit(() -> {
                long t0 = System.nanoTime();
                Oracle o;
                if (oracleCache == null) {
                    Oracle.requireFeasible(scenario, st.oracle());
                    o = Oracle.solve(scenario, world, scenario.discount(), st.oracle());
                } else {
                    o = OracleCache.solve(scenario, world, scenario.discount(), st.oracle(), oracleCache, true);
                }
                return new Timed<>(o, millis(t0));
            });
        } finally {
            side.shutdown();
        }
        // a failure while learning cancels the oracle, so no solve outlives its run
        boolean joined = false;
        long t = System.nanoTime();
        TransitionDataset data;
        LearnedModel q;
        LearnedModel g;
        Refinement rf = null;
        Timed<Oracle> solved;
        try {
            try (Stages.Stage s = stages.begin(EXPLORE, st.transitions())) {
                data = Explorer.explore(world, st.transitions(), st.episodeLength(), st.seed(), s::progress);
            }
            ms.put("explore", millis(t));
            LearnOptions lo = st.learn().withSolver(st.learn().solver().withGamma(scenario.discount()));
            if (lo.domain() == null) {
                Area a = scenario.area();
                lo = lo.withDomain(Box.domain(new double[] {a.xMin(), a.yMin()}, new double[] {a.xMax(), a.yMax()}));
            }
            // the paper's model keeps the paper's K2 DBNs; the grid and the refined model get the motion prior
            q = Learner.qualitative(data, data, lo.withMotion(null), stages);
            ms.put("learnQualitative", q.learnNanos() / 1_000_000);
            g = Learner.grid(data, data, st.gridCell(), lo, stages);
            ms.put("learnGrid", g.learnNanos() / 1_000_000);
            if (st.refine() != null) {
                try (Stages.Stage s = stages.begin("refine", 0)) {
                    rf = Refiner.refine(q, data, st.refine(), lo);
                }
                ms.put("refine", rf.nanos() / 1_000_000);
            }
            // the oracle was solved on its own thread meanwhile: the stage is the wait for it, its timing
            // is the oracle's own duration
            try (Stages.Stage s = stages.begin("wait for the oracle", 0)) {
                solved = join(pending);
            }
            joined = true;
        } finally {
            if (!joined) {
                pending.cancel(true);
            }
        }
        Oracle oracle = solved.value();
        ms.put("oracle", solved.millis());
        t = System.nanoTime();
        Evaluator ev = new Evaluator(world, scenario.discount(), st.evaluation());
        Scores sc = scoreAll(ev, oracle, q, g, rf, st.solveRepeats(), stages);
        Returns jo = sc.oracle();
        Returns jr = sc.random();
        List<ModelScore> scores = sc.models();
        ms.put("evaluate", millis(t));
        ScenarioResult r = new ScenarioResult(scenario.name(), st.seed(), data.size(), oracle.states(), jo, jr, scores);
        return new Outcome(scenario, world, data, q, g, oracle, r, ms, rf);
    }

    /** The returns of the oracle and the random policy, and every model's score row. */
    private record Scores(Returns oracle, Returns random, List<ModelScore> models) {
    }

    /**
     * Scores the oracle, the random policy and the models (the paper's, the grid, the refined one
     * when {@code rf} is not null) with {@code ev}, reporting to the stage {@code "evaluate"}.
     */
    private static Scores scoreAll(Evaluator ev, Controller oracle, LearnedModel q, LearnedModel g, Refinement rf,
                                   int solveRepeats, Stages stages) {
        List<ModelScore> scores = new ArrayList<>();
        Returns jo;
        Returns jr;
        try (Stages.Stage s = stages.begin("evaluate", rf == null ? 4 : 5)) {
            jo = ev.evaluate(oracle);
            s.progress(1);
            jr = ev.evaluateRandom();
            s.progress(2);
            for (LearnedModel m : List.of(q, g)) {
                scores.add(score(m, ev.evaluate(m::act), jo, jr, solveRepeats));
                s.progress(scores.size() + 2);
            }
            if (rf != null) {
                LearnedModel m = rf.model();
                scores.add(score(REFINED, m, ev.evaluate(m::act), jo, jr, solveRepeats));
                s.progress(5);
            }
        }
        return new Scores(jo, jr, scores);
    }

    /** Cells a side of {@link #defaultGridCells}'s grid over two variables: the robot world's 50 cm cell over 10 m. */
    public static final int GRID_CELLS_2D = 20;

    /**
     * The grid baseline's default cell size on each variable of {@code system}: its range over
     * {@code round(20^(2/d))} cells for d variables, so that the grid keeps the robot world's
     * resolution (20 cells a side, 400 cells over two variables) whatever the variables' units, and
     * about 400 cells over any number of them (4 a side over four).
     */
    public static double[] defaultGridCells(DynamicSystem system) {
        List<DynamicSystem.Variable> vs = system.variables();
        long side = Math.max(2, Math.round(Math.pow(GRID_CELLS_2D, 2.0 / vs.size())));
        return vs.stream().mapToDouble(v -> v.range() / side).toArray();
    }

    /**
     * Settings of a run on a simulated system other than a scenario's robot world (a control
     * task): exploration size, episode length and seed; the grid baseline's cell size on each
     * continuous variable; the oracle's cells on each variable and its sampling; the evaluation;
     * the solves to time; the learning options (their discount is replaced by the run's, a missing
     * domain by the variables' bounds); the refinement (null: none).
     */
    public record SystemSettings(int transitions, int episodeLength, long seed, double[] gridCells, int[] oracleCells,
                                 GridOracle.Options oracle, Evaluator.Options evaluation, int solveRepeats,
                                 LearnOptions learn, RefineOptions refine) {
        public SystemSettings {
            if (transitions < 1 || episodeLength < 1 || solveRepeats < 1) {
                throw new IllegalArgumentException("transitions, episode length and solve repeats must be >= 1, got "
                        + transitions + ", " + episodeLength + ", " + solveRepeats);
            }
            gridCells = gridCells.clone();
            oracleCells = oracleCells.clone();
            for (double c : gridCells) {
                if (!(c > 0) || !Double.isFinite(c)) {
                    throw new IllegalArgumentException("grid cells must be finite numbers > 0, got "
                            + Arrays.toString(gridCells));
                }
            }
        }

        /** The grid baseline's cell size on each variable (a copy). */
        @Override
        public double[] gridCells() {
            return gridCells.clone();
        }

        /** The oracle's cells on each variable (a copy). */
        @Override
        public int[] oracleCells() {
            return oracleCells.clone();
        }
    }

    /**
     * What a run on a system produced: the data, the models (the refinement null when none was
     * asked), the oracle, the measurements and timings (ms), and the discount it was run at.
     */
    public record SystemOutcome(DynamicSystem system, TransitionDataset data, LearnedModel qualitative,
                                LearnedModel grid, Refinement refinement, GridOracle oracle, ScenarioResult result,
                                Map<String, Long> timingsMillis, double discount) implements Measurement {
        @Override
        public String name() {
            return system.name();
        }

        /** The system's name and constants ({@code pendulum-3{gravity=9.8, ...}}). */
        @Override
        public String description() {
            return "A control system: " + system + ".";
        }

        @Override
        public String starts() {
            return "the system's own starts";
        }

        @Override
        public io.github.qualmdp.files.RunRecord.Input input() {
            return RunRecords.system(system);
        }
    }

    /**
     * Runs every stage on {@code system} with discount {@code gamma}: exploration, the three models
     * learned from the same samples, the {@link GridOracle}, and every policy scored in the system
     * with common random numbers; each stage reported to {@code stages}. A function of the system
     * and the settings, timings aside.
     */
    public static SystemOutcome run(DynamicSystem system, double gamma, SystemSettings st, Stages stages) {
        Map<String, Long> ms = new LinkedHashMap<>();
        long t = System.nanoTime();
        TransitionDataset data;
        try (Stages.Stage s = stages.begin(EXPLORE, st.transitions())) {
            data = Explorer.explore(system, st.transitions(), st.episodeLength(), st.seed(), s::progress);
        }
        ms.put("explore", millis(t));
        LearnOptions lo = st.learn().withSolver(st.learn().solver().withGamma(gamma));
        if (lo.domain() == null) {
            List<DynamicSystem.Variable> vs = system.variables();
            lo = lo.withDomain(Box.domain(vs.stream().mapToDouble(DynamicSystem.Variable::lo).toArray(),
                    vs.stream().mapToDouble(DynamicSystem.Variable::hi).toArray()));
        }
        LearnedModel q = Learner.qualitative(data, data, lo.withMotion(null), stages);
        ms.put("learnQualitative", q.learnNanos() / 1_000_000);
        LearnedModel g = Learner.grid(data, data, st.gridCells(), lo, stages);
        ms.put("learnGrid", g.learnNanos() / 1_000_000);
        Refinement rf = null;
        if (st.refine() != null) {
            try (Stages.Stage s = stages.begin("refine", 0)) {
                rf = Refiner.refine(q, data, st.refine(), lo);
            }
            ms.put("refine", rf.nanos() / 1_000_000);
        }
        t = System.nanoTime();
        GridOracle oracle;
        try (Stages.Stage s = stages.begin("oracle", 0)) {
            oracle = GridOracle.solve(system, st.oracleCells(), gamma, st.oracle());
        }
        ms.put("oracle", millis(t));
        t = System.nanoTime();
        Scores sc = scoreAll(new Evaluator(system, gamma, st.evaluation()), oracle, q, g, rf, st.solveRepeats(), stages);
        ms.put("evaluate", millis(t));
        ScenarioResult r = new ScenarioResult(system.name(), st.seed(), data.size(), oracle.states(), sc.oracle(),
                sc.random(), sc.models());
        return new SystemOutcome(system, data, q, g, rf, oracle, r, ms, gamma);
    }

    /**
     * The score row of a model: sizes, times (median of {@code repeats} solves after one untimed
     * warm-up solve, so that the first model timed pays no JIT cost), returns, score.
     */
    public static ModelScore score(LearnedModel m, Returns j, Returns oracle, Returns random, int repeats) {
        return score(m.kind().label(), m, j, oracle, random, repeats);
    }

    /** {@link #score(LearnedModel, Returns, Returns, Returns, int)} under row label {@code label}. */
    public static ModelScore score(String label, LearnedModel m, Returns j, Returns oracle, Returns random,
                                   int repeats) {
        Learner.timeSolve(m);
        long[] solves = new long[repeats];
        for (int i = 0; i < repeats; i++) {
            solves[i] = Learner.timeSolve(m);
        }
        Arrays.sort(solves);
        double solve = solves[repeats / 2] / 1e9;
        return new ModelScore(label, m.qStates(), m.states(), m.nonZeros(), m.learnNanos() / 1e9, solve, j,
                Returns.normalizedScore(j.mean(), random.mean(), oracle.mean()));
    }

    /** A result and the milliseconds it took. */
    private record Timed<T>(T value, long millis) {
    }

    /** The task's result; its exception as thrown (unchecked ones unwrapped). */
    private static <T> T join(Future<T> f) {
        try {
            return f.get();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while solving the oracle", e);
        } catch (ExecutionException e) {
            if (e.getCause() instanceof RuntimeException re) {
                throw re;
            }
            if (e.getCause() instanceof Error err) {
                throw err;
            }
            throw new IllegalStateException(e.getCause());
        }
    }

    private static long millis(long t0) {
        return (System.nanoTime() - t0) / 1_000_000;
    }
}
