package io.github.qualmdp.data;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;
import java.util.SplittableRandom;
import java.util.stream.Stream;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.lifecycle.AfterContainer;
import net.jqwik.api.lifecycle.BeforeContainer;

/**
 * Fuzzing of the ARFF and CSV log readers (issue 13): malformed variants of a valid log —
 * truncation, byte flips, inserted bytes (NUL, 0xFF, quotes, delimiters, line breaks), huge tokens,
 * wrong delimiters, duplicated columns, a byte-order mark, bad numbers, missing values — each read
 * within 10 s ends either in a data set or in an {@link InvalidInputException} of one line naming
 * the file, never in another exception. The variants that are certainly invalid must end in the
 * exception. Over a thousand inputs per reader per run, from fixed seeds.
 */
public class LogReaderFuzzTest {
    private static Path dir;
    private static byte[] arff;
    private static byte[] csv;

    @BeforeContainer
    static void logs() throws IOException {
        dir = Files.createTempDirectory("qualmdp-fuzz");
        TransitionDataset d = Explorer.explore(new World(Scenarios.load("mixed")), 25, 40, 9, null);
        ByteArrayOutputStream a = new ByteArrayOutputStream();
        ArffWriter.write(a, "mixed", TransitionIO.columns(d));
        arff = a.toByteArray();
        ByteArrayOutputStream c = new ByteArrayOutputStream();
        CsvWriter.write(c, TransitionIO.columns(d));
        csv = c.toByteArray();
    }

    @AfterContainer
    static void clean() throws IOException {
        try (Stream<Path> s = Files.walk(dir)) {
            for (Path p : s.sorted(Comparator.reverseOrder()).toList()) {
                Files.delete(p);
            }
        }
    }

    private static final String[] BAD_NUMBERS = {"0x1p2", "10d", "1f", "Infinity", "-Infinity", "NaN", "1e400", "?", "",
        "1,5", "1..2", "--3", "1e", "0x10", "\u0000", "\uFEFF1", "1 2"};
    private static final byte[][] INSERTS = {{0}, {(byte) 0xFF}, {(byte) 0xC3}, {(byte) 0xEF, (byte) 0xBB, (byte) 0xBF},
        {'"'}, {'\''}, {','}, {';'}, {'\t'}, {'\n'}, {'\r'}, {'%'}, {'{'}, {'}'}, {'?'}, {'\\'}, {' '}, {'@'}, {'e'}};

    /** One malformed variant of {@code base}: 1 to 3 random edits. */
    public static byte[] mutate(byte[] base, long seed, boolean isCsv) {
        SplittableRandom r = new SplittableRandom(seed);
        byte[] b = base;
        int edits = 1 + r.nextInt(3);
        for (int e = 0; e < edits; e++) {
            int n = b.length;
            int at = n == 0 ? 0 : r.nextInt(n);
            switch (r.nextInt(12)) {
                case 0 -> b = Arrays.copyOf(b, at); // truncation
                case 1 -> {
                    if (n > 0) {
                        b = b.clone();
                        b[at] = (byte) r.nextInt(256); // a byte flip
                    }
                }
                case 2 -> b = insert(b, at, INSERTS[r.nextInt(INSERTS.length)]);
                case 3 -> b = delete(b, at, Math.min(n - at, 1 + r.nextInt(40)));
                case 4 -> {
                    // a huge token: beyond the token limit, or a large legal one
                    int len = r.nextInt(4) == 0 ? (5 << 20) : r.nextBoolean() ? 70_000 : 3_000;
                    byte[] t = new byte[len];
                    Arrays.fill(t, (byte) (r.nextBoolean() ? '7' : 'x'));
                    b = insert(b, at, t);
                }
                case 5 -> b = replaceNumber(b, r, BAD_NUMBERS[r.nextInt(BAD_NUMBERS.length)]);
                case 6 -> b = duplicateColumn(b, r, isCsv);
                case 7 -> {
                    byte from = isCsv ? (byte) ',' : (byte) ' ';
                    byte to = new byte[] {';', '\t', '|', ' '}[r.nextInt(4)];
                    b = b.clone();
                    for (int i = 0; i < b.length; i++) {
                        if (b[i] == from && (isCsv || r.nextInt(3) == 0)) {
                            b[i] = to; // a wrong delimiter
                        }
                    }
                }
                case 8 -> b = insert(b, 0, new byte[] {(byte) 0xEF, (byte) 0xBB, (byte) 0xBF});
                case 9 -> b = insert(b, at, new byte[] {0, 0, 0});
                case 10 -> b = swapLines(b, r);
                default -> b = insert(b, at, ("\n" + (isCsv ? "1,2,3" : "@attribute z numeric")).getBytes(StandardCharsets.UTF_8));
            }
        }
        return b;
    }

