package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * The small exploration that many tests start from: the bundled one-goal world explored by
 * {@code qualmdp explore} into a file (ARFF, or CSV for a name ending in {@code .csv}), the run
 * asserted to succeed.
 */
final class OneGoalLog {
    private OneGoalLog() {
    }

    /** Explores one-goal for {@code transitions} into {@code file} (more options after) and returns the file. */
    static Path explore(Path file, int transitions, String... more) {
        List<String> args = new ArrayList<>(List.of("explore", "one-goal", "--transitions", String.valueOf(transitions),
                "--out", file.toString()));
        args.addAll(List.of(more));
        CliHarness.Result r = CliHarness.run(args.toArray(String[]::new));
        assertEquals(0, r.status(), r.err());
        return file;
    }
}
