package io.github.qualmdp.learn;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.TransitionSchema;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.qtree.Discretizer;
import io.github.qualmdp.qtree.QTree;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import java.util.stream.IntStream;

import org.junit.jupiter.api.Test;

/** The learning inputs' checks and size limits refuse before the work, naming what to change. */
class LimitsTest {
    static final List<String> ACTIONS = List.of("right", "left");
    static final TransitionSchema SCHEMA = new TransitionSchema(List.of(StateVariable.numeric("x"),
            StateVariable.numeric("y"), StateVariable.numeric("z"), StateVariable.nominal("b", List.of("u", "v"))),
            ACTIONS);

    static String refused(List<String> rewardVars, int classes, List<String> specs, Limits limits) {
        List<Discretizer.Spec> ds = specs.stream().map(Discretizer::parse).toList();
        InvalidInputException e = assertThrows(InvalidInputException.class,
                () -> Learner.checkInputs(SCHEMA, rewardVars, classes, ds, limits));
        return e.getMessage();
    }

    static void assertHas(String m, String... parts) {
        for (String p : parts) {
            assertTrue(m.contains(p), "'" + p + "' not in: " + m);
        }
    }

    @Test
    void discretizersMustNameANumericStateVariableOutsideTheRewardVariablesOnce() {
        List<String> xy = List.of("x", "y");
        assertHas(refused(xy, 16, List.of("foo=#3"), Limits.DEFAULTS), "--discretize foo=#3: 'foo' is not a state "
                + "variable of the log (its state variables: x, y, z, b)");
        assertHas(refused(xy, 16, List.of("b=1,2"), Limits.DEFAULTS), "'b' is nominal");
        assertHas(refused(xy, 16, List.of("x=1,2"), Limits.DEFAULTS), "'x' is a reward variable", "--reward-vars");
        assertHas(refused(List.of(), 16, List.of("z=#2"), Limits.DEFAULTS), "'z' is a reward variable");
        assertHas(refused(xy, 16, List.of("z=#2", "z=1"), Limits.DEFAULTS), "'z' is discretized twice");
        assertHas(refused(List.of("w"), 16, List.of(), Limits.DEFAULTS), "--reward-vars", "'w'");
        Learner.checkInputs(SCHEMA, xy, 16, List.of(Discretizer.parse("z=#1000")), Limits.DEFAULTS);
    }

    @Test
    void eachLimitIsNamedWithTheOptionThatRaisesIt() {
        List<String> xy = List.of("x", "y");
        assertHas(refused(xy, 16, List.of("z=#1000000"), Limits.DEFAULTS),
                "--discretize z=#1000000 asks for 1000000 bins, more than the limit of 1000", "--limit values=N");
        assertHas(refused(xy, 5000, List.of(), Limits.DEFAULTS), "--reward-classes 5000", "--limit reward-classes=N");
        assertHas(refused(xy, 16, List.of("z=#500"), Limits.DEFAULTS.with("factored-states", 999)),
                "the factors other than Q already give 1000 factored states", "--limit factored-states=N");
        List<String> many = IntStream.range(0, 1001).mapToObj(i -> "v" + i).toList();
        TransitionSchema wide = new TransitionSchema(List.of(StateVariable.numeric("x"),
                StateVariable.nominal("id", many)), ACTIONS);
        InvalidInputException e = assertThrows(InvalidInputException.class,
                () -> Learner.checkInputs(wide, List.of(), 16, List.of(), Limits.DEFAULTS));
        assertHas(e.getMessage(), "state variable 'id' has 1001 nominal values", "--limit values=N");
        Learner.checkInputs(wide, List.of(), 16, List.of(), Limits.DEFAULTS.with("values", 1001));
        assertHas(assertThrows(InvalidInputException.class, () -> Limits.DEFAULTS.with("q-states", 3)).getMessage(),
                "unknown limit 'q-states'");
        assertHas(assertThrows(InvalidInputException.class, () -> Limits.DEFAULTS.with("values", 0)).getMessage(),
                "--limit values=0");
        assertEquals(7, Limits.DEFAULTS.with("QStates", 7).qStates());
    }

