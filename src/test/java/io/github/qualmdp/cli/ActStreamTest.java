package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.job.ActJob;
import io.github.qualmdp.learn.CompiledPolicy;
import io.github.qualmdp.learn.ModelJson;
import io.github.qualmdp.learn.PolicyStream;
import io.github.qualmdp.qtree.QTree;

import java.io.BufferedReader;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.OutputStream;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import java.util.TreeSet;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Issue 34, {@code act --stream}: 10,000 random states, inside and outside the domain, get the
 * answers of batch {@code act --states} line for line, with {@code --clip} and without (where the
 * stream answers {@code ?} exactly on the lines that leave the domain); a real pipe answers each
 * line before the next is written; bad lines are named and answered {@code ?}, or stop a strict stream.
 */
class ActStreamTest {
    static final int STATES = 10_000;

    @TempDir
    Path tmp;

    /** Random rows of {@code model}'s variables (names as the header), about a third outside the domain; which are. */
    record Rows(String csv, List<String> lines, TreeSet<Integer> outside) {
    }

    static Rows randomRows(Path model, int n, long seed) {
        CompiledPolicy p = ModelJson.readPolicy(model);
        TransitionSchema schema = p.abstraction().schema();
        QTree qt = p.abstraction().qtree();
        int[] idx = qt.schemaIndex(schema);
        SplittableRandom rng = new SplittableRandom(seed);
        StringBuilder b = new StringBuilder(String.join(",", schema.variables().stream().map(StateVariable::name).toList()));
        b.append('\n');
        List<String> lines = new ArrayList<>();
        TreeSet<Integer> outside = new TreeSet<>();
        for (int r = 0; r < n; r++) {
            List<String> f = new ArrayList<>();
            boolean out = false;
            for (int v = 0; v < schema.size(); v++) {
                StateVariable sv = schema.variable(v);
                if (!sv.isNumeric()) {
                    f.add(sv.values().get(rng.nextInt(sv.values().size())));
                    continue;
                }
                int q = -1;
                for (int i = 0; i < idx.length; i++) {
                    q = idx[i] == v ? i : q;
                }
                double lo = q < 0 ? -1 : qt.domain().lo(q);
                double hi = q < 0 ? 1 : qt.domain().hi(q);
                double w = hi - lo;
                double x = rng.nextInt(3) == 0 ? lo - w + 3 * w * rng.nextDouble() : lo + w * rng.nextDouble();
                if (rng.nextInt(50) == 0) {
                    x = rng.nextBoolean() ? lo : hi;
                }
                out |= q >= 0 && (x < lo || x > hi);
                f.add(Double.toString(x));
            }
            String line = String.join(",", f);
            lines.add(line);
            b.append(line).append('\n');
            if (out) {
                outside.add(r + 2);
            }
        }
        return new Rows(b.toString(), lines, outside);
    }

    /** The action column of batch {@code act --states} on {@code csv}. */
    static List<String> batch(Path model, Path csv, boolean clip) {
        List<String> args = new ArrayList<>(List.of("act", "--model", model.toString(), "--states", csv.toString()));
        if (clip) {
            args.add("--clip");
        }
        CliHarness.Result r = CliHarness.run(args.toArray(String[]::new));
        assertEquals(0, r.status(), r.err());
        List<String> out = r.out().lines().skip(1).map(l -> l.substring(l.lastIndexOf(',') + 1)).toList();
        return out;
    }

    static PolicyStream.Answered stream(Path model, String input, boolean clip, boolean strict, StringWriter out,
            StringWriter err) {
        ActJob job = new ActJob(new ActJob.Settings(model, null, null, null, false, clip, true, strict));
        return job.stream(new ByteArrayInputStream(input.getBytes(StandardCharsets.UTF_8)), out, err);
    }

    @Test
    void tenThousandStatesGetBatchActsAnswersLineForLine() throws IOException {
        for (Path model : List.of(PolicyModels.robot(), PolicyModels.log())) {
            Rows rows = randomRows(model, STATES, 34);
            assertTrue(rows.outside().size() > STATES / 5, "a good share leaves the domain: " + rows.outside().size());
            Path csv = tmp.resolve("states.csv");
            Files.writeString(csv, rows.csv());

            StringWriter out = new StringWriter();
            StringWriter err = new StringWriter();
            PolicyStream.Answered a = stream(model, rows.csv(), true, false, out, err);
            assertEquals(batch(model, csv, true), out.toString().lines().toList(), "with --clip, " + model);
            assertEquals(STATES, a.rows());
            assertEquals(0, a.bad());
            assertEquals(rows.outside().size(), a.clipped());

            out = new StringWriter();
            err = new StringWriter();
            a = stream(model, rows.csv(), false, false, out, err);
            List<String> answers = out.toString().lines().toList();
            assertEquals(STATES, answers.size());
            TreeSet<Integer> asked = new TreeSet<>();
            StringBuilder inside = new StringBuilder(rows.csv().substring(0, rows.csv().indexOf('\n') + 1));
            List<String> insideAnswers = new ArrayList<>();
            for (int i = 0; i < STATES; i++) {
                if (answers.get(i).equals(PolicyStream.BAD)) {
                    asked.add(i + 2);
                } else {
                    inside.append(rows.lines().get(i)).append('\n');
                    insideAnswers.add(answers.get(i));
                }
            }
            assertEquals(rows.outside(), asked, "? exactly where a state leaves the domain");
            List<String> messages = err.toString().lines().toList();
            assertEquals(asked.size(), messages.size());
            assertTrue(messages.get(0).startsWith("qualmdp: act: stdin:" + asked.first() + ": column "), messages.get(0));
            assertTrue(messages.get(0).contains("outside the model's domain"), messages.get(0));
            Files.writeString(csv, inside.toString());
            assertEquals(batch(model, csv, false), insideAnswers, "without --clip, " + model);
        }
    }

