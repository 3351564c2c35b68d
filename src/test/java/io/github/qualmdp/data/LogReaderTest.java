package io.github.qualmdp.data;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import weka.core.Instances;
import weka.core.converters.ArffLoader;

/** The log readers on good logs in every accepted spelling, and on the bad inputs of issue 13. */
class LogReaderTest {
    @TempDir
    Path dir;

    private static final String HEADER = "@relation r\n@attribute x_t numeric\n@attribute b_t {lo,hi}\n"
            + "@attribute action {go,stop}\n@attribute x_t1 numeric\n@attribute b_t1 {lo,hi}\n@attribute reward numeric\n"
            + "@data\n";

    private Path file(String name, String content) throws IOException {
        return file(name, content.getBytes(StandardCharsets.UTF_8));
    }

    private Path file(String name, byte[] content) throws IOException {
        Path f = dir.resolve(name);
        Files.write(f, content);
        return f;
    }

    /** The reader's error, which must be one line naming the file, and short. */
    private String error(Path f, LogFormat format) {
        InvalidInputException e = assertTimeoutPreemptively(Duration.ofSeconds(10),
                () -> assertThrows(InvalidInputException.class, () -> TransitionIO.read(f, format)));
        String m = e.getMessage();
        assertTrue(m.startsWith(f.toString()), m);
        assertTrue(!m.contains("\n") && !m.contains("\r"), m);
        assertTrue(m.length() < 400, () -> m.length() + " chars: " + m.substring(0, 200));
        return m;
    }

    private String error(Path f) {
        return error(f, LogFormat.DEFAULT);
    }

    @Test
    void truncatedHeaderIsAnErrorNamingTheLineNotAHang() throws IOException {
        String m = error(file("t.arff", "@relation r\n@attribute action {right,"));
        assertTrue(m.contains(":2:") && m.contains("'}'"), m);
        m = error(file("t2.arff", "@relation r\n@attribute x_t numeric\n"));
        assertTrue(m.contains("@data"), m);
        m = error(file("t3.arff", "@relation r\n@attribute 'x_t numeric\n@data\n"));
        assertTrue(m.contains(":2:") && m.contains("not closed"), m);
        error(file("empty.arff", ""));
        error(file("only-data.arff", "@data\n1,2\n"));
    }

    @Test
    void numbersAreStrict() throws IOException {
        for (String bad : List.of("0x1p2", "10d", "1f", "Infinity", "-Infinity", "NaN", "1e400", "1,5", "1..2", "1e",
                "--1", "1 2", "+", ".", "e5", "0x10", "１")) {
            String m = error(file("n.arff", HEADER + "1,lo,go,2,hi,0\n'" + bad + "',lo,go,2,hi,0\n"));
            assertTrue(m.contains(":10:") && m.contains("'x_t'"), bad + ": " + m);
            m = error(file("n.csv", "x_t,action,x_t1,reward\n1,go,2,0\n1,go,2,0\n3,go,\"" + bad + "\",0\n"));
            assertTrue(m.contains(":4:") && m.contains("'x_t1'"), bad + ": " + m);
        }
        for (String good : List.of("1", "-1.5", "+2", ".5", "5.", "1e5", "1E-5", "-0", "007", "1.7976931348623157e308",
                "4.9e-324", "123456789012345678901234567890")) {
            TransitionDataset d = TransitionIO.read(file("g.csv", "x_t,action,x_t1,reward\n" + good + ",go," + good + ",0\n"));
            assertEquals(Double.parseDouble(good), d.valueT(0, 0), good);
        }
    }

    @Test
    void missingValuesAreErrorsWithTheirLine() throws IOException {
        String m = error(file("m.arff", HEADER + "1,lo,go,2,?,0\n"));
        assertTrue(m.contains(":9:") && m.contains("'b_t1'") && m.contains("missing"), m);
        m = error(file("m.csv", "x_t,action,x_t1,reward\n1,go,,0\n"));
        assertTrue(m.contains(":2:") && m.contains("'x_t1'") && m.contains("missing"), m);
        m = error(file("m2.csv", "x_t,action,x_t1,reward\n1,go,?,0\n"));
        assertTrue(m.contains(":2:") && m.contains("missing"), m);
    }

