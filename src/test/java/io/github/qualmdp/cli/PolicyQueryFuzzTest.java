package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.files.Decimals;
import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.learn.ModelJson;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.lifecycle.AfterContainer;
import net.jqwik.api.lifecycle.BeforeContainer;

/**
 * Fuzzing {@code act}'s two state parsers, the states CSV and {@code --state}: valid inputs with
 * one fault (a value that is not a strict decimal, outside the domain, infinite or not a known
 * nominal value; a state column named twice, missing, or an {@code action} column; a row with a
 * field too few or too many; bytes that are not UTF-8; an unterminated quote; a variable missing,
 * repeated or unknown) each end in exit 2 with one line naming the file or {@code --state}.
 */
class PolicyQueryFuzzTest {
    static final List<String> VARS = List.of("x", "y", "boundX", "boundY");
    static final List<String> BOUNDS = List.of("low", "none", "high");

    static Path dir;
    static Path model;
    static Path csv;
    /** The model's domain of x and y (the data's range): valid states lie inside it. */
    static double[] lo;
    static double[] hi;

    @BeforeContainer
    static void writeOneSmallModel() {
        dir = Fuzz.tempDir("act-fuzz");
        Scenario s = Scenarios.load("one-goal");
        model = dir.resolve("model.json");
        ModelJson.write(Learner.qualitative(Explorer.explore(new World(s), 400, 40, 1, x -> { }),
                LearnOptions.defaults(s.discount())), Map.of(), model, false);
        csv = dir.resolve("fuzzed-states.csv");
        io.github.qualmdp.qtree.QTree qt = ModelJson.readPolicy(model).abstraction().qtree();
        assertEquals(List.of("x", "y"), qt.variables());
        lo = qt.domain().lo();
        hi = qt.domain().hi();
        assertTrue(lo[0] >= 0 && lo[1] >= 0 && hi[0] <= 10 && hi[1] <= 10, qt.domain().toString());
    }

    @AfterContainer
    static void removeFiles() {
        Fuzz.delete(dir);
    }

    /** A valid states table: header names (state variables, some with _t, and extra columns) and rows. */
    record Table(List<String> header, List<List<String>> rows) {
        int columnOf(String var) {
            for (int c = 0; c < header.size(); c++) {
                if (header.get(c).equals(var) || header.get(c).equals(var + "_t")) {
                    return c;
                }
            }
            return -1;
        }

        String text() {
            StringBuilder b = new StringBuilder(String.join(",", header)).append('\n');
            rows.forEach(r -> b.append(String.join(",", r)).append('\n'));
            return b.toString();
        }
    }

    @Provide
    Arbitrary<Table> table() {
        Arbitrary<List<String>> header = Combinators.combine(Arbitraries.of(VARS).list().uniqueElements().ofSize(4),
                Arbitraries.of(true, false).list().ofSize(4), Arbitraries.of("note", "t", "id").list().uniqueElements()
                        .ofMaxSize(2), Arbitraries.integers().between(0, 6)).as((vars, suffix, extra, at) -> {
                            List<String> h = new ArrayList<>();
                            for (int i = 0; i < 4; i++) {
                                h.add(vars.get(i) + (suffix.get(i) ? "_t" : ""));
                            }
                            for (String e : extra) {
                                h.add(Math.min(at, h.size()), e);
                            }
                            return h;
                        });
        Arbitrary<Double> unit = Arbitraries.doubles().between(0, 1).ofScale(6);
        Arbitrary<List<String>> values = Combinators.combine(unit.map(u -> Math.min(hi[0], lo[0] + u * (hi[0] - lo[0]))),
                unit.map(u -> Math.min(hi[1], lo[1] + u * (hi[1] - lo[1]))), Arbitraries.of(BOUNDS), Arbitraries.of(BOUNDS),
                Arbitraries.strings().alpha().numeric().ofMaxLength(6)).as((x, y, bx, by, note) ->
                        List.of(Double.toString(x), Double.toString(y), bx, by, note));
        return header.flatMap(h -> values.list().ofMinSize(1).ofMaxSize(6).map(rs -> {
            List<List<String>> rows = new ArrayList<>();
            for (List<String> v : rs) {
                List<String> row = new ArrayList<>();
                for (String name : h) {
                    String base = name.endsWith("_t") ? name.substring(0, name.length() - 2) : name;
                    int i = VARS.indexOf(base);
                    row.add(i >= 0 ? v.get(i) : v.get(4));
                }
                rows.add(row);
            }
            return new Table(h, rows);
        }));
    }

