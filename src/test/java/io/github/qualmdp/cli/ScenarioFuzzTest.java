package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.scenario.Scenarios;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.lifecycle.AfterContainer;
import net.jqwik.api.lifecycle.BeforeContainer;

/**
 * Malformed variants of the bundled scenario files, each made invalid on purpose (truncated, a
 * number or string replaced by a value of the wrong kind or out of range, a stray token after a
 * structural character, a duplicate or unknown key, a bad name, deep nesting, an endless number):
 * every one ends in exit 2 with one line that names the file, within 10 s, no stack trace, never
 * exit 1 or 0.
 */
class ScenarioFuzzTest {
    static Path dir;
    static List<String> bases;

    @BeforeContainer
    static void setUp() throws IOException {
        dir = Files.createTempDirectory("qualmdp-scenario-fuzz");
        bases = new ArrayList<>();
        for (String n : Scenarios.bundledNames()) {
            bases.add(Scenarios.text(n));
        }
    }

    @AfterContainer
    static void tearDown() throws IOException {
        try (var s = Files.list(dir)) {
            for (Path p : s.toList()) {
                Files.deleteIfExists(p);
            }
        }
        Files.deleteIfExists(dir);
    }

    /** One malformed file: the base scenario, the kind of damage and the seed that places it. */
    record Mutant(int base, int kind, long seed) {
        String text() {
            return mutate(bases.get(base), kind, new SplittableRandom(seed));
        }
    }

    static final int KINDS = 9;

    @Provide
    Arbitrary<Mutant> mutants() {
        return Combinators.combine(Arbitraries.integers().between(0, Scenarios.bundledNames().size() - 1),
                Arbitraries.integers().between(0, KINDS - 1), Arbitraries.longs()).as(Mutant::new);
    }

    @Property(tries = 1200)
    void everyMalformedScenarioIsOneLineExit2NamingTheFile(@ForAll("mutants") Mutant m) throws IOException {
        String text = m.text();
        Path f = dir.resolve("s-" + m.base() + "-" + m.kind() + "-" + Long.toHexString(m.seed()) + ".json");
        Files.writeString(f, text, StandardCharsets.UTF_8);
        Path out = dir.resolve("out.arff");
        CliHarness.Result r = assertTimeoutPreemptively(Duration.ofSeconds(10),
                () -> CliHarness.run("explore", f.toString(), "--out", out.toString(), "--transitions", "10"));
        String err = r.err().strip();
        assertEquals(Cli.BAD_INPUT, r.status(), () -> "kind " + m.kind() + ": " + err + "\n" + text);
        assertEquals(1, err.lines().count(), () -> "one line: " + err);
        assertTrue(err.startsWith("qualmdp: " + f), err);
        assertFalse(err.contains("Exception") || err.contains("\tat ") || err.contains("JsonReadFeature")
                || err.contains("Feature '") || err.contains("internal error"), err);
        assertTrue(err.length() < 1000, "bounded: " + err.length());
        assertFalse(Files.exists(out));
        Files.delete(f);
    }

    static final String[] NOT_A_NUMBER = {"NaN", "Infinity", "-Infinity", "null", "\"text\"", "true", "[]", "{}",
        "1e400", "-1e400", "0x10", "01", ".5", "+1", "1.2.3", "\"\"", "1e", "--1"};
    static final String[] NOT_A_STRING = {"42", "true", "null", "[]", "{}", "1.5", "'x'", "\"a\\u0000\"" + "x"};
    static final String[] STRAY = {",", "}", "]", ":", "#", "'", "@", "\u0000", "/", "\\"};
    static final Pattern NUMBER = Pattern.compile("(?<=[:\\[,]\\s{0,4})-?\\d+(?:\\.\\d+)?(?:[eE][+-]?\\d+)?");
    static final Pattern STRING_VALUE = Pattern.compile("(?<=:\\s{0,4})\"(?:[^\"\\\\]|\\\\.)*\"");
    static final Pattern TOP_KEY = Pattern.compile("\\n  \"([a-zA-Z]+)\"\\s*:");

