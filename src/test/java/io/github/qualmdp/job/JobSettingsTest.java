package io.github.qualmdp.job;

import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.learn.RewardTime;
import io.github.qualmdp.scenario.Scenarios;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The jobs' settings are checked once, when they are made, whoever makes them (the command line or
 * another caller), with the messages the command line has always given; and a job runs without the
 * command line.
 */
class JobSettingsTest {
    @TempDir
    Path dir;

    private static final RefineSettings NO_REFINE = RefineSettings.DEFAULTS;

    @Test
    void theGridCellIsCheckedInOnePlaceForEveryValueThatIsNotAFiniteNumberAboveZero() {
        for (double bad : new double[] {0, -0.5, Double.NaN, Double.POSITIVE_INFINITY}) {
            InvalidInputException e = assertThrows(InvalidInputException.class, () -> GridCell.check("--grid-cell", bad));
            assertEquals("--grid-cell must be a finite number > 0, got " + bad, e.getMessage());
        }
        assertEquals(0.25, GridCell.check("--grid-cell", 0.25));
    }

    @Test
    void learnSettingsRefuseABadDiscountGridCellOrRefinementEvenWhenBuiltDirectly() {
        Path data = dir.resolve("log.arff");
        var lo = ModelSettings.DEFAULTS.options(0.9);
        var format = LogSettings.DEFAULTS.format();
        assertEquals("--discount = 1.5 must be in (0, 1)", assertThrows(InvalidInputException.class,
                () -> new LearnJob.Settings(data, format, dir, false, RewardTime.T, 1.5, true, 0.5, null, lo, null,
                        true)).getMessage());
        assertEquals("--grid-cell must be a finite number > 0, got 0.0", assertThrows(InvalidInputException.class,
                () -> new LearnJob.Settings(data, format, dir, false, RewardTime.T, 0.9, true, 0, null, lo, null,
                        true)).getMessage());
        assertTrue(assertThrows(InvalidInputException.class, () -> LearnJob.Settings.of(data, LogSettings.DEFAULTS,
                dir, false, RewardTime.T1, 0.9, true, 0.5, null, ModelSettings.DEFAULTS,
                new RefineSettings("default", null, null, null, null), true)).getMessage()
                .startsWith("--refine needs the reward of the state left"));
    }

    @Test
    void runSettingsHoldTheSystemAsOneFieldAndCheckTheGridCell() {
        SimulatedSystem.Robot robot = SimulatedSystem.Robot.load("one-goal", null);
        assertEquals(Scenarios.text("one-goal"), robot.scenarioJson());
        RunJob.Settings st = RunJob.Settings.of(robot, null, false, 100, null, null, GridCell.DEFAULT,
                RunJob.DEFAULT_REPEAT, ModelSettings.DEFAULTS, EvaluationSettings.DEFAULTS, NO_REFINE, false, true);
        assertEquals(robot, st.system());
        assertEquals(Path.of("output", "one-goal"), st.out());
        assertEquals(100, st.experiment().transitions());
        assertEquals("run: grid cell must be a finite number > 0, got 0.0", assertThrows(InvalidInputException.class,
                () -> RunJob.Settings.of(robot, dir, false, 100, null, null, 0, 1, ModelSettings.DEFAULTS,
                        EvaluationSettings.DEFAULTS, NO_REFINE, false, true)).getMessage());
        assertEquals("--discount = 2.0 must be in (0, 1)", assertThrows(InvalidInputException.class,
                () -> SimulatedSystem.Robot.load("one-goal", 2.0)).getMessage());
        assertEquals(0.5, SimulatedSystem.Robot.load("one-goal", 0.5).scenario().discount());
    }

    @Test
    void exploreSettingsRefuseCountsBelowOne() {
        var s = SimulatedSystem.Robot.load("one-goal", null);
        assertEquals("--transitions must be > 0, got 0", assertThrows(InvalidInputException.class,
                () -> ExploreJob.Settings.of(s, 0, null, null, null, false)).getMessage());
        assertEquals("--episode-length must be > 0, got -1", assertThrows(InvalidInputException.class,
                () -> ExploreJob.Settings.of(s, null, -1, null, null, false)).getMessage());
    }

    @Test
    void exploreLearnAndActRunWithoutTheCommandLine() throws Exception {
        Path log = dir.resolve("e.arff");
        ExploreJob.Result e = new ExploreJob(ExploreJob.Settings.of(SimulatedSystem.Robot.load("one-goal", null), 2000, null, 3L, log,
                false), Reporter.SILENT).run();
        assertEquals(2000, e.transitions());
        assertTrue(Files.size(log) > 0);
        Path out = dir.resolve("learned");
        LearnJob.Result r = new LearnJob(LearnJob.Settings.of(log, LogSettings.DEFAULTS, out, false, RewardTime.T,
                0.9, false, GridCell.DEFAULT, 3L, ModelSettings.DEFAULTS, NO_REFINE, false), Reporter.SILENT).run();
        assertEquals(1, r.models().size());
        assertEquals("qualitative", r.models().get(0).label());
        assertTrue(Files.isRegularFile(out.resolve("model.json")));
        java.io.StringWriter answer = new java.io.StringWriter();
        ActJob.Result a = new ActJob(new ActJob.Settings(out.resolve("model.json"), null,
                "x=1.2,y=3.4,boundX=none,boundY=none", null, false, false)).run(answer);
        assertEquals(1, a.rows());
        assertTrue(List.of("right\n", "left\n", "up\n", "down\n").contains(answer.toString()), answer.toString());
    }
}