    @Test
    void hugeFieldsAreErrorsAndNeverEchoedWhole() throws IOException {
        String ten = "7".repeat(10 << 20);
        String m = error(file("big.arff", HEADER + "1,lo,go,2,hi," + ten + "\n"));
        assertTrue(m.contains("'reward'") && m.contains("longer than"), m);
        m = error(file("big.csv", "x_t,action,x_t1,reward\n1,go,2," + ten + "\n"));
        assertTrue(m.contains("'reward'") && m.contains("longer than"), m);
        String five = "a".repeat(5 << 20);
        m = error(file("five.csv", "x_t,action,x_t1,reward\n1," + five + ",2,0\n"));
        assertTrue(m.contains("'action'"), m);
        m = error(file("five.arff", HEADER.replace("{go,stop}", "{go,stop," + five + "}")));
        assertTrue(m.contains(":4:"), m);
        // many fields of legal size on one line: the line is too long
        m = error(file("wide.csv", "x_t,action,x_t1,reward\n" + ("1" + " ".repeat(60_000) + ",").repeat(80) + "\n"));
        assertTrue(m.contains(":2:"), m);
        String longValue = "b".repeat(200);
        m = error(file("long.arff", HEADER + "1,lo," + longValue + ",2,hi,0\n"));
        assertTrue(m.contains("… (200 bytes)") && !m.contains(longValue), m);
    }

    @Test
    void duplicatedColumnsAndUnknownColumnsAreNamed() throws IOException {
        String m = error(file("d.csv", "x_t,action,x_t,x_t1,reward\n1,go,1,2,0\n"));
        assertTrue(m.contains("columns 1 and 3") && m.contains("'x_t'"), m);
        m = error(file("d.arff", "@relation r\n@attribute x_t numeric\n@attribute x_t numeric\n@attribute action {a}\n"
                + "@attribute x_t1 numeric\n@attribute reward numeric\n@data\n1,1,a,2,0\n"));
        assertTrue(m.contains("attributes 1 and 2"), m);
        m = error(file("ts.csv", "time,x_t,action,x_t1,reward\n12:00,1,go,2,0\n"));
        assertTrue(m.contains("'time'") && m.contains("--ignore-cols time"), m);
        m = error(file("nolabel.arff", HEADER.replace("{lo,hi}\n@attribute action", "{lo,lo}\n@attribute action")));
        assertTrue(m.contains("twice"), m);
    }

    @Test
    void everyUnknownColumnIsNamedInOneErrorAndAStepLogIsRecognized() throws IOException {
        String m = error(file("two.csv", "stamp,x_t,action,x_t1,reward,note\n1,1,go,2,0,ok\n"));
        assertTrue(m.contains("'stamp', 'note' are neither") && m.contains("--ignore-cols stamp,note"), m);
        // one row per time step: no name_t column at all, so ignoring what it names would leave no state
        m = error(file("steps.csv", "stamp,pose_x,pose_y,action,reward\n0.1,1,2,go,0\n0.2,1,3,go,0\n"));
        assertTrue(m.contains("one row per time step") && m.contains("docs/logs.md") && !m.contains("--ignore-cols"), m);
        assertTrue(m.contains("'stamp', 'pose_x', 'pose_y'"), m);
    }

    @Test
    void aStateColumnOfDecimalCommasIsRefusedNotReadAsLabels() throws IOException {
        // a European export: ';' between fields, ',' in numbers; both columns of x would be nominal
        String m = error(file("eu.csv", "x_t;action;x_t1;reward\n1;go;2;0\n1,5;go;2,5;0\n"));
        assertTrue(m.contains(":3:") && m.contains("'x_t'") && m.contains("'1,5'") && m.contains("decimal comma"), m);
        m = error(file("eu-tab.csv", "b_t\tx_t\taction\tb_t1\tx_t1\treward\nlo\t0,25\tgo\thi\t-0,5\t0\n"));
        assertTrue(m.contains(":2:") && m.contains("'x_t'") && m.contains("decimal comma"), m);
        // labels that merely hold a comma stay labels, and so does a quoted "1,5" in a comma-separated file
        TransitionDataset d = TransitionIO.read(file("labels.csv", "c_t;action;c_t1;reward\n1,5;go;cell 2;0\n"));
        assertEquals(List.of("1,5", "cell 2"), d.schema().variable(0).values());
        d = TransitionIO.read(file("quoted.csv", "c_t,action,c_t1,reward\n\"1,5\",go,\"2,5\",0\n"));
        assertEquals(List.of("1,5", "2,5"), d.schema().variable(0).values());
    }

