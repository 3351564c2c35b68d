package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.files.Hashes;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.learn.CompiledPolicy;
import io.github.qualmdp.learn.ModelJson;
import io.github.qualmdp.learn.PolicyQueries;
import io.github.qualmdp.qtree.Discretizer;
import io.github.qualmdp.qtree.QNode;
import io.github.qualmdp.qtree.QTree;

import java.io.File;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import java.util.TreeSet;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Issue 34, the policy as code: {@code export-policy} writes each language's file for the robot
 * world's qualitative, grid and refined models and a log's model with nominal and discretized
 * variables; the C file compiled with gcc, the Java file with javac and the Python file run with
 * python3 answer exactly as {@code act} (and {@code act --clip}) on 100,000 random states each,
 * drawn on and around every split threshold and cut point, inside and outside the domain,
 * infinite, NaN and bad nominal values among them. A language whose tool is absent is skipped.
 */
class PolicyExportTest {
    static final int STATES = 100_000;

    @TempDir
    static Path tmp;
    static List<Path> models;
    /** Per model: the numbers file (C, Java), the CSV (Python) and the expected answers "plain clipped". */
    static List<Path> numbers = new ArrayList<>();
    static List<Path> csvs = new ArrayList<>();
    static List<List<String>> expected = new ArrayList<>();

    @BeforeAll
    static void drawStates() throws IOException {
        models = PolicyModels.all();
        for (int m = 0; m < models.size(); m++) {
            Path model = models.get(m);
            CompiledPolicy p = ModelJson.readPolicy(model);
            PolicyQueries plain = new PolicyQueries(p, false);
            PolicyQueries clip = new PolicyQueries(p, true);
            TransitionSchema schema = p.abstraction().schema();
            List<double[]> points = pointsPerVariable(p);
            SplittableRandom rng = new SplittableRandom(340 + m);
            StringBuilder nums = new StringBuilder();
            StringBuilder csv = new StringBuilder(String.join(",", schema.variables().stream()
                    .map(StateVariable::name).toList())).append('\n');
            List<String> exp = new ArrayList<>(STATES);
            for (int r = 0; r < STATES; r++) {
                List<String> text = new ArrayList<>();
                List<String> num = new ArrayList<>();
                for (int v = 0; v < schema.size(); v++) {
                    StateVariable sv = schema.variable(v);
                    if (!sv.isNumeric()) {
                        int n = sv.values().size();
                        boolean bad = rng.nextInt(40) == 0;
                        int i = rng.nextInt(n);
                        text.add(bad ? "bogus" : sv.values().get(i));
                        num.add(bad ? List.of("-1.0", "0.5", Double.toString(n), "NaN").get(rng.nextInt(4))
                                : Double.toString(i));
                        continue;
                    }
                    String x = Double.toString(draw(points.get(v), rng));
                    text.add(x);
                    num.add(x);
                }
                nums.append(String.join(" ", num)).append('\n');
                csv.append(String.join(",", text)).append('\n');
                StringBuilder state = new StringBuilder();
                for (int v = 0; v < schema.size(); v++) {
                    state.append(v == 0 ? "" : ",").append(schema.variable(v).name()).append('=').append(text.get(v));
                }
                exp.add(act(plain, state.toString()) + " " + act(clip, state.toString()));
            }
            numbers.add(Files.writeString(tmp.resolve("numbers-" + m + ".txt"), nums.toString()));
            csvs.add(Files.writeString(tmp.resolve("states-" + m + ".csv"), csv.toString()));
            expected.add(exp);
        }
    }

    /** What {@code act --state} answers (? where it refuses the state). */
    static String act(PolicyQueries q, String state) {
        try {
            return q.action(q.parseState(state, "--state").values());
        } catch (InvalidInputException e) {
            return "?";
        }
    }

    /** Per numeric variable: the points to draw on (thresholds or cut points, bounds), then its range. */
    static List<double[]> pointsPerVariable(CompiledPolicy p) {
        TransitionSchema schema = p.abstraction().schema();
        QTree qt = p.abstraction().qtree();
        int[] idx = qt.schemaIndex(schema);
        List<double[]> out = new ArrayList<>();
        for (int v = 0; v < schema.size(); v++) {
            TreeSet<Double> pts = new TreeSet<>();
            int q = -1;
            for (int i = 0; i < idx.length; i++) {
                q = idx[i] == v ? i : q;
            }
            if (q >= 0) {
                splits(qt.root(), q, pts);
                pts.add(qt.domain().lo(q));
                pts.add(qt.domain().hi(q));
            }
            for (Discretizer d : p.abstraction().discretizers()) {
                if (d.variable().equals(schema.variable(v).name())) {
                    for (double c : d.cuts()) {
                        pts.add(c);
                    }
                }
            }
            out.add(pts.stream().mapToDouble(Double::doubleValue).toArray());
        }
        return out;
    }