    static String mutate(String s, int kind, SplittableRandom rnd) {
        switch (kind) {
            case 0: { // truncated before the closing brace
                int end = s.lastIndexOf('}');
                return s.substring(0, rnd.nextInt(end));
            }
            case 1: // a number replaced by something that is not a finite number of that field
                return replaceOne(s, NUMBER, NOT_A_NUMBER[rnd.nextInt(NOT_A_NUMBER.length)], rnd);
            case 2: { // a string value replaced by something that is not a string
                String v = NOT_A_STRING[rnd.nextInt(NOT_A_STRING.length)];
                return replaceOne(s, STRING_VALUE, v.startsWith("\"a") ? "\"a\u0001b\"" : v, rnd);
            }
            case 3: { // a stray character right after a structural one (outside strings)
                List<Integer> at = structural(s);
                int i = at.get(rnd.nextInt(at.size())) + 1;
                return s.substring(0, i) + STRAY[rnd.nextInt(STRAY.length)] + s.substring(i);
            }
            case 4: { // a top-level key given twice
                List<String> keys = new ArrayList<>();
                Matcher m = TOP_KEY.matcher(s);
                while (m.find()) {
                    keys.add(m.group(1));
                }
                String k = keys.get(rnd.nextInt(keys.size()));
                return s.replaceFirst("\\{", "{\"" + k + "\": " + (k.equals("name") || k.equals("description")
                        ? "\"x\"" : "1") + ",");
            }
            case 5: { // an unknown field in a random object
                List<Integer> braces = new ArrayList<>();
                for (int i : structural(s)) {
                    if (s.charAt(i) == '{') {
                        braces.add(i);
                    }
                }
                int i = braces.get(rnd.nextInt(braces.size())) + 1;
                return s.substring(0, i) + "\"zz" + Long.toString(rnd.nextLong() >>> 1, 36) + "\": 1," + s.substring(i);
            }
            case 6: { // a name that is not a plain file name
                String[] bad = {"../../esc", "a/b", "..", ".", "a\\u0000b", "a\\nb", "x\\\\y", "/etc", "\\u0007",
                    "a".repeat(300), ""};
                return s.replaceFirst("\"name\": \"[^\"]*\"",
                        Matcher.quoteReplacement("\"name\": \"" + bad[rnd.nextInt(bad.length)] + "\""));
            }
            case 7: { // values out of range: step against the area, noise against the step, counts, discount
                String[] edits = {"\"step\": 10", "\"step\": 1e308", "\"step\": -0.5", "\"step\": 0",
                    "\"sigma\": 1000000", "\"sigma\": 0.75", "\"slip\": 1.01", "\"slip\": -1e-9",
                    "\"discount\": 1", "\"discount\": 0", "\"transitions\": 0", "\"episodeLength\": -1",
                    "\"xMin\": -1e308, \"xMax\": 1e308, \"zz\": 0", "\"transitions\": 1.5", "\"seed\": 1e3"};
                String e = edits[rnd.nextInt(edits.length)];
                String key = e.substring(1, e.indexOf('"', 1));
                if (key.equals("xMin")) {
                    return s.replaceFirst("\"xMin\": [^,]*, \"xMax\": [^,]*,", e.replace(", \"zz\": 0", ","));
                }
                String replaced = s.replaceFirst("\"" + key + "\": [^,}\\n]*", e);
                return replaced.equals(s) ? s.replaceFirst("\\{", "{" + e + ",") : replaced;
            }
            default: { // nesting or a number beyond the parser's limits
                if (rnd.nextBoolean()) {
                    return s.replaceFirst("\"regions\": ", "\"regions\": " + "[".repeat(5000));
                }
                return s.replaceFirst("\"step\": [^,]*", "\"step\": 1" + "0".repeat(5000 + rnd.nextInt(5000)));
            }
        }
    }

    static String replaceOne(String s, Pattern p, String with, SplittableRandom rnd) {
        List<int[]> hits = new ArrayList<>();
        boolean[] inString = inString(s);
        Matcher m = p.matcher(s);
        while (m.find()) {
            if (!inString[m.start()]) {
                hits.add(new int[] {m.start(), m.end()});
            }
        }
        int[] h = hits.get(rnd.nextInt(hits.size()));
        return s.substring(0, h[0]) + with + s.substring(h[1]);
    }

    /** For every index, whether it lies inside a string literal (its opening quote counts as outside). */
    static boolean[] inString(String s) {
        boolean[] out = new boolean[s.length()];
        boolean in = false;
        for (int i = 0; i < s.length(); i++) {
            out[i] = in;
            char c = s.charAt(i);
            if (in && c == '\\' && i + 1 < s.length()) {
                out[++i] = true;
            } else if (c == '"') {
                in = !in;
            }
        }
        return out;
    }

    /** Indices of { [ : , outside string literals. */
    static List<Integer> structural(String s) {
        List<Integer> out = new ArrayList<>();
        boolean in = false;
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            if (in) {
                if (c == '\\') {
                    i++;
                } else if (c == '"') {
                    in = false;
                }
            } else if (c == '"') {
                in = true;
            } else if (c == '{' || c == '[' || c == ':' || c == ',') {
                out.add(i);
            }
        }
        return out;
    }

    static {
        // fail loudly if a base file is not as the mutations expect
        try {
            for (String n : Scenarios.bundledNames()) {
                Scenarios.load(n);
            }
        } catch (RuntimeException e) {
            throw new UncheckedIOException(new IOException("a bundled scenario does not load", e));
        }
    }
}
