package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.SplittableRandom;

/**
 * Small learned models shared by the tests of the policy's ways to the robot (stream, generated
 * code, explanation), learned once per test JVM: the robot world's qualitative, grid and refined
 * models (x, y numeric in the Q-tree; boundX, boundY nominal) and a log's model with a nominal
 * variable of its own and a numeric variable outside the Q-tree (discretized), and that log's model
 * with both numeric variables periodic.
 */
final class PolicyModels {
    private static Path dir;

    private PolicyModels() {
    }

    /** The robot world's {@code model.json}, {@code grid-model.json}, {@code refined-model.json}, then the log's models. */
    static synchronized List<Path> all() {
        if (dir == null) {
            dir = learn();
        }
        return List.of(dir.resolve("robot/model.json"), dir.resolve("robot/grid-model.json"),
                dir.resolve("robot/refined-model.json"), dir.resolve("log/model.json"),
                dir.resolve("periodic/model.json"));
    }

    /** The robot world's qualitative model. */
    static Path robot() {
        return all().get(0);
    }

    /** The log's model (nominal {@code mode}, discretized {@code z}). */
    static Path log() {
        return all().get(3);
    }

    private static Path learn() {
        try {
            Path d = Files.createTempDirectory("qualmdp-policy-models-");
            d.toFile().deleteOnExit();
            Path log = OneGoalLog.explore(d.resolve("e.arff"), 2000);
            CliHarness.Result r = CliHarness.run("learn", "--data", log.toString(), "--out", d.resolve("robot").toString(),
                    "--refine", "--quiet");
            assertEquals(0, r.status(), r.err());
            Path csv = d.resolve("modes.csv");
            writeModesLog(csv, 1500, 7);
            r = CliHarness.run("learn", "--data", csv.toString(), "--out", d.resolve("log").toString(), "--reward-vars",
                    "x,y", "--discretize", "z=#3", "--no-grid", "--quiet");
            assertEquals(0, r.status(), r.err());
            // the same log with x (in the Q-tree) and z (discretized) declared periodic
            r = CliHarness.run("learn", "--data", csv.toString(), "--out", d.resolve("periodic").toString(),
                    "--reward-vars", "x,y", "--discretize", "z=#3", "--periodic", "x=0:4", "--periodic", "z=-1:1",
                    "--no-grid", "--quiet");
            assertEquals(0, r.status(), r.err());
            return d;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /**
     * A log of a made-up system: x, y in [0, 4], z in [-1, 1], a nominal mode (a, b, c), actions
     * east and north; the reward is 1 for x > 2 and y > 2 in mode c, else 0 (x, y and mode matter).
     */
    static void writeModesLog(Path csv, int rows, long seed) throws IOException {
        SplittableRandom rng = new SplittableRandom(seed);
        String[] modes = {"a", "b", "c"};
        StringBuilder b = new StringBuilder("x_t,y_t,z_t,mode_t,action,x_t1,y_t1,z_t1,mode_t1,reward\n");
        for (int i = 0; i < rows; i++) {
            double x = 4 * rng.nextDouble();
            double y = 4 * rng.nextDouble();
            double z = 2 * rng.nextDouble() - 1;
            int m = rng.nextInt(3);
            boolean east = rng.nextBoolean();
            double x1 = Math.min(4, Math.max(0, x + (east ? 0.3 : 0) + 0.05 * rng.nextGaussian()));
            double y1 = Math.min(4, Math.max(0, y + (east ? 0 : 0.3) + 0.05 * rng.nextGaussian()));
            double z1 = Math.min(1, Math.max(-1, z + 0.1 * rng.nextGaussian()));
            int m1 = rng.nextInt(10) == 0 ? rng.nextInt(3) : m;
            double reward = x > 2 && y > 2 && m == 2 ? 1 : 0;
            b.append(String.format(Locale.ROOT, "%s,%s,%s,%s,%s,%s,%s,%s,%s,%s%n", x, y, z, modes[m],
                    east ? "east" : "north", x1, y1, z1, modes[m1], reward));
        }
        Files.writeString(csv, b.toString());
    }
}
