package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;

import io.github.qualmdp.data.TransitionIO;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.GenerationMode;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.lifecycle.AfterContainer;
import net.jqwik.api.lifecycle.BeforeContainer;

import picocli.CommandLine;

/**
 * Issue 36: every numeric option of {@code explore}, {@code abstract}, {@code learn}, {@code run} and
 * {@code evaluate}, found in the command line's own model (so that an option added later is tried
 * too), at 0, −1, a huge value (the type's largest, 1e308 for a double) and NaN, on inputs small
 * enough that a valid value answers in a second or two: every answer is exit 0 or exit 2 naming the
 * option, within {@value Fuzz#SECONDS} s, never exit 1, a trace, or {@code NaN} printed as a result.
 * The suite runs a fixed sample of the 200-odd cases; {@code QUALMDP_FUZZ_ALL=1} runs every one.
 */
class NumericOptionFuzzTest {
    static Path dir;
    static Path log;
    static Path model;

    /** The fast settings each command runs with; the option under test replaces its own. */
    static final Map<String, Map<String, String>> BASE = new LinkedHashMap<>();

    static {
        BASE.put("explore", map("--transitions", "100"));
        BASE.put("abstract", map());
        BASE.put("learn", map("--no-exports", null, "--quiet", null, "--grid-cell", "2"));
        BASE.put("run", map("--transitions", "300", "--eval-episodes", "5", "--repeat", "1", "--oracle-cell", "0.5",
                "--oracle-samples", "1", "--quiet", null, "--no-exports", null, "--grid-cell", "2"));
        BASE.put("evaluate", map("--eval-episodes", "5", "--oracle-cell", "0.5", "--oracle-samples", "1", "--quiet",
                null));
    }

    static Map<String, String> map(String... kv) {
        Map<String, String> m = new LinkedHashMap<>();
        for (int i = 0; i < kv.length; i += 2) {
            m.put(kv[i], kv[i + 1]);
        }
        return m;
    }

    @BeforeContainer
    static void inputs() throws IOException {
        dir = Fuzz.tempDir("qualmdp-options-fuzz");
        log = dir.resolve("log.csv");
        TransitionIO.writeCsv(Explorer.explore(new World(Scenarios.load("one-goal")), 400, 40, 3, null), log, false);
        // the model evaluated: from a log that shows every value of the bound sensors
        Path big = dir.resolve("big.csv");
        TransitionIO.writeCsv(Explorer.explore(new World(Scenarios.load("one-goal")), 2000, 40, 3, null), big, false);
        CliHarness.Result r = Fuzz.run("learn", "--data", big.toString(), "--out", dir.resolve("m").toString(),
                "--quiet", "--no-grid", "--no-exports");
        assertEquals(0, r.status(), r.err());
        model = dir.resolve("m").resolve("model.json");
    }

    @AfterContainer
    static void clean() {
        Fuzz.delete(dir);
    }

    /** One command, one of its numeric options, one value. */
    record Case(String command, String option, String value) {
        @Override
        public String toString() {
            return command + " " + option + " " + value;
        }
    }

    @Provide
    Arbitrary<Case> cases() {
        List<Case> all = new ArrayList<>();
        CommandLine cl = Cli.commandLine();
        for (String c : BASE.keySet()) {
            for (CommandLine.Model.OptionSpec o : cl.getSubcommands().get(c).getCommandSpec().options()) {
                Class<?> t = o.type();
                boolean integral = t == int.class || t == Integer.class || t == long.class || t == Long.class;
                boolean real = t == double.class || t == Double.class;
                if (!integral && !real) {
                    continue;
                }
                String huge = t == long.class || t == Long.class ? Long.toString(Long.MAX_VALUE)
                        : integral ? Integer.toString(Integer.MAX_VALUE) : "1e308";
                for (String v : List.of("0", "-1", huge, "NaN")) {
                    all.add(new Case(c, o.longestName(), v));
                }
            }
        }
        return Arbitraries.of(all);
    }

    /**
     * A fixed sample of the cases, within the suite's time (a valid value runs the whole command,
     * figures included, in about a second).
     */
    @Property(tries = 50, seed = "36")
    void aSampleOfNumericOptionsAtAnExtremeIsAnsweredOrRefusedInOneLine(@ForAll("cases") Case c) {
        check(c, Fuzz.run(args(c)));
    }

    /** Every case, once, when {@code QUALMDP_FUZZ_ALL} is set (about a minute on two cores). */
    @Property(generation = GenerationMode.EXHAUSTIVE)
    void everyNumericOptionAtAnExtremeIsAnsweredOrRefusedInOneLine(@ForAll("cases") Case c) {
        if (System.getenv("QUALMDP_FUZZ_ALL") != null) {
            check(c, Fuzz.run(args(c)));
        }
    }

    /** The command line of a case: the command's inputs, its fast settings, and the option under test. */
    static String[] args(Case c) {
        List<String> args = new ArrayList<>(List.of(c.command()));
        switch (c.command()) {
            case "explore" -> args.addAll(List.of("one-goal", "--out", dir.resolve("e.arff").toString(), "--force"));
            case "abstract", "learn" -> args.addAll(List.of("--data", log.toString(), "--out",
                    dir.resolve(c.command()).toString(), "--force"));
            case "run" -> args.addAll(List.of("one-goal", "--out", dir.resolve("run").toString(), "--force"));
            default -> args.addAll(List.of("one-goal", "--model", model.toString()));
        }
        Map<String, String> base = new LinkedHashMap<>(BASE.get(c.command()));
        base.remove(c.option());
        base.forEach((k, v) -> {
            args.add(k);
            if (v != null) {
                args.add(v);
            }
        });
        args.add(c.option() + "=" + c.value());
        return args.toArray(String[]::new);
    }

    /**
     * Exit 0; or exit 2 naming the option (or the value, or the limit it broke) on one line, or on
     * picocli's two for a value of the wrong type (the message, then "Try 'qualmdp … --help'.").
     */
    static void check(Case c, CliHarness.Result r) {
        if (r.status() != 0) {
            String err = r.err();
            List<String> lines = err.lines().toList();
            boolean usage = lines.size() == 2 && lines.get(1).startsWith("Try '");
            if (!usage) {
                Fuzz.assertRefused(r, "", c.toString());
            }
            assertEquals(Cli.BAD_INPUT, r.status(), () -> c + ": exit " + r.status() + ": " + err);
            assertFalse(err.contains("Exception") || err.contains("internal error") || err.contains("\tat "),
                    () -> c + ": a trace: " + err);
            boolean names = err.contains(c.option()) || err.contains(c.option().replaceFirst("^--", ""))
                    || err.contains(c.value()) || err.contains("discount") || err.contains("limit");
            assertEquals(true, names, () -> c + ": does not name the option: " + err);
        }
        assertFalse(r.out().contains("NaN") || r.out().contains("Infinity"), () -> c + " printed: " + r.out());
    }
}