    private static byte[] insert(byte[] b, int at, byte[] what) {
        byte[] out = new byte[b.length + what.length];
        System.arraycopy(b, 0, out, 0, at);
        System.arraycopy(what, 0, out, at, what.length);
        System.arraycopy(b, at, out, at + what.length, b.length - at);
        return out;
    }

    private static byte[] delete(byte[] b, int at, int len) {
        byte[] out = new byte[b.length - len];
        System.arraycopy(b, 0, out, 0, at);
        System.arraycopy(b, at + len, out, at, b.length - at - len);
        return out;
    }

    private static List<String> lines(byte[] b) {
        return new ArrayList<>(Arrays.asList(new String(b, StandardCharsets.ISO_8859_1).split("\n", -1)));
    }

    private static byte[] join(List<String> lines) {
        return String.join("\n", lines).getBytes(StandardCharsets.ISO_8859_1);
    }

    /** The number of a random data row and field replaced by {@code bad}. */
    private static byte[] replaceNumber(byte[] b, SplittableRandom r, String bad) {
        List<String> ls = lines(b);
        int first = 0;
        while (first < ls.size() && (ls.get(first).startsWith("@") || ls.get(first).isEmpty()
                || ls.get(first).startsWith("x_t"))) {
            first++;
        }
        if (first >= ls.size() - 1) {
            return b;
        }
        int row = first + r.nextInt(ls.size() - 1 - first);
        String[] f = ls.get(row).split(",", -1);
        int[] numeric = {0, 1, 5, 6, 9};
        int c = numeric[r.nextInt(numeric.length)];
        if (c < f.length) {
            f[c] = new String(bad.getBytes(StandardCharsets.UTF_8), StandardCharsets.ISO_8859_1);
            ls.set(row, String.join(",", f));
        }
        return join(ls);
    }

    private static byte[] duplicateColumn(byte[] b, SplittableRandom r, boolean isCsv) {
        List<String> ls = lines(b);
        if (isCsv) {
            String[] h = ls.get(0).split(",", -1);
            if (h.length > 1) {
                h[r.nextInt(h.length)] = h[r.nextInt(h.length)];
                ls.set(0, String.join(",", h));
            }
        } else {
            List<Integer> atts = new ArrayList<>();
            for (int i = 0; i < ls.size(); i++) {
                if (ls.get(i).startsWith("@attribute")) {
                    atts.add(i);
                }
            }
            if (!atts.isEmpty()) {
                int i = atts.get(r.nextInt(atts.size()));
                ls.add(i, ls.get(i));
            }
        }
        return join(ls);
    }

    private static byte[] swapLines(byte[] b, SplittableRandom r) {
        List<String> ls = lines(b);
        if (ls.size() > 2) {
            java.util.Collections.swap(ls, r.nextInt(ls.size()), r.nextInt(ls.size()));
        }
        return join(ls);
    }