    static void splits(QNode n, int var, TreeSet<Double> out) {
        if (n instanceof QNode.Split s) {
            if (s.var() == var) {
                out.add(s.threshold());
            }
            splits(s.le(), var, out);
            splits(s.gt(), var, out);
        }
    }

    static double draw(double[] pts, SplittableRandom rng) {
        double lo = pts.length == 0 ? -1 : pts[0];
        double hi = pts.length == 0 ? 1 : pts[pts.length - 1];
        double w = Math.max(1e-9, hi - lo);
        int k = rng.nextInt(100);
        if (k < 35 && pts.length > 0) {
            return pts[rng.nextInt(pts.length)];
        }
        if (k < 50 && pts.length > 0) {
            double t = pts[rng.nextInt(pts.length)];
            return rng.nextBoolean() ? Math.nextUp(t) : Math.nextDown(t);
        }
        if (k < 85) {
            return lo + w * rng.nextDouble();
        }
        if (k < 97) {
            return lo - w + 3 * w * rng.nextDouble();
        }
        return List.of(Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NaN).get(rng.nextInt(3));
    }

    static Path export(int m, String lang, Path out) {
        CliHarness.Result r = CliHarness.run("export-policy", "--model", models.get(m).toString(), "--lang", lang,
                "--out", out.toString());
        assertEquals(0, r.status(), r.err());
        return out;
    }

    static boolean has(String tool) {
        for (String dir : System.getenv().getOrDefault("PATH", "").split(File.pathSeparator)) {
            if (Files.isExecutable(Path.of(dir, tool))) {
                return true;
            }
        }
        return false;
    }

    static List<String> runTool(Path dir, List<String> command) throws IOException, InterruptedException {
        Path out = dir.resolve("out-" + System.nanoTime() + ".txt");
        Process p = new ProcessBuilder(command).directory(dir.toFile()).redirectErrorStream(true)
                .redirectOutput(out.toFile()).start();
        assertTrue(p.waitFor(120, TimeUnit.SECONDS), String.join(" ", command) + " did not end");
        List<String> lines = Files.readAllLines(out);
        assertEquals(0, p.exitValue(), String.join(" ", command) + ": " + String.join("\n", lines.subList(0,
                Math.min(20, lines.size()))));
        return lines;
    }

    static void assertSameAnswers(int m, List<String> got, String lang) {
        List<String> exp = expected.get(m);
        assertEquals(exp.size(), got.size(), lang + ", " + models.get(m));
        for (int i = 0; i < exp.size(); i++) {
            if (!exp.get(i).equals(got.get(i))) {
                List<String> lines;
                try {
                    lines = Files.readAllLines(csvs.get(m));
                } catch (IOException e) {
                    throw new java.io.UncheckedIOException(e);
                }
                assertEquals(exp.get(i), got.get(i), lang + ", " + models.get(m) + ", state " + lines.get(i + 1));
            }
        }
        long answered = exp.stream().filter(e -> !e.startsWith("?")).count();
        assertTrue(answered > STATES / 3 && answered < STATES, "both answers and refusals: " + answered);
    }

    @Test
    void theCFileAnswersAsAct() throws Exception {
        assumeTrue(has("gcc"), "no gcc on the PATH");
        Path dir = Files.createDirectories(tmp.resolve("c"));
        Files.writeString(dir.resolve("main.c"), """
                #include <stdio.h>
                #include <stdlib.h>
                #include <string.h>
                const char *qualmdp_action(const double *x);
                const char *qualmdp_action_clip(const double *x);
                int main(int argc, char **argv) {
                    static char line[1 << 16];
                    double x[64];
                    FILE *f = fopen(argv[1], "r");
                    while (fgets(line, sizeof line, f)) {
                        int n = 0;
                        for (char *t = strtok(line, " \\n"); t; t = strtok(NULL, " \\n")) x[n++] = strtod(t, NULL);
                        const char *a = qualmdp_action(x), *b = qualmdp_action_clip(x);
                        printf("%s %s\\n", a ? a : "?", b ? b : "?");
                    }
                    return 0;
                }
                """);
        for (int m = 0; m < models.size(); m++) {
            export(m, "c", dir.resolve("policy" + m + ".c"));
            runTool(dir, List.of("gcc", "-std=c99", "-O1", "-Wall", "-Werror", "-o", "policy" + m, "main.c",
                    "policy" + m + ".c", "-lm"));
            assertSameAnswers(m, runTool(dir, List.of(dir.resolve("policy" + m).toString(), numbers.get(m).toString())),
                    "C");
        }
    }

