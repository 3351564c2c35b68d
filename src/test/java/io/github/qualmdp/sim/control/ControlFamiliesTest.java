package io.github.qualmdp.sim.control;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.sim.DynamicSystem.Variable;
import io.github.qualmdp.sim.Explorer;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

class ControlFamiliesTest {
    static List<String> families() {
        return ControlFamilies.names();
    }

    @Test
    void theFourFamiliesByName() {
        assertEquals(List.of("pendulum", "mountain-car", "double-integrator", "cart-pole"), ControlFamilies.names());
        assertEquals("pendulum-17", ControlFamilies.system("pendulum", 17).name());
        assertEquals("cart-pole-3", ControlFamilies.system("cart-pole", 3).name());
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> ControlFamilies.system("acrobot", 1));
        assertTrue(e.getMessage().contains("acrobot") && e.getMessage().contains("mountain-car"), e.getMessage());
    }

    @ParameterizedTest
    @MethodSource("families")
    void schemaNamesTheVariablesAndActions(String family) {
        ControlSystem s = ControlFamilies.system(family, 1);
        Map<String, List<String>> vars = Map.of("pendulum", List.of("theta", "theta_dot"),
                "mountain-car", List.of("position", "velocity"),
                "double-integrator", List.of("position", "velocity"),
                "cart-pole", List.of("x", "x_dot", "theta", "theta_dot"));
        Map<String, List<String>> actions = Map.of("pendulum", List.of("left", "none", "right"),
                "mountain-car", List.of("left", "none", "right"),
                "double-integrator", List.of("push-left", "none", "push-right"),
                "cart-pole", List.of("left", "right"));
        assertEquals(vars.get(family), s.variables().stream().map(Variable::name).toList());
        assertEquals(vars.get(family), s.schema().variables().stream().map(v -> v.name()).toList());
        assertTrue(s.schema().variables().stream().allMatch(v -> v.isNumeric()));
        assertEquals(actions.get(family), s.schema().actions());
        assertTrue(s.name().matches("[a-z-]+-1"), s.name());
    }

    @ParameterizedTest
    @MethodSource("families")
    void aSeedGivesOneSystemAndOneTrajectory(String family) {
        ControlSystem a = ControlFamilies.system(family, 42);
        ControlSystem b = ControlFamilies.system(family, 42);
        assertEquals(a.parameters(), b.parameters());
        assertArrayEquals(trajectory(a, 9), trajectory(b, 9));
        assertNotEquals(a.parameters(), ControlFamilies.system(family, 43).parameters());
        for (long seed = 1; seed < 200; seed++) {
            assertNotEquals(ControlFamilies.system(family, seed).parameters(),
                    ControlFamilies.system(family, seed + 1).parameters());
        }
        assertFalse(Arrays.equals(trajectory(a, 9), trajectory(a, 10)), "the noise changes the trajectory");
    }

    /** 300 steps of random actions from a start, flattened. */
    private static double[] trajectory(ControlSystem s, long seed) {
        SplittableRandom rng = new SplittableRandom(seed);
        int d = s.dimensions();
        double[] out = new double[300 * d];
        double[] state = new double[d];
        double[] next = new double[d];
        s.start(rng, state);
        for (int i = 0; i < 300; i++) {
            s.step(state, rng.nextInt(s.schema().actions().size()), rng, next);
            System.arraycopy(next, 0, out, i * d, d);
            state = next.clone();
        }
        return out;
    }

    @ParameterizedTest
    @MethodSource("families")
    void parametersStayInTheDocumentedRanges(String family) {
        Map<String, double[]> ranges = DocumentedRanges.of(family);
        for (long seed = 1; seed <= 200; seed++) {
            ControlSystem s = ControlFamilies.system(family, seed);
            assertEquals(ranges.keySet(), s.parameters().keySet());
            for (var e : s.parameters().entrySet()) {
                double[] r = ranges.get(e.getKey());
                assertTrue(e.getValue() >= r[0] && e.getValue() <= r[1],
                        s.name() + ": " + e.getKey() + " = " + e.getValue() + " outside " + Arrays.toString(r));
            }
            DocumentedRanges.checkDerived(s);
            assertTrue(s.discount() > 0.97 && s.discount() < 0.995, s.name() + " discount " + s.discount());
            int[] cells = s.oracleCells();
            assertEquals(s.dimensions(), cells.length);
            assertTrue(Arrays.stream(cells).asLongStream().reduce(1, (x, y) -> x * y) <= 1_200_000);
            assertTrue(Arrays.stream(cells).allMatch(n -> n >= 15 && n % 2 == 1), Arrays.toString(cells));
            assertTrue(s.episodeLength() >= 100 && s.episodeLength() <= 500, s.name() + " " + s.episodeLength());
        }
    }

    @ParameterizedTest
    @MethodSource("families")
    void statesStayWithinTheirBounds(String family) {
        for (long seed = 1; seed <= 10; seed++) {
            ControlSystem s = ControlFamilies.system(family, seed);
            SplittableRandom rng = new SplittableRandom(seed);
            double[] state = new double[s.dimensions()];
            double[] next = new double[s.dimensions()];
            for (int i = 0; i < 20_000; i++) {
                if (i % s.episodeLength() == 0 || s.terminal(state)) {
                    s.start(rng, state);
                    assertWithin(s, state);
                }
                s.step(state, rng.nextInt(s.schema().actions().size()), rng, next);
                assertWithin(s, next);
                state = next.clone();
            }
        }
    }

    private static void assertWithin(ControlSystem s, double[] state) {
        for (int i = 0; i < state.length; i++) {
            Variable v = s.variables().get(i);
            boolean ok = state[i] >= v.lo() && (v.periodic() ? state[i] < v.hi() : state[i] <= v.hi());
            assertTrue(ok, s.name() + ": " + v.name() + " = " + state[i]);
        }
    }

    @ParameterizedTest
    @MethodSource("families")
    void everyStepDrawsTheSameWhateverTheState(String family) {
        ControlSystem s = ControlFamilies.system(family, 5);
        SplittableRandom states = new SplittableRandom(5);
        double[] first = new double[s.dimensions()];
        double[] next = new double[s.dimensions()];
        int terminal = 0;
        for (int i = 0; i < 200; i++) {
            double[] state = new double[s.dimensions()];
            for (int k = 0; k < state.length; k++) {
                Variable v = s.variables().get(k);
                state[k] = v.fold(v.lo() + states.nextDouble() * v.range());
            }
            if (i == 0) {
                first = state;
            }
            terminal += s.terminal(state) ? 1 : 0;
            SplittableRandom r1 = new SplittableRandom(99);
            SplittableRandom r2 = new SplittableRandom(99);
            s.step(first, 0, r1, next);
            s.step(state, i % s.schema().actions().size(), r2, next);
            assertEquals(r1.nextLong(), r2.nextLong(), "step from " + Arrays.toString(state));
        }
        assertEquals(s.hasTerminalStates(), terminal > 0, terminal + " terminal states among those stepped from");
        SplittableRandom r = new SplittableRandom(99);
        s.step(first, 0, r, next);
        SplittableRandom uniforms = new SplittableRandom(99);
        for (int k = 0; k < 2 * s.noiseCount(); k++) {
            uniforms.nextDouble();
        }
        assertEquals(uniforms.nextLong(), r.nextLong(), "a step draws two uniforms per normal");
    }

    @ParameterizedTest
    @MethodSource("families")
    void randomExplorationGivesTheRows(String family) {
        ControlSystem s = ControlFamilies.system(family, 1);
        TransitionDataset d = Explorer.explore(s, 2000, s.episodeLength(), 1L, null);
        assertEquals(2000, d.size());
        assertEquals(s.schema(), d.schema());
        List<String> names = s.variables().stream().map(Variable::name).toList();
        List<String> expected = new ArrayList<>();
        names.forEach(n -> expected.add(n + "_t"));
        expected.add("action");
        names.forEach(n -> expected.add(n + "_t1"));
        expected.add("reward");
        assertEquals(expected, d.schema().attributeNames());
        for (int a = 0; a < s.schema().actions().size(); a++) {
            int action = a;
            long count = Arrays.stream(d.actions()).filter(x -> x == action).count();
            assertTrue(count > 2000 / 4 / s.schema().actions().size(), "action " + action + ": " + count + " rows");
        }
    }
}