    @Test
    void badLinesAreNamedAndAnsweredQuestionMarkOrStopAStrictStream() {
        Path m = PolicyModels.robot();
        String in = "y,x,boundX,boundY,note\n2,1,none,none,a\n2,x,none,none,b\n\n2,1,sideways,none,c\n2,1\n"
                + "2,1,none,none,\"quoted, kept\"\n";
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        PolicyStream.Answered a = stream(m, in, false, false, out, err);
        List<String> ans = out.toString().lines().toList();
        assertEquals(6, ans.size(), out.toString());
        assertEquals(List.of("?", "?", "?", "?"), ans.subList(1, 5));
        assertEquals(ans.get(0), ans.get(5), "the same state, the same answer");
        assertEquals(new PolicyStream.Answered(2, 0, 4), a);
        List<String> e = err.toString().lines().toList();
        assertEquals(4, e.size(), err.toString());
        assertTrue(e.get(0).contains("stdin:3: column 2: x = 'x' is not a decimal number"), e.get(0));
        assertTrue(e.get(1).contains("stdin:4: blank line"), e.get(1));
        assertTrue(e.get(2).contains("stdin:5: column 3: boundX = 'sideways' is not one of"), e.get(2));
        assertTrue(e.get(3).contains("stdin:6: 2 fields, the header has 5"), e.get(3));

        StringWriter strictOut = new StringWriter();
        InvalidInputException x = assertThrows(InvalidInputException.class,
                () -> stream(m, in, false, true, strictOut, new StringWriter()));
        assertTrue(x.getMessage().startsWith("stdin:3: column 2"), x.getMessage());
        assertEquals(ans.get(0) + "\n", strictOut.toString(), "what was answered before the bad line is written");

        InvalidInputException h = assertThrows(InvalidInputException.class,
                () -> stream(m, "x,y,boundX\n1,2,none\n", false, false, new StringWriter(), new StringWriter()));
        assertTrue(h.getMessage().contains("stdin:1: no column for state variable 'boundY'"), h.getMessage());
    }

    /** Through a real pipe, in a child JVM: each answer arrives before the next state is written. */
    @Test
    void aPipeAnswersEachLineBeforeTheNextIsWritten() throws Exception {
        Path m = PolicyModels.robot();
        Rows rows = randomRows(m, 20, 5);
        Path csv = tmp.resolve("twenty.csv");
        Files.writeString(csv, rows.csv());
        List<String> expected = batch(m, csv, true);
        Process p = new ProcessBuilder(ChildJvm.command(List.of(), "act", "--model", m.toString(), "--stream", "--clip"))
                .redirectError(tmp.resolve("err.txt").toFile()).start();
        try (OutputStream w = p.getOutputStream();
                BufferedReader r = new BufferedReader(new InputStreamReader(p.getInputStream(), StandardCharsets.UTF_8))) {
            w.write(rows.csv().substring(0, rows.csv().indexOf('\n') + 1).getBytes(StandardCharsets.UTF_8));
            for (int i = 0; i < rows.lines().size(); i++) {
                w.write((rows.lines().get(i) + "\n").getBytes(StandardCharsets.UTF_8));
                w.flush();
                CompletableFuture<String> answer = CompletableFuture.supplyAsync(() -> {
                    try {
                        return r.readLine();
                    } catch (IOException e) {
                        throw new java.io.UncheckedIOException(e);
                    }
                });
                assertEquals(expected.get(i), answer.get(60, TimeUnit.SECONDS), "line " + (i + 2));
            }
            w.close();
            assertEquals(null, r.readLine());
        } finally {
            if (!p.waitFor(60, TimeUnit.SECONDS)) {
                p.destroyForcibly();
            }
        }
        assertEquals(0, p.exitValue(), Files.readString(tmp.resolve("err.txt")));
    }
}