    @Test
    void aNaNIsAMissingValueEvenBeforeAColumnIsKnownToBeNumeric() throws IOException {
        // a sensor dropout: NaN in row 1's x_t1 and in row 2's x_t, before either column is decided numeric;
        // it used to turn x into a nominal variable of one label per position
        String m = error(file("nan.csv", "x_t,action,x_t1,reward\n1,go,NaN,0\nnan,go,3,0\n2,go,3,0\n"));
        assertTrue(m.contains(":2:") && m.contains("'x_t1'") && m.contains("missing value 'NaN'"), m);
        m = error(file("nan2.csv", "b_t,action,b_t1,reward\nlo,go,-NaN,0\n"));
        assertTrue(m.contains(":2:") && m.contains("'b_t1'") && m.contains("missing value"), m);
        // an ignored column may hold it
        LogFormat f = LogFormat.DEFAULT.withIgnored(List.of("battery"));
        assertEquals(1, TransitionIO.read(file("nan3.csv", "x_t,battery,action,x_t1,reward\n1,NaN,go,2,0\n"), f).size());
    }

    @Test
    void aHeaderTypoIsPointedAt() throws IOException {
        String m = error(file("tl.csv", "y_t,action,y_tl,reward\n1,go,2,0\n"));
        assertTrue(m.contains("'y_t' has no partner 'y_t1'") && m.contains("is it 'y_tl'?"), m);
        // the typo's neighbour that is already a partner (x_t1 of x_t) is not a candidate
        m = error(file("tl2.csv", "x_t,y_t,action,x_t1,y_tl,reward\n1,1,go,2,2,0\n"));
        assertTrue(m.contains("'y_t' has no partner 'y_t1'") && m.contains("is it 'y_tl'?"), m);
        m = error(file("case.csv", "Pose_t1,action,pose_t,reward\n1,go,2,0\n"));
        assertTrue(m.contains("'Pose_t1' has no partner 'Pose_t'") && m.contains("is it 'pose_t'?"), m);
        m = error(file("cmd.csv", "x_t,Cmd,x_t1,reward\n1,go,2,0\n"), new LogFormat("cmd", "reward", null, List.of()));
        assertTrue(m.contains("no column named 'cmd' for the action; is it 'Cmd'?"), m);
        m = error(file("none.csv", "x_t,action,vel_t1,reward\n1,go,2,0\n"));
        assertTrue(m.contains("has no partner") && !m.contains("is it"), m);
        assertTrue(LogTable.oneEditApart("ab", "abc") && LogTable.oneEditApart("abc", "ac")
                && LogTable.oneEditApart("abc", "abd") && !LogTable.oneEditApart("abc", "cab")
                && !LogTable.oneEditApart("abc", "a"));
    }

    @Test
    void skipIncompleteDropsRowsWithAMissingValueAndSaysHowMany() throws IOException {
        LogFormat skip = LogFormat.DEFAULT.withIgnored(List.of("note")).withSkipIncomplete(true);
        // the dropped row's label 'mid' and action 'stop' must not become values of the data set
        Path csv = file("gaps.csv", "b_t,x_t,action,b_t1,x_t1,reward,note\nlo,1,go,hi,2,0,\nmid,NaN,stop,lo,3,0,a\n"
                + "hi,2,go,lo,,0,b\nhi,3,go,lo,4,1,?\n");
        List<String> notes = new java.util.ArrayList<>();
        TransitionDataset d = TransitionIO.read(csv, skip, notes::add);
        assertEquals(2, d.size());
        assertArrayEquals(new double[] {1, 3}, d.columnT(1));
        assertEquals(List.of("lo", "hi"), d.schema().variable(0).values());
        assertEquals(List.of("go"), d.schema().actions());
        assertEquals(List.of("skipped 2 of 4 rows for a missing value (--skip-incomplete), the first at line 3"), notes);
        assertTrue(error(csv, skip.withSkipIncomplete(false)).contains(":3:"));
        // a row of the wrong number of fields is still refused, not skipped
        String m = error(file("short.csv", "x_t,action,x_t1,reward\n1,go,2,0\n,go,2\n"), skip.withIgnored(List.of()));
        assertTrue(m.contains(":3:"), m);
        Path arff = file("gaps.arff", HEADER + "1,lo,go,2,hi,0\n?,lo,stop,2,hi,0\n{0 2, 2 stop, 4 ?}\n3,hi,go,4,lo,1\n");
        notes.clear();
        d = TransitionIO.read(arff, LogFormat.DEFAULT.withSkipIncomplete(true), notes::add);
        assertArrayEquals(new double[] {1, 3}, d.columnT(0));
        assertEquals(List.of("skipped 2 of 4 rows for a missing value (--skip-incomplete), the first at line 10"), notes);
        m = error(file("none.csv", "x_t,action,x_t1,reward\n,go,2,0\n"), skip.withIgnored(List.of()));
        assertTrue(m.contains("no complete row"), m);
    }