    /** A log whose reward is noise: J48 grows a leaf per few rows. */
    static TransitionDataset noise(int n) {
        TransitionSchema s = new TransitionSchema(List.of(StateVariable.numeric("x"), StateVariable.numeric("y")),
                ACTIONS);
        TransitionDataset.Builder b = new TransitionDataset.Builder(s, n);
        SplittableRandom rng = new SplittableRandom(1);
        for (int i = 0; i < n; i++) {
            double x = rng.nextDouble(10);
            double y = rng.nextDouble(10);
            b.add(new double[] {x, y}, i % 2, new double[] {x, y}, rng.nextDouble());
        }
        return b.build();
    }

    @Test
    void tooManyQStatesAreRefusedBeforeK2AndAFineGridBeforeItIsBuilt() {
        TransitionDataset d = noise(2_000);
        LearnOptions o = LearnOptions.defaults(0.9).withLimits(Limits.DEFAULTS.with("qstates", 50));
        String m = assertThrows(InvalidInputException.class, () -> Learner.qualitative(d, o)).getMessage();
        assertTrue(m.startsWith("the Q-tree has ") && m.contains("more than the limit of 50 q-states")
                && m.endsWith("(--limit qstates=N raises it)"), m);
        int q = Integer.parseInt(m.substring("the Q-tree has ".length(), m.indexOf(" q-states")));
        assertTrue(q > 50, m);
        LearnedModel ok = Learner.qualitative(d, o.withLimits(Limits.DEFAULTS.with("qstates", q)));
        assertEquals(q, ok.qStates());
        m = assertThrows(InvalidInputException.class, () -> Learner.grid(d, 1e-6, o)).getMessage();
        assertHas(m, "cells, more than the limit of 50 q-states");
        // the line names a cell that fits, for a log in other units than the 0.5 m default assumes
        java.util.regex.Matcher fits = java.util.regex.Pattern.compile("; --grid-cell ([0-9.]+) fits it\\)$").matcher(m);
        assertTrue(fits.find(), m);
        double cell = Double.parseDouble(fits.group(1));
        assertEquals(cell, new java.math.BigDecimal(fits.group(1)).round(new java.math.MathContext(3)).doubleValue(), 0,
                "three significant digits: " + m);
        assertTrue(Learner.grid(d, cell, o).qStates() <= 50, m);
        assertThrows(InvalidInputException.class, () -> Learner.grid(d, cell * 0.9, o), "a tenth finer does not fit");
        m = assertThrows(InvalidInputException.class, () -> Learner.qualitative(d, LearnOptions.defaults(0.9)
                .withLimits(Limits.DEFAULTS.with("factored-states", 10)))).getMessage();
        assertHas(m, "factored states, more than the limit of 10", "--limit factored-states=N");
    }

    @Test
    void theGridCellCountIsTheBuiltGridsWithoutBuildingIt() {
        SplittableRandom rng = new SplittableRandom(9);
        for (int i = 0; i < 300; i++) {
            double lo = rng.nextDouble(-20, 20);
            double hi = lo + (i % 10 == 0 ? rng.nextInt(1, 5) : rng.nextDouble(0.01, 30));
            double cell = i % 7 == 0 ? (hi - lo) / rng.nextInt(1, 40) : rng.nextDouble(0.05, 5);
            QTree g = QTree.uniformGrid(List.of("x"), new double[] {lo}, new double[] {hi}, cell);
            assertEquals(g.size(), GridLimits.gridCells(lo, hi, cell), lo + ".." + hi + " by " + cell);
        }
        assertEquals(Long.MAX_VALUE, GridLimits.gridCells(-1e308, 1e308, 1e-300));
        List<Long> counts = new ArrayList<>();
        for (double c : new double[] {0.5, 0.1, 1e-4}) {
            counts.add(GridLimits.gridCells(0, 10, c));
        }
        assertEquals(List.of(20L, 100L, 100_000L), counts);
    }
}
