package io.github.qualmdp.data;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.files.InvalidInputException;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@link LogFormat#steps()}: a CSV log of one row per time step, paired into transitions by the reader. */
class StepLogTest {
    @TempDir
    Path dir;

    /** Two episodes; the last row of each has an action and a reward that no transition takes. */
    private static final String STEPS = "stamp,episode,x,b,cmd,r\n"
            + "1,e1,0.5,lo,go,0\n"
            + "2,e1,1.5,hi,stop,1\n"
            + "3,e1,2.5,lo,jump,\n"
            + "4,e2,7,hi,stop,5\n"
            + "5,e2,8,mid,jump,oops\n";

    private static final LogFormat FORMAT = new LogFormat("cmd", "r", null, List.of("stamp")).withSteps("episode");

    private Path file(String name, String content) throws IOException {
        Path f = dir.resolve(name);
        Files.writeString(f, content);
        return f;
    }

    private String error(Path f, LogFormat format) {
        InvalidInputException e = assertThrows(InvalidInputException.class, () -> TransitionIO.read(f, format));
        String m = e.getMessage();
        assertTrue(m.startsWith(f.toString()) && !m.contains("\n"), m);
        return m;
    }

    @Test
    void eachRowIsPairedWithTheNextOfItsEpisodeTakingTheEarlierRowsActionAndReward() throws IOException {
        TransitionDataset d = TransitionIO.read(file("steps.csv", STEPS), FORMAT);
        TransitionSchema s = d.schema();
        assertEquals(List.of("x", "b"), s.variables().stream().map(StateVariable::name).toList());
        assertEquals("cmd", s.actionName());
        assertEquals("r", s.rewardName());
        // values at t first (lo, hi), then those only seen at t+1 (mid); 'jump' only ends episodes: no action
        assertEquals(List.of("lo", "hi", "mid"), s.variable(1).values());
        assertEquals(List.of("go", "stop"), s.actions());
        assertEquals(3, d.size());
        assertArrayEquals(new double[] {0.5, 1.5, 7}, d.columnT(0));
        assertArrayEquals(new double[] {1.5, 2.5, 8}, d.columnT1(0));
        assertArrayEquals(new double[] {0, 1, 1}, d.columnT(1));
        assertArrayEquals(new double[] {1, 0, 2}, d.columnT1(1));
        assertArrayEquals(new int[] {0, 1, 1}, d.actions());
        assertArrayEquals(new double[] {0, 1, 5}, d.rewards());
    }

    @Test
    void noTransitionCrossesAnEpisodeBoundary() throws IOException {
        Path f = file("steps.csv", STEPS.replace("3,e1,2.5,lo,jump,\n", "3,e1,2.5,lo,jump,2\n"));
        TransitionDataset d = TransitionIO.read(f, FORMAT);
        assertEquals(3, d.size());
        for (int i = 0; i < d.size(); i++) {
            assertTrue(!(d.valueT(0, i) == 2.5 && d.valueT1(0, i) == 7), "a transition from e1's last row into e2");
        }
        // without the episode column the file is one episode: the pair across the boundary is there
        TransitionDataset one = TransitionIO.read(f, new LogFormat("cmd", "r", null, List.of("stamp", "episode"))
                .withSteps(null).withIgnored(List.of("stamp", "episode")));
        assertEquals(4, one.size());
        assertEquals(2.5, one.valueT(0, 2));
        assertEquals(7.0, one.valueT1(0, 2));
        assertEquals(2, one.action(2)); // e1's last row starts a transition now: its action and reward are read
        assertEquals(2.0, one.reward(2));
        assertEquals(List.of("go", "stop", "jump"), one.schema().actions());
    }

    /** The reader's pairs are the transitions of the same pairs written as a transition log, schema and all. */
    @Test
    void givesTheDataSetOfTheSamePairsReadAsTransitions() throws IOException {
        TransitionDataset steps = TransitionIO.read(file("steps.csv", STEPS), FORMAT);
        TransitionDataset pairs = TransitionIO.read(file("pairs.csv", "x_t,b_t,cmd,x_t1,b_t1,r\n"
                + "0.5,lo,go,1.5,hi,0\n1.5,hi,stop,2.5,lo,1\n7,hi,stop,8,mid,5\n"), new LogFormat("cmd", "r", null, List.of()));
        assertEquals(pairs.schema(), steps.schema());
        for (int v = 0; v < 2; v++) {
            assertArrayEquals(pairs.columnT(v), steps.columnT(v));
            assertArrayEquals(pairs.columnT1(v), steps.columnT1(v));
        }
        assertArrayEquals(pairs.actions(), steps.actions());
        assertArrayEquals(pairs.rewards(), steps.rewards());
    }