    @Test
    void theJavaFileAnswersAsAct() throws Exception {
        assumeTrue(has("javac") && has("java"), "no javac on the PATH");
        Path dir = Files.createDirectories(tmp.resolve("java"));
        StringBuilder calls = new StringBuilder();
        List<String> javac = new ArrayList<>(List.of("javac", "-Xlint:all", "-Werror", "-d", "classes", "Harness.java"));
        for (int m = 0; m < models.size(); m++) {
            export(m, "java", dir.resolve("Policy" + m + ".java"));
            javac.add("Policy" + m + ".java");
            calls.append("            case ").append(m).append(" -> new String[] {answer(() -> Policy").append(m)
                    .append(".action(x)), answer(() -> Policy").append(m).append(".actionClipped(x))};\n");
        }
        Files.writeString(dir.resolve("Harness.java"), """
                import java.nio.file.*;
                import java.util.function.Supplier;
                public final class Harness {
                    static String answer(Supplier<String> s) {
                        try {
                            return s.get();
                        } catch (IllegalArgumentException e) {
                            return "?";
                        }
                    }
                    public static void main(String[] args) throws Exception {
                        for (int m = 0; m < args.length; m++) {
                            answerAll(m, Path.of(args[m]), Path.of("answers-" + m + ".txt"));
                        }
                    }
                    static void answerAll(int m, Path in, Path answers) throws Exception {
                        StringBuilder out = new StringBuilder();
                        for (String line : Files.readAllLines(in)) {
                            String[] t = line.split(" ");
                            double[] x = new double[t.length];
                            for (int i = 0; i < t.length; i++) {
                                x[i] = Double.parseDouble(t[i]);
                            }
                            String[] a = switch (m) {
                """ + calls + """
                                default -> throw new IllegalArgumentException("model " + m);
                            };
                            out.append(a[0]).append(' ').append(a[1]).append('\\n');
                        }
                        Files.writeString(answers, out);
                    }
                }
                """);
        runTool(dir, javac);
        List<String> run = new ArrayList<>(List.of("java", "-cp", "classes", "Harness"));
        numbers.forEach(n -> run.add(n.toString()));
        runTool(dir, run);
        for (int m = 0; m < models.size(); m++) {
            assertSameAnswers(m, Files.readAllLines(dir.resolve("answers-" + m + ".txt")), "Java");
        }
    }

    @Test
    void thePythonFileAnswersAsAct() throws Exception {
        assumeTrue(has("python3"), "no python3 on the PATH");
        Path dir = Files.createDirectories(tmp.resolve("python"));
        Files.writeString(dir.resolve("harness.py"), """
                import csv, importlib.util, sys
                spec = importlib.util.spec_from_file_location("policy", sys.argv[1])
                policy = importlib.util.module_from_spec(spec)
                spec.loader.exec_module(policy)
                nominal = set(sys.argv[3].split(",")) if len(sys.argv) > 3 else set()
                def answer(state, clip):
                    try:
                        return policy.action(state, clip=clip)
                    except ValueError:
                        return "?"
                out = []
                with open(sys.argv[2], newline="") as f:
                    rows = csv.reader(f)
                    names = next(rows)
                    for row in rows:
                        state = {n: (v if n in nominal else float(v)) for n, v in zip(names, row)}
                        out.append(answer(state, False) + " " + answer(state, True))
                sys.stdout.write("\\n".join(out) + "\\n")
                """);
        for (int m = 0; m < models.size(); m++) {
            Path py = export(m, "python", dir.resolve("policy" + m + ".py"));
            TransitionSchema schema = ModelJson.readPolicy(models.get(m)).abstraction().schema();
            String nominal = String.join(",", schema.variables().stream().filter(v -> !v.isNumeric())
                    .map(StateVariable::name).toList());
            assertSameAnswers(m, runTool(dir, List.of("python3", "harness.py", py.toString(), csvs.get(m).toString(),
                    nominal)), "Python");
        }
    }

    @Test
    void theFileNamesTheModelAndVersionAndIsNotOverwrittenWithoutForce() throws IOException {
        Path out = tmp.resolve("named.c");
        export(0, "c", out);
        String text = Files.readString(out);
        assertTrue(text.contains(Hashes.sha256(models.get(0))), "the model's digest");
        assertTrue(text.contains("qualmdp " + io.github.qualmdp.learn.Provenances.qualmdpVersion()), "the version");
        Files.writeString(out, "mine");
        CliHarness.Result r = CliHarness.run("export-policy", "--model", models.get(0).toString(), "--lang", "c",
                "--out", out.toString());
        assertEquals(2, r.status(), r.err());
        assertTrue(r.err().contains("--force"), r.err());
        assertEquals("mine", Files.readString(out));
        r = CliHarness.run("export-policy", "--model", models.get(0).toString(), "--lang", "java", "--out",
                tmp.resolve("not-a-class.java").toString());
        assertEquals(2, r.status(), r.err());
        assertTrue(r.err().contains("Java identifier"), r.err());
        r = CliHarness.run("export-policy", "--model", models.get(0).toString(), "--lang", "java", "--out",
                tmp.resolve("Policy.txt").toString());
        assertEquals(2, r.status(), r.err());
        assertTrue(r.err().contains("end in .java"), r.err());
        r = CliHarness.run("export-policy", "--model", models.get(0).toString(), "--lang", "rust", "--out",
                tmp.resolve("p.rs").toString());
        assertEquals(2, r.status(), r.err());
        assertTrue(r.err().contains("expected python, c or java"), r.err());
    }
}
