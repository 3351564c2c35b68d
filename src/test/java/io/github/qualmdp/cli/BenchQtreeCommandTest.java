package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** {@code qualmdp bench qtree} runs every stage on a simulated or synthetic log (no timing asserted). */
class BenchQtreeCommandTest {
    @Test
    void smallBenchRunsOnTheSimulatorAndOnTheSyntheticLog() {
        CliHarness.Result sim = CliHarness.run("bench", "qtree", "--transitions", "3000",
                "one-goal");
        assertEquals(0, sim.status(), sim.err());
        assertTrue(sim.out().contains("explored in one-goal, seed 1"), sim.out());
        assertTrue(sim.out().contains("explore (simulator)") && sim.out().contains("split by action"), sim.out());
        CliHarness.Result syn = CliHarness.run("bench", "qtree", "--transitions", "3000", "--synthetic",
                "--seed", "5");
        assertEquals(0, syn.status(), syn.err());
        assertTrue(syn.out().contains("synthetic transitions, seed 5"), syn.out());
        assertTrue(syn.out().contains("generate log"), syn.out());
    }

    @Test
    void unknownScenarioIsBadInput() {
        CliHarness.Result r = CliHarness.run("bench", "qtree", "no-such-world");
        assertEquals(Cli.BAD_INPUT, r.status(), r.out());
        assertTrue(r.err().contains("no-such-world"), r.err());
    }
}