    /** Text that is not a strict decimal, or a number outside [0, 10] (which holds the domain), or not finite. */
    @Provide
    Arbitrary<String> badNumber() {
        return Arbitraries.oneOf(
                Arbitraries.of("0x1p2", "10d", "1f", "NaN", "Infinity", "-Infinity", "+Infinity", "1e400", "-1e400", "",
                        "1e", ".", "--1", "1.2.3", "\u0661", "\u221e", "1_000", "1 2", "0x10", "10.0.0"),
                Arbitraries.strings().withChars("0123456789.eE+-xX#_ abc;").ofMinLength(1).ofMaxLength(12)
                        .filter(s -> Double.isNaN(Decimals.parse(s.trim()))),
                Arbitraries.doubles().between(-1e9, -1e-9).ofScale(10).map(Object::toString),
                Arbitraries.doubles().between(10.000000001, 1e9).ofScale(10).map(Object::toString));
    }

    @Provide
    Arbitrary<String> badNominal() {
        return Arbitraries.strings().withChars("lownhigLOWNe _1").ofMaxLength(8)
                .filter(s -> !BOUNDS.contains(s.trim()));
    }

    enum Fault { BAD_NUMBER, BAD_NOMINAL, COLUMN_TWICE, COLUMN_MISSING, ACTION_COLUMN, FIELD_TOO_FEW, FIELD_TOO_MANY,
        NOT_UTF8, UNTERMINATED_QUOTE, EMPTY }

    static final List<byte[]> NOT_UTF8 = List.of(new byte[] {(byte) 0xff}, new byte[] {(byte) 0xc0, (byte) 0xaf},
            new byte[] {(byte) 0xed, (byte) 0xa0, (byte) 0x80}, new byte[] {(byte) 0x80},
            new byte[] {(byte) 0xc3, ','}, new byte[] {(byte) 0xf8, (byte) 0x88, (byte) 0x80, (byte) 0x80});

    @Property(tries = 1000, seed = "1310")
    void aStatesFileWithOneFaultIsRefused(@ForAll("table") Table t, @ForAll Fault fault, @ForAll int salt,
                                         @ForAll("badNumber") String number, @ForAll("badNominal") String nominal) {
        List<String> h = new ArrayList<>(t.header());
        List<List<String>> rows = new ArrayList<>();
        t.rows().forEach(r -> rows.add(new ArrayList<>(r)));
        int row = Math.floorMod(salt, rows.size());
        String var = VARS.get(Math.floorMod(salt >> 8, 4));
        byte[] bytes;
        switch (fault) {
            case BAD_NUMBER -> rows.get(row).set(t.columnOf(VARS.get(Math.floorMod(salt >> 8, 2))), number);
            case BAD_NOMINAL -> rows.get(row).set(t.columnOf(VARS.get(2 + Math.floorMod(salt >> 8, 2))), nominal);
            case COLUMN_TWICE -> {
                int at = Math.floorMod(salt >> 12, h.size() + 1);
                h.add(at, var + ((salt & 1) == 0 ? "" : "_t"));
                rows.forEach(r -> r.add(at, "1"));
            }
            case COLUMN_MISSING -> {
                int c = t.columnOf(var);
                h.remove(c);
                rows.forEach(r -> r.remove(c));
            }
            case ACTION_COLUMN -> {
                h.add("action");
                rows.forEach(r -> r.add("right"));
            }
            case FIELD_TOO_FEW -> rows.get(row).remove(rows.get(row).size() - 1);
            case FIELD_TOO_MANY -> rows.get(row).add("extra");
            case UNTERMINATED_QUOTE -> rows.get(row).set(0, "\"" + rows.get(row).get(0));
            default -> { }
        }
        Table m = new Table(h, rows);
        if (fault == Fault.NOT_UTF8) {
            ByteArrayOutputStream b = new ByteArrayOutputStream();
            String text = m.text();
            int line = 1 + row;
            int at = 0;
            for (int i = 0; i < line; i++) {
                at = text.indexOf('\n', at) + 1;
            }
            at += Math.floorMod(salt >> 4, text.indexOf('\n', at) - at + 1);
            b.writeBytes(text.substring(0, at).getBytes(StandardCharsets.UTF_8));
            b.writeBytes(NOT_UTF8.get(Math.floorMod(salt >> 16, NOT_UTF8.size())));
            b.writeBytes(text.substring(at).getBytes(StandardCharsets.UTF_8));
            bytes = b.toByteArray();
        } else {
            bytes = fault == Fault.EMPTY ? new byte[0] : m.text().getBytes(StandardCharsets.UTF_8);
        }
        write(bytes);
        Fuzz.assertRefused(Fuzz.run("act", "--model", model.toString(), "--states", csv.toString()), csv + ":",
                fault + "\n" + new String(bytes, StandardCharsets.UTF_8));
    }