    /** Reads {@code bytes} as a log: a data set or an InvalidInputException of one line naming the file. */
    private static TransitionDataset readOrRefuse(byte[] bytes, String name, boolean mustFail) throws IOException {
        Path f = dir.resolve(name);
        Files.write(f, bytes);
        return assertTimeoutPreemptively(Duration.ofSeconds(10), () -> {
            try {
                TransitionDataset d = TransitionIO.read(f);
                if (mustFail) {
                    fail("read a certainly invalid log: " + new String(bytes, 0, Math.min(bytes.length, 300),
                            StandardCharsets.ISO_8859_1));
                }
                for (int v = 0; v < d.schema().size(); v++) {
                    assertEquals(d.size(), d.columnT(v).length);
                    for (double x : d.columnT(v)) {
                        assertTrue(Double.isFinite(x));
                    }
                }
                return d;
            } catch (InvalidInputException e) {
                String m = e.getMessage();
                assertTrue(m.startsWith(f.toString()), m);
                assertTrue(m.indexOf('\n') < 0 && m.indexOf('\r') < 0, m);
                assertTrue(m.length() < 600, () -> m.substring(0, 300));
                return null;
            }
        });
    }

    @Property(tries = 1200, seed = "13")
    void arffVariantsAreReadOrRefusedInOneLine(@ForAll("seeds") long seed) throws IOException {
        readOrRefuse(mutate(arff, seed, false), "fuzz.arff", false);
    }

    @Property(tries = 1200, seed = "14")
    void csvVariantsAreReadOrRefusedInOneLine(@ForAll("seeds") long seed) throws IOException {
        readOrRefuse(mutate(csv, seed, true), "fuzz.csv", false);
    }

    @Provide
    Arbitrary<Long> seeds() {
        return Arbitraries.longs();
    }

    /** Edits that leave no valid log. */
    static byte[] certainlyBad(byte[] base, long seed, boolean isCsv) {
        SplittableRandom r = new SplittableRandom(seed);
        String text = new String(base, StandardCharsets.ISO_8859_1);
        int dataAt = isCsv ? text.indexOf('\n') + 1 : text.indexOf("@data\n") + 6;
        return switch (r.nextInt(6)) {
            case 0 -> Arrays.copyOf(base, r.nextInt(Math.max(1, dataAt - 1))); // cut inside the header
            case 1 -> replaceNumber(base, r, BAD_NUMBERS[r.nextInt(BAD_NUMBERS.length)]);
            case 2 -> insertDuplicate(base, isCsv);
            case 3 -> {
                byte[] t = new byte[70_000 + r.nextInt(5 << 20)];
                Arrays.fill(t, (byte) '5');
                yield insert(base, dataAt + r.nextInt(base.length - dataAt), t);
            }
            case 4 -> insert(base, dataAt, ("1,2,3\n").getBytes(StandardCharsets.US_ASCII)); // a short row
            default -> insert(base, dataAt, new byte[] {(byte) 0xFF, '\n'}); // a lone non-UTF-8 byte
        };
    }

    private static byte[] insertDuplicate(byte[] b, boolean isCsv) {
        List<String> ls = lines(b);
        if (isCsv) {
            ls.set(0, ls.get(0) + ",x_t");
            for (int i = 1; i < ls.size(); i++) {
                if (!ls.get(i).isEmpty()) {
                    ls.set(i, ls.get(i) + ",1");
                }
            }
        } else {
            int i = ls.indexOf("@attribute x_t numeric");
            ls.add(i, ls.get(i));
        }
        return join(ls);
    }

    @Property(tries = 300, seed = "15")
    void certainlyBadLogsAreRefused(@ForAll("seeds") long seed) throws IOException {
        boolean isCsv = (seed & 1) == 0;
        byte[] bad = certainlyBad(isCsv ? csv : arff, seed, isCsv);
        readOrRefuse(bad, isCsv ? "bad.csv" : "bad.arff", true);
    }

    @Property(tries = 1, seed = "16")
    void theBaseLogsAreValid(@ForAll("seeds") long ignored) throws IOException {
        assertEquals(25, readOrRefuse(arff, "ok.arff", false).size());
        assertEquals(25, readOrRefuse(csv, "ok.csv", false).size());
        assertThrows(InvalidInputException.class, () -> TransitionIO.read(dir.resolve("none.csv")));
    }
}