    @Test
    void skipIncompleteSkipsTheTransitionsThatNeedAMissingValueAndJoinsNoRows() throws IOException {
        String log = "episode,x,cmd,r\n"
                + "a,1,go,0\n"
                + "a,,go,0\n"      // its state is missing: no transition into it or out of it
                + "a,3,go,0\n"
                + "a,4,NaN,0\n"    // its action is missing: no transition out of it, the one into it stays
                + "a,5,go,?\n";    // the last row: its reward is read by no transition
        Path f = file("holes.csv", log);
        LogFormat lf = new LogFormat("cmd", "r", null, List.of()).withSteps("episode");
        assertTrue(error(f, lf).contains(":3: column 'x': missing value"), error(f, lf));
        List<String> notes = new ArrayList<>();
        TransitionDataset d = TransitionIO.read(f, lf.withSkipIncomplete(true), notes::add);
        assertArrayEquals(new double[] {3}, d.columnT(0));
        assertArrayEquals(new double[] {4}, d.columnT1(0));
        assertEquals(List.of("skipped 3 of 4 transitions for a missing value (--skip-incomplete), the first at line 3"),
                notes);
    }

    @Test
    void aValueIsRefusedAtTheLineOfItsOwnRowUnderItsColumnsName() throws IOException {
        // row 2 starts its episode, so its x is first read when it is paired with row 3
        LogFormat lf = new LogFormat("cmd", "r", null, List.of()).withSteps("episode");
        String m = error(file("bad.csv", "episode,x,cmd,r\na,1,go,0x1p2\na,2,go,0\n"), lf);
        assertTrue(m.contains("bad.csv:2: column 'r': '0x1p2' is not a number"), m);
        m = error(file("word.csv", "episode,x,cmd,r\na,1,go,0\na,2,go,0\nb,1,go,0\nb,far,go,0\n"), lf);
        assertTrue(m.contains("word.csv:5: column 'x' holds 'far', not a number, while its values in the rows that "
                + "start a transition are all numbers"), m);
    }

    @Test
    void aMissingEpisodeColumnIsNamedWithTheColumnsThereAre() throws IOException {
        String m = error(file("steps.csv", STEPS), FORMAT.withSteps("run"));
        assertTrue(m.contains("steps.csv:1: --steps: no column named 'run' for the episode (the columns are stamp, "
                + "episode, x, b, cmd, r; name it with --episode-col"), m);
    }

    @Test
    void anEpisodeOfOneRowIsRefusedAtItsLine() throws IOException {
        String m = error(file("one.csv", "episode,x,cmd,r\na,1,go,0\na,2,go,0\nb,3,go,0\nc,4,go,0\nc,5,go,0\n"),
                new LogFormat("cmd", "r", null, List.of()).withSteps("episode"));
        assertTrue(m.contains("one.csv:4: column 'episode': episode 'b' has one row"), m);
        // a time stamp taken for the episode: every episode one row, told at the first
        m = error(file("steps.csv", STEPS), new LogFormat("cmd", "r", null, List.of("episode")).withSteps("stamp"));
        assertTrue(m.contains("steps.csv:2: column 'stamp': episode '1' has one row") && m.contains("time stamp"), m);
        m = error(file("lone.csv", "x,cmd,r\n1,go,0\n"), new LogFormat("cmd", "r", null, List.of()).withSteps(null));
        assertTrue(m.contains("lone.csv:2: --steps: the log holds one step row"), m);
    }

    @Test
    void anEpisodeThatStartsAgainAfterAnotherIsRefused() throws IOException {
        String m = error(file("mixed.csv", "episode,x,cmd,r\na,1,go,0\na,2,go,0\nb,3,go,0\nb,4,go,0\na,5,go,0\na,6,go,0\n"),
                new LogFormat("cmd", "r", null, List.of()).withSteps("episode"));
        assertTrue(m.contains("mixed.csv:6: column 'episode': episode 'a' starts again here after its rows ended at "
                + "line 3"), m);
    }

    @Test
    void aRowWithoutItsEpisodeIsRefusedEvenWhenSkippingIncompleteRows() throws IOException {
        String m = error(file("noep.csv", "episode,x,cmd,r\na,1,go,0\n,2,go,0\n"),
                new LogFormat("cmd", "r", null, List.of()).withSteps("episode").withSkipIncomplete(true));
        assertTrue(m.contains("noep.csv:3: column 'episode': missing episode"), m);
    }

    @Test
    void stepsIsCsvOnly() throws IOException {
        Path f = file("log.arff", "@relation r\n@attribute x numeric\n@attribute cmd {go}\n@attribute r numeric\n"
                + "@data\n1,go,0\n2,go,0\n");
        String m = error(f, new LogFormat("cmd", "r", null, List.of()).withSteps(null));
        assertTrue(m.contains("--steps reads a CSV log"), m);
    }

    @Test
    void aLogOfTransitionsReadWithStepsSaysSo() throws IOException {
        String m = error(file("pairs.csv", "x_t,cmd,x_t1,r\n1,go,2,0\n2,go,3,0\n"),
                new LogFormat("cmd", "r", null, List.of()).withSteps(null));
        assertTrue(m.contains("pairs.csv:1: --steps: the columns 'x_t' and 'x_t1' are a state variable at t and t+1"),
                m);
    }

    @Test
    void aLogOfStepsReadWithoutStepsSaysSo() throws IOException {
        String m = error(file("steps.csv", STEPS), new LogFormat("cmd", "r", null, List.of("stamp")));
        assertTrue(m.contains("one row per time step? Read it with --steps"), m);
    }
}