    @Test
    void nonUtf8AndControlCharactersAreErrorsAndABomIsSkipped() throws IOException {
        byte[] latin1 = "x_t,action,x_t1,reward\n1,caf\u00e9,2,0\n".getBytes(StandardCharsets.ISO_8859_1);
        String m = error(file("l1.csv", latin1));
        assertTrue(m.contains(":2:") && m.contains("'action'") && m.contains("UTF-8") && m.contains("\\xE9"), m);
        m = error(file("nul.csv", "x_t,action,x_t1,reward\n1,g\0o,2,0\n"));
        assertTrue(m.contains("control character") && !m.contains("\0"), m);
        m = error(file("nulnum.csv", "x_t,action,x_t1,reward\n1\0,go,2,0\n"));
        assertTrue(m.contains("'x_t'") && m.contains("\\u0000") && !m.contains("\0"), m);
        byte[] bom = {(byte) 0xEF, (byte) 0xBB, (byte) 0xBF};
        Path csv = file("bom.csv", concat(bom, "x_t,action,x_t1,reward\n1,go,2,0\n".getBytes(StandardCharsets.UTF_8)));
        assertEquals(List.of("x_t", "action", "x_t1", "reward"), TransitionIO.read(csv).schema().attributeNames());
        Path arff = file("bom.arff", concat(bom, (HEADER + "1,lo,go,2,hi,0\n").getBytes(StandardCharsets.UTF_8)));
        assertEquals(1, TransitionIO.read(arff).size());
        m = error(file("bom2.csv", "x_t,\uFEFFaction,x_t1,reward\n1,go,2,0\n"));
        assertTrue(!m.contains("\uFEFF"), m);
        m = error(file("utf16.csv", "\uFEFFx_t,action".getBytes(StandardCharsets.UTF_16LE)));
        assertTrue(m.contains("UTF-16"), m);
    }

    private static byte[] concat(byte[] a, byte[] b) {
        byte[] c = java.util.Arrays.copyOf(a, a.length + b.length);
        System.arraycopy(b, 0, c, a.length, b.length);
        return c;
    }

    @Test
    void oneBadCellNamesItsLineAndColumn() throws IOException {
        StringBuilder s = new StringBuilder("a_t,action,a_t1,reward\n");
        for (int i = 0; i < 3000; i++) {
            s.append(i * 0.37).append(",go,").append(i * 0.37 + 0.1).append(",0\n");
        }
        s.append("1.5,go,abc,0\n");
        String m = error(file("cell.csv", s.toString()));
        assertTrue(m.contains(":3002:") && m.contains("'a_t1'") && m.contains("'abc'"), m);
        // early: the column turns nominal, its partner is numeric
        m = error(file("early.csv", "a_t,action,a_t1,reward\n1,go,2,0\n2,go,oops,0\n3,go,4,0\n"));
        assertTrue(m.contains(":3:") && m.contains("'a_t1'") && m.contains("'oops'") && m.contains("'a_t'"), m);
        m = error(file("rw.csv", "a_t,action,a_t1,reward\n1,go,2,0\n2,go,3,high\n"));
        assertTrue(m.contains(":3:") && m.contains("'reward'") && m.contains("'high'"), m);
    }

    @Test
    void folderAndMissingFileAreNamed() throws IOException {
        assertTrue(error(dir).contains("is a folder"));
        assertTrue(error(dir.resolve("nope.csv")).contains("no such file"));
    }

    @Test
    void delimitersAreDetectedOrGiven() throws IOException {
        for (String d : List.of(";", "\t", "|", ",")) {
            String inner = d.equals("\t") ? "st,op" : "st" + d + "op";
            String text = String.join(d, "x_t", "action", "x_t1", "reward") + "\n" + String.join(d, "1.5", "go", "2", "-1")
                    + "\n" + String.join(d, " 2.5 ", "\"" + inner + "\"", "3", "0") + "\n";
            TransitionDataset t = TransitionIO.read(file("d.csv", text));
            assertEquals(List.of("go", inner), t.schema().actions(), d);
            assertArrayEquals(new double[] {1.5, 2.5}, t.columnT(0));
            assertArrayEquals(new double[] {-1, 0}, t.rewards());
        }
        Path semi = file("semi.csv", "x_t;action;x_t1;reward\n1,5;go;2;0\n");
        assertTrue(error(semi).contains("decimal comma"), error(semi));
        String m = error(semi, LogFormat.DEFAULT.withDelimiter(','));
        assertTrue(m.contains("reward") && m.contains("--delimiter"), m);
        m = error(file("one.csv", "x_t action x_t1 reward\n1 go 2 0\n"));
        assertTrue(m.contains("--delimiter"), m);
    }

