package io.github.qualmdp.bench;

import io.github.qualmdp.cli.Cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** {@code BenchMain qtree} runs every stage on a simulated or synthetic log (no timing asserted). */
class BenchQtreeCommandTest {
    @Test
    void smallBenchRunsOnTheSimulatorAndOnTheSyntheticLog() {
        BenchHarness.Result sim = BenchHarness.run("qtree", "--transitions", "3000",
                "one-goal");
        assertEquals(0, sim.status(), sim.err());
        assertTrue(sim.out().contains("explored in one-goal, seed 1"), sim.out());
        assertTrue(sim.out().contains("explore (simulator)") && sim.out().contains("split by action"), sim.out());
        BenchHarness.Result syn = BenchHarness.run("qtree", "--transitions", "3000", "--synthetic",
                "--seed", "5");
        assertEquals(0, syn.status(), syn.err());
        assertTrue(syn.out().contains("synthetic transitions, seed 5"), syn.out());
        assertTrue(syn.out().contains("generate log"), syn.out());
    }

    @Test
    void unknownScenarioIsBadInput() {
        BenchHarness.Result r = BenchHarness.run("qtree", "no-such-world");
        assertEquals(Cli.BAD_INPUT, r.status(), r.out());
        assertTrue(r.err().contains("no-such-world"), r.err());
    }
}