    @Property(tries = 100, seed = "1311")
    void aValidStatesFileIsAnsweredRowByRow(@ForAll("table") Table t) {
        write(t.text().getBytes(StandardCharsets.UTF_8));
        CliHarness.Result r = Fuzz.run("act", "--model", model.toString(), "--states", csv.toString());
        assertEquals(0, r.status(), r.err());
        List<String> lines = r.out().lines().toList();
        assertEquals(t.rows().size() + 1, lines.size());
        assertEquals(String.join(",", t.header()) + ",action", lines.get(0));
        for (int i = 0; i < t.rows().size(); i++) {
            String line = lines.get(i + 1);
            assertEquals(String.join(",", t.rows().get(i)), line.substring(0, line.lastIndexOf(',')));
            assertEquals(true, Set.of("right", "left", "up", "down").contains(line.substring(line.lastIndexOf(',') + 1)));
        }
    }

    static void write(byte[] bytes) {
        try {
            Files.write(csv, bytes);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    enum StateFault { DROP, TWICE, UNKNOWN, BAD_NUMBER, BAD_NOMINAL, NO_EQUALS, EMPTY_PART, EMPTY }

    @Property(tries = 1000, seed = "1312")
    void aStateWithOneFaultIsRefused(@ForAll("table") Table t, @ForAll StateFault fault, @ForAll int salt,
                                     @ForAll("badNumber") String number, @ForAll("badNominal") String nominal,
                                     @ForAll("unknownName") String unknown) {
        List<String> parts = new ArrayList<>();
        for (String v : VARS) {
            parts.add(v + ((salt & 1) == 0 ? "" : "_t") + "=" + t.rows().get(0).get(t.columnOf(v)));
        }
        int i = Math.floorMod(salt >> 4, 4);
        switch (fault) {
            case DROP -> parts.remove(i);
            case TWICE -> parts.add(Math.floorMod(salt >> 8, 5), VARS.get(i) + ((salt & 2) == 0 ? "" : "_t") + "=1");
            case UNKNOWN -> parts.add(Math.floorMod(salt >> 8, 5), unknown + "=1");
            case BAD_NUMBER -> parts.set(i % 2, VARS.get(i % 2) + "=" + number.replace(",", ";"));
            case BAD_NOMINAL -> parts.set(2 + i % 2, VARS.get(2 + i % 2) + "=" + nominal);
            case NO_EQUALS -> parts.set(i, parts.get(i).replace("=", (salt & 2) == 0 ? "" : ":"));
            case EMPTY_PART -> parts.add(Math.floorMod(salt >> 8, 5), "");
            default -> parts.clear();
        }
        String state = String.join(",", parts);
        Fuzz.assertRefused(Fuzz.run("act", "--model", model.toString(), "--state=" + state), "--state: ",
                fault + ": " + state);
    }

    @Provide
    Arbitrary<String> unknownName() {
        return Arbitraries.strings().withChars("xyzbXYQ_t ").ofMinLength(1).ofMaxLength(8).filter(s -> {
            String k = s.trim();
            String base = k.endsWith("_t") ? k.substring(0, k.length() - 2) : k;
            return !VARS.contains(base) && !VARS.contains(k);
        });
    }
}