    @Test
    void columnsCanBeNamedAndIgnored() throws IOException {
        Path f = file("own.csv", "stamp,id,pos_t,cmd,pos_t1,r\n2024-01-01 10:00,7,1,fwd,2,0.5\n2024-01-01 10:01,8,2,back,1,0\n");
        String m = error(f);
        assertTrue(m.contains("'action'") && m.contains("--action-col"), m);
        LogFormat lf = new LogFormat("cmd", "r", null, List.of("stamp", "id"));
        TransitionDataset d = TransitionIO.read(f, lf);
        assertEquals(List.of("pos_t", "cmd", "pos_t1", "r"), d.schema().attributeNames());
        assertEquals(List.of("fwd", "back"), d.schema().actions());
        assertArrayEquals(new double[] {0.5, 0}, d.rewards());
        m = error(f, new LogFormat("cmd", "r", null, List.of("stamp", "id", "nope")));
        assertTrue(m.contains("'nope'"), m);
        Path arff = file("own.arff", "@relation r\n@attribute stamp date 'yyyy-MM-dd HH:mm'\n@attribute note string\n"
                + "@attribute pos_t real\n@attribute cmd {fwd,back}\n@attribute pos_t1 integer\n@attribute r numeric\n"
                + "@data\n'2024-01-01 10:00','a, b',1,fwd,2,0.5\n?,?,2,back,3,0\n");
        assertEquals(2, TransitionIO.read(arff, lf.withIgnored(List.of("stamp", "note"))).size());
        m = error(arff, lf);
        assertTrue(m.contains("'note'") && m.contains("--ignore-cols"), m);
    }

    @Test
    void wekaSpellingsOfArffAreRead() throws IOException {
        String text = "% a comment\n@RELATION 'my log'\n\n@Attribute 'x_t' NUMERIC\n@attribute \"b_t\" { 'lo' , hi }\n"
                + "@attribute action {go,'st op'}\n@attribute x_t1 real % trailing comment\n@attribute b_t1 {lo,hi}\n"
                + "@attribute reward integer\n@DATA\r\n% comment in data\n1.5 lo go 2 hi 0\r\n\n"
                + "2.5,'hi','st op',3.5,lo,-1 % comment\n{0 7, 2 'st op', 3 8, 5 3}\n";
        TransitionDataset d = TransitionIO.read(file("w.arff", text));
        assertEquals(3, d.size());
        assertArrayEquals(new double[] {1.5, 2.5, 7}, d.columnT(0));
        assertArrayEquals(new double[] {2, 3.5, 8}, d.columnT1(0));
        assertArrayEquals(new double[] {0, 1, 0}, d.columnT(1)); // sparse: omitted nominal is the first label
        assertArrayEquals(new int[] {0, 1, 1}, d.actions());
        assertArrayEquals(new double[] {0, -1, 3}, d.rewards());
        String m = error(file("wt.arff", HEADER + "1,lo,go,2,hi,0,{2}\n"));
        assertTrue(m.contains("weights"), m);
        m = error(file("few.arff", HEADER + "1,lo,go,2,hi\n"));
        assertTrue(m.contains("5 values, expected 6"), m);
        m = error(file("many.arff", HEADER + "1,lo,go,2,hi,0,9\n"));
        assertTrue(m.contains("more than 6"), m);
        m = error(file("lbl.arff", HEADER + "1,lo,run,2,hi,0\n"));
        assertTrue(m.contains("'action'") && m.contains("'run'") && m.contains("{go,stop}"), m);
    }

    @Test
    void readsTheSameValuesAsWekasLoader() throws IOException {
        TransitionDataset d = Explorer.explore(new World(Scenarios.load("goals-and-pits")), 4000, 40, 5, null);
        Path f = dir.resolve("e.arff");
        TransitionIO.writeArff(d, "g", f, false);
        WekaSupport.init();
        ArffLoader l = new ArffLoader();
        l.setFile(f.toFile());
        Instances inst = l.getDataSet();
        TransitionDataset ours = TransitionIO.read(f);
        int k = ours.schema().size();
        for (int r = 0; r < inst.numInstances(); r++) {
            for (int v = 0; v < k; v++) {
                assertEquals(inst.instance(r).value(v), ours.valueT(v, r));
                assertEquals(inst.instance(r).value(k + 1 + v), ours.valueT1(v, r));
            }
            assertEquals(inst.instance(r).value(k), ours.action(r));
            assertEquals(inst.instance(r).value(2 * k + 1), ours.reward(r));
        }
    }
}
