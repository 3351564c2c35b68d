package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;

import io.github.qualmdp.data.TransitionIO;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.Tuple;
import net.jqwik.api.lifecycle.AfterContainer;
import net.jqwik.api.lifecycle.BeforeContainer;

/**
 * Fuzzing {@code --discretize} through {@code learn}: on a log whose numeric variables are all
 * reward variables and whose other variables are nominal, no discretizer is valid, so every
 * generated one (malformed text, unknown, nominal or reward variables, bin counts out of range,
 * cut points that do not increase or are not decimals) must end in exit 2 with one line naming
 * the option, before any file is written.
 */
class DiscretizeFuzzTest {
    static Path dir;
    static Path log;
    static Path out;

    @BeforeContainer
    static void writeOneSmallLog() {
        dir = Fuzz.tempDir("discretize-fuzz");
        log = dir.resolve("log.arff");
        TransitionIO.writeArff(Explorer.explore(new World(Scenarios.load("one-goal")), 200, 40, 1, x -> { }), "log",
                log, false);
        out = dir.resolve("out");
        CliHarness.Result r = CliHarness.run("learn", "--data", log.toString(), "--out", out.toString(), "--no-grid");
        assertEquals(0, r.status(), "the log itself learns: " + r.err());
        Fuzz.delete(out);
    }

    @AfterContainer
    static void removeFiles() {
        Fuzz.delete(dir);
    }

    @Provide
    Arbitrary<String> spec() {
        Arbitrary<String> var = Arbitraries.frequencyOf(Tuple.of(4, Arbitraries.of("x", "y", "boundX", "boundY")),
                Tuple.of(2, Arbitraries.of("x_t", "Q", "reward", "action", "z", "", " ", "x y")),
                Tuple.of(1, Arbitraries.strings().withChars("xyzbQ_ =#").ofMaxLength(6)));
        Arbitrary<String> bins = Arbitraries.oneOf(
                Arbitraries.longs().between(-5, 5_000_000_000L).map(n -> "#" + n),
                Arbitraries.of("#", "#-1", "#0", "#1e3", "#+4", "#4.0", "#0x10", "# 4", "#4#", "##4", "#99999999999999999999"));
        Arbitrary<String> increasing = Arbitraries.doubles().between(-100, 100).list().ofMinSize(1).ofMaxSize(5)
                .map(l -> String.join(",", l.stream().sorted().distinct().map(String::valueOf).toList()));
        Arbitrary<String> cuts = Arbitraries.oneOf(increasing,
                Arbitraries.doubles().between(-100, 100).list().ofMinSize(2).ofMaxSize(5)
                        .map(l -> String.join(",", l.stream().map(String::valueOf).toList())),
                Arbitraries.of("", ",", "1,,2", "2,1", "1,1", "NaN", "Infinity", "1e400", "0x1p2", "10d", "1;2", "1 2",
                        "a", "-", "1,2,", ",1"));
        Arbitrary<String> eq = Arbitraries.frequency(Tuple.of(8, "="), Tuple.of(1, "=="), Tuple.of(1, ""));
        Arbitrary<String> structured = Combinators.combine(var, Arbitraries.oneOf(bins, cuts), eq)
                .as((v, rhs, e) -> v + e + rhs);
        Arbitrary<String> junk = Arbitraries.strings().withChars("xyzbQ=#,.0123456789eE+- _;").ofMaxLength(24);
        Arbitrary<String> many = Arbitraries.integers().between(1, 5000).map(n -> n % 2 == 0 ? "x=" + "1,".repeat(n) + "0"
                : "y=" + String.join(",", java.util.stream.IntStream.range(0, n).mapToObj(Integer::toString).toList()));
        return Arbitraries.frequencyOf(Tuple.of(12, structured), Tuple.of(2, junk), Tuple.of(1, many));
    }

    @Property(tries = 1000, seed = "1320")
    void noDiscretizerOfThisLogIsAcceptedAndNothingIsWritten(@ForAll("spec") String first,
                                                              @ForAll("spec") String second, @ForAll boolean two) {
        List<String> args = new ArrayList<>(List.of("learn", "--data", log.toString(), "--out", out.toString(),
                "--discretize=" + first));
        if (two) {
            args.add("--discretize=" + second);
        }
        Fuzz.assertRefused(Fuzz.run(args.toArray(String[]::new)), "--discretize", args.subList(5, args.size())
                .toString());
        assertFalse(Files.exists(out), "learn wrote " + out + " for " + args);
    }
}
