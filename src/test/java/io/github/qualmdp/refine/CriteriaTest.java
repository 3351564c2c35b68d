package io.github.qualmdp.refine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.motion.MotionPrior;
import io.github.qualmdp.motion.OccupancyMap;
import io.github.qualmdp.qtree.Box;
import io.github.qualmdp.qtree.QState;
import io.github.qualmdp.qtree.QTree;
import io.github.qualmdp.scenario.Area;
import io.github.qualmdp.scenario.Exploration;
import io.github.qualmdp.scenario.Noise;
import io.github.qualmdp.scenario.Point;
import io.github.qualmdp.scenario.Rect;
import io.github.qualmdp.scenario.Region;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Shape;
import io.github.qualmdp.sim.Explorer;
import io.github.qualmdp.sim.World;

import java.util.List;
import java.util.Set;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

/**
 * Each criterion alone on a tiny world where the place of its split is known; each assertion
 * fails for a criterion that splits elsewhere.
 */
class CriteriaTest {
    private static final Box DOMAIN = Box.domain(new double[] {0, 0}, new double[] {10, 10});

    private static Scenario world(String name, List<Region> regions, List<Shape> obstacles) {
        return new Scenario(name, "", new Area(0, 10, 0, 10), 0.5, new Noise(0.1, 0.05), new Point(0.25, 0.25), 0,
                regions, obstacles, true, 0.9, new Exploration(12_000, 40, 3));
    }

    private record Run(TransitionDataset data, LearnedModel base) {
    }

    private static Run learn(Scenario s) {
        TransitionDataset d = Explorer.explore(new World(s), s.exploration().transitions(), 40, 3L, x -> { });
        return new Run(d, Learner.qualitative(d, LearnOptions.defaults(s.discount()).withDomain(DOMAIN)));
    }

    /** Goals along both ends of the area, x <= 1 and x >= 9. */
    private static Run ends() {
        return learn(world("ends", List.of(new Region("left", new Rect(0, 1, 0, 10), 10),
                new Region("right", new Rect(9, 10, 0, 10), 10)), List.of()));
    }

    /** A goal along the right edge, x >= 9. */
    private static Run rightGoal() {
        return learn(world("right", List.of(new Region("right", new Rect(9, 10, 0, 10), 10)), List.of()));
    }

    /** The reference that the default refinement of {@code r} reads. */
    private static ReferenceValues reference(Run r, Samples smp) {
        return ReferenceValues.learn(r.data(), RefineOptions.defaults().referenceCell(r.data().size(), smp.step(), 100),
                r.base().options());
    }

    private static Refinement alone(Run r, Criterion c, int budget) {
        Refinement out = Refiner.refine(r.base(), r.data(), RefineOptions.defaults().withCriteria(Set.of(c))
                .withMaxQStates(budget));
        assertFalse(out.splits().isEmpty(), c + " made no split");
        assertTrue(out.splits().stream().allMatch(s -> s.criterion() == c), c + ": " + out.splits());
        Tiling.assertTiles(out.model().abstraction().qtree(), new SplittableRandom(1));
        return out;
    }

    @Test
    void rewardSizeHalvesTheGoalAndNothingElse() {
        Run r = learn(world("goal", List.of(new Region("goal", new Rect(4, 6.5, 4, 6.5), 10)), List.of()));
        Refinement out = alone(r, Criterion.REWARD_SIZE, 64);
        for (Split s : out.splits()) {
            assertTrue(s.threshold() > 4 && s.threshold() < 6.5, "a goal halving inside the goal: " + s);
        }
        for (QState q : out.model().abstraction().qtree().states()) {
            if (q.reward() > 5) {
                Box b = q.box();
                assertTrue(b.hi(0) - b.lo(0) <= 0.75 + 1e-9 && b.hi(1) - b.lo(1) <= 0.75 + 1e-9, "goal box " + q);
            }
        }
    }

    @Test
    void sizeCapLeavesNoSideWiderThanTheCap() {
        Run r = learn(world("open", List.of(new Region("goal", new Rect(8, 10, 8, 10), 10)), List.of()));
        Refinement out = alone(r, Criterion.SIZE_CAP, 200);
        for (QState q : out.model().abstraction().qtree().states()) {
            Box b = q.box();
            assertTrue(b.hi(0) - b.lo(0) <= 1.5 + 1e-9 && b.hi(1) - b.lo(1) <= 1.5 + 1e-9, q.toString());
        }
    }

    /** A wall along x = 4.9..5.1 from y = 0 to 7 (a gap above it): its face splits lie in the obstacle. */
    @Test
    void wallSplitsLieOnTheWallOrAtItsEnd() {
        Run r = learn(world("wall", List.of(new Region("goal", new Rect(8, 10, 0, 2), 10)),
                List.of(new Rect(4.9, 5.1, 0, 7))));
        Refinement out = alone(r, Criterion.WALL, 64);
        boolean face = false;
        for (Split s : out.splits()) {
            if (s.variable().equals("x")) {
                assertTrue(s.threshold() > 4.4 && s.threshold() < 5.6, "an x split near the wall: " + s);
                face |= s.threshold() >= 4.9 && s.threshold() <= 5.1;
            } else {
                assertTrue(Math.abs(s.threshold() - 7) < 0.75, "a y split at the wall's end: " + s);
            }
        }
        assertTrue(face, "a face moved into the obstacle: " + out.splits());
    }

    /** Blocked moves happen only in front of the wall (and where the area's edge clips a move). */
    @Test
    void blockedSplitsLieWithinAStepOfTheWallOrTheEdge() {
        Run r = learn(world("wall", List.of(new Region("goal", new Rect(8, 10, 0, 2), 10)),
                List.of(new Rect(4.9, 5.1, 0, 7))));
        Refinement out = alone(r, Criterion.BLOCKED, 12);
        for (Split s : out.splits()) {
            double t = s.threshold();
            boolean nearWall = s.variable().equals("x") ? t > 4.3 && t < 5.7 : Math.abs(t - 7) < 0.7;
            boolean nearEdge = t < 0.6 || t > 9.4;
            assertTrue(nearWall || nearEdge, "a blocked split in the open: " + s);
        }
    }

    /** A goal strip along x <= 1: samples within a step of it enter it, the others do not. */
    @Test
    void valueSplitsAStepFromTheGoal() {
        Run r = learn(world("strip", List.of(new Region("goal", new Rect(0, 1, 0, 10), 10)), List.of()));
        Refinement out = alone(r, Criterion.VALUE, r.base().qStates() + 1);
        Split s = out.splits().get(0);
        assertTrue(s.variable().equals("x") && s.threshold() > 1.2 && s.threshold() < 1.8, s.toString());
    }

    /**
     * Goals at both ends: under the first solution the samples by the left goal prefer {@code left}
     * and the others do not; the policy split separates two sides whose best actions (mean one-step
     * lookahead per action) differ.
     */
    @Test
    void policySplitsWhereTheSidesPreferDifferentActions() {
        Run r = ends();
        Refinement out = alone(r, Criterion.POLICY, r.base().qStates() + 1);
        Split s = out.splits().get(0);
        var qt = r.base().abstraction().qtree();
        Samples smp = new Samples(r.data(), qt);
        double[] y = Lookahead.targets(r.base(), smp);
        int state = qt.states().stream().filter(q -> q.name().equals(s.state())).findFirst().orElseThrow().id();
        int v = qt.variables().indexOf(s.variable());
        double[][] sum = new double[2][smp.actionCount];
        int[][] n = new int[2][smp.actionCount];
        for (int row : Round.of(qt, r.base(), smp, 1, 0).rows(state)) {
            int side = smp.t[v][row] <= s.threshold() ? 0 : 1;
            sum[side][smp.action[row]] += y[row];
            n[side][smp.action[row]]++;
        }
        int[] best = new int[2];
        for (int side = 0; side < 2; side++) {
            for (int a = 1; a < smp.actionCount; a++) {
                if (sum[side][a] / n[side][a] > sum[side][best[side]] / n[side][best[side]]) {
                    best[side] = a;
                }
            }
        }
        assertTrue(best[0] != best[1], "the sides of " + s + " prefer actions " + best[0] + " and " + best[1]);
    }

    /**
     * A goal in a corner: V changes fastest next to it, so the first halving is of a box that
     * shares a face with the goal's, at the middle of that box's longest side.
     */
    @Test
    void gradientFirstHalvesABoxNextToTheGoal() {
        Run r = learn(world("corner", List.of(new Region("goal", new Rect(8, 10, 8, 10), 10)), List.of()));
        Refinement out = alone(r, Criterion.GRADIENT, r.base().qStates() + 1);
        Split first = out.splits().get(0);
        var base = r.base().abstraction().qtree();
        Box b = base.states().stream().filter(q -> q.name().equals(first.state())).findFirst().orElseThrow().box();
        int v = Thresholds.longestSide(b);
        assertTrue(base.variables().get(v).equals(first.variable())
                && Math.abs(first.threshold() - (b.lo(v) + b.hi(v)) / 2) < 1e-12, "a halving: " + first + " of " + b);
        boolean nextToGoal = base.states().stream().anyMatch(q -> q.reward() > 5 && Gradient.adjacent(b, q.box()));
        assertTrue(nextToGoal, "the halved box " + b + " touches the goal");
    }

    /**
     * Goals at both ends: a finer model goes left on the left half and right on the right, so the
     * split that keeps most of its policy halves the middle q-state near x = 5.
     */
    @Test
    void referenceSplitsWhereTheFinerModelsPolicyTurns() {
        Run r = ends();
        Refinement out = alone(r, Criterion.REFERENCE, r.base().qStates() + 1);
        Split s = out.splits().get(0);
        assertTrue(s.variable().equals("x") && s.threshold() > 4 && s.threshold() < 6, s.toString());
    }

    /**
     * Goals at both ends: the base model takes one action in the middle q-state, which the finer
     * reference's values say is wrong on one half; the first regret split is of the q-state whose
     * samples lose most under the base policy by the reference's Q-values (each sample's loss
     * weighed by the base policy's own occupancy of its state in the reference's MDP), and it halves the
     * middle near x = 5 where the reference's policy turns.
     */
    @Test
    void regretSplitsTheQStateWhereTheModelsOwnPolicyLosesMost() {
        Run r = ends();
        Refinement out = alone(r, Criterion.REGRET, r.base().qStates() + 1);
        Split s = out.splits().get(0);
        assertTrue(s.variable().equals("x") && s.threshold() > 4 && s.threshold() < 6, s.toString());
        var qt = r.base().abstraction().qtree();
        Samples smp = new Samples(r.data(), qt);
        ReferenceValues ref = reference(r, smp);
        double[] regret = new double[qt.size()];
        double[] state = new double[smp.schemaSize];
        int[] at = smp.statesAtT(qt);
        int[] act = new int[at.length];
        for (int row = 0; row < at.length; row++) {
            smp.stateT(row, state);
            act[row] = ref.actions().indexOf(r.base().policy().actionNames().get(r.base().policy().act(state)));
        }
        double[] w = ref.weightsUnder(act);
        for (int row = 0; row < at.length; row++) {
            regret[at[row]] += w[row] * (ref.value(row) - ref.q(row, act[row]));
        }
        int worst = 0;
        for (int q = 1; q < regret.length; q++) {
            if (regret[q] > regret[worst]) {
                worst = q;
            }
        }
        assertTrue(regret[worst] > 0, "the base policy loses nothing by the reference");
        assertEquals(qt.state(worst).name(), s.state(), "regrets " + java.util.Arrays.toString(regret));
    }

    /**
     * A goal along the right edge (x >= 9): the reference's policy walks every start to it and
     * stays, so its occupancy, relative to where the samples lie, is high in the goal and low along
     * the far edge, which only the starts there visit; the weights average 1 over the samples.
     */
    @Test
    void aSampleWeighsAsMuchAsTheReferencePolicyVisitsItsState() {
        Run r = rightGoal();
        Samples smp = new Samples(r.data(), r.base().abstraction().qtree());
        ReferenceValues ref = reference(r, smp);
        double sum = 0;
        double goal = 0;
        int inGoal = 0;
        double far = 0;
        int atFar = 0;
        for (int row = 0; row < ref.size(); row++) {
            double w = ref.weight(row);
            assertTrue(w > 0, "row " + row + " weighs " + w);
            sum += w;
            if (smp.t[0][row] > 9.25) {
                goal += w;
                inGoal++;
            } else if (smp.t[0][row] < 0.75) {
                far += w;
                atFar++;
            }
        }
        assertEquals(1, sum / ref.size(), 1e-9);
        assertTrue(goal / inGoal > 2, "mean weight in the goal " + goal / inGoal);
        assertTrue(far / atFar < 0.5, "mean weight along the far edge " + far / atFar);
    }

    /**
     * The same world under a policy that walks every state left: the mass ends against the left
     * edge and stays there (a move into the edge does not move the robot), so the rows there weigh
     * more than twice the mean and several times what they weigh under the reference's own policy,
     * which walks away from them to the goal (a state of the edge that no row lies in, a bound
     * sensor's value the data never showed there, takes its cell's action and keeps the mass); the
     * goal's rows, which the policy leaves at once, weigh less than under the reference. The weights still average 1, and a policy for another number of rows is refused.
     */
    @Test
    void underAPolicyThatKeepsTheRobotAgainstAnEdgeTheEdgesRowsWeighMost() {
        Run r = rightGoal();
        Samples smp = new Samples(r.data(), r.base().abstraction().qtree());
        ReferenceValues ref = reference(r, smp);
        int[] act = new int[ref.size()];
        java.util.Arrays.fill(act, ref.actions().indexOf("left"));
        double[] w = ref.weightsUnder(act);
        double sum = 0;
        double[] edge = new double[2];
        double[] goal = new double[2];
        int atEdge = 0;
        int inGoal = 0;
        for (int row = 0; row < ref.size(); row++) {
            sum += w[row];
            if (smp.t[0][row] < 0.5) {
                edge[0] += w[row];
                edge[1] += ref.weight(row);
                atEdge++;
            } else if (smp.t[0][row] > 9.25) {
                goal[0] += w[row];
                goal[1] += ref.weight(row);
                inGoal++;
            }
        }
        assertEquals(1, sum / ref.size(), 1e-9);
        assertTrue(atEdge > 0 && inGoal > 0);
        assertTrue(edge[0] / atEdge > Math.max(2, 5 * edge[1] / atEdge),
                "mean weight along the left edge " + edge[0] / atEdge + ", under the reference " + edge[1] / atEdge);
        assertTrue(goal[0] / inGoal < goal[1] / inGoal / 2,
                "mean weight in the goal " + goal[0] / inGoal + ", under the reference " + goal[1] / inGoal);
        assertThrows(IllegalArgumentException.class, () -> ref.weightsUnder(new int[ref.size() - 1]));
    }

    /**
     * One goal along the left edge (x <= 1): the reference's values fall with the distance to it,
     * so the first spread split is of the base q-state whose samples' values spread most, at the
     * threshold where their squared error about each side's mean falls most: recomputed here from
     * the reference's values by trying every threshold between consecutive sample positions.
     */
    @Test
    void spreadSplitsTheQStateWhoseReferenceValuesSpreadMostWhereTheirErrorFallsMost() {
        Run r = learn(world("left", List.of(new Region("left", new Rect(0, 1, 0, 10), 10)), List.of()));
        Refinement out = alone(r, Criterion.SPREAD, r.base().qStates() + 1);
        Split s = out.splits().get(0);
        var qt = r.base().abstraction().qtree();
        Samples smp = new Samples(r.data(), qt);
        ReferenceValues ref = reference(r, smp);
        int[] at = smp.statesAtT(qt);
        double bestGain = 0;
        String bestState = null;
        double bestThreshold = Double.NaN;
        for (int q = 0; q < qt.size(); q++) {
            final int id = q;
            int[] rows = java.util.stream.IntStream.range(0, at.length).filter(i -> at[i] == id).toArray();
            double sum = 0;
            for (int row : rows) {
                sum += ref.value(row);
            }
            Integer[] byX = java.util.Arrays.stream(rows).boxed().toArray(Integer[]::new);
            java.util.Arrays.sort(byX, java.util.Comparator.comparingDouble(row -> smp.t[0][row]));
            double left = 0;
            for (int k = 1; k < byX.length; k++) {
                left += ref.value(byX[k - 1]);
                double x0 = smp.t[0][byX[k - 1]];
                double x1 = smp.t[0][byX[k]];
                double t = (x0 + x1) / 2;
                Box b = qt.state(q).box();
                if (x1 == x0 || k < ReferenceValues.MIN_SAMPLES || byX.length - k < ReferenceValues.MIN_SAMPLES
                        || t - b.lo(0) < 0.25 || b.hi(0) - t < 0.25) {
                    continue;
                }
                double gain = left * left / k + (sum - left) * (sum - left) / (byX.length - k)
                        - sum * sum / byX.length;
                if (gain > bestGain) {
                    bestGain = gain;
                    bestState = qt.state(q).name();
                    bestThreshold = t;
                }
            }
        }
        assertEquals("x", s.variable(), s.toString());
        assertEquals(bestState, s.state(), s.toString());
        assertEquals(bestThreshold, s.threshold(), 0.05, s.toString());
        assertTrue(s.threshold() > 1 && s.threshold() < 6, "the values fall fastest near the goal: " + s);
    }

    /**
     * A wall across the whole area at x = 4.9..5.1: the base q-state that holds both sides has no
     * sample inside the wall, and the gap split lies in it; in the open world nothing is split.
     */
    @Test
    void gapSplitsABoxAtTheObstacleItHoldsAndNothingInTheOpen() {
        Run r = learn(world("across", List.of(new Region("goal", new Rect(8, 10, 8, 10), 10)),
                List.of(new Rect(4.9, 5.1, 0, 10))));
        Refinement out = alone(r, Criterion.GAP, 64);
        for (Split s : out.splits()) {
            assertTrue(s.variable().equals("x") && s.threshold() > 4.9 && s.threshold() < 5.1, "in the wall: " + s);
        }
        for (QState q : out.model().abstraction().qtree().states()) {
            assertFalse(q.box().lo(0) < 4.9 && q.box().hi(0) > 5.1, q + " holds both sides of the wall");
        }
        Run open = learn(world("open", List.of(new Region("goal", new Rect(8, 10, 8, 10), 10)), List.of()));
        Refinement none = Refiner.refine(open.base(), open.data(),
                RefineOptions.defaults().withCriteria(Set.of(Criterion.GAP)).withMaxQStates(64));
        assertTrue(none.splits().isEmpty(), "splits in the open: " + none.splits());
    }

    /**
     * The same wall across the whole area: every obstacle split lies in the wall, within a cell of
     * the occupancy map, and leaves no box across it; in the open world the map shows no obstacle
     * and nothing is split.
     */
    @Test
    void obstacleSplitsABoxWhereTheMapsObstacleCrossesItAndNothingInTheOpen() {
        Run r = learn(world("across", List.of(new Region("goal", new Rect(8, 10, 8, 10), 10)),
                List.of(new Rect(4.9, 5.1, 0, 10))));
        Refinement out = alone(r, Criterion.OBSTACLE, 64);
        double cell = OccupancyMap.of(DOMAIN, new double[][] {r.data().columnT(0), r.data().columnT(1)},
                new double[][] {r.data().columnT1(0), r.data().columnT1(1)}, actions(r.data()),
                MotionPrior.defaults().visitsPerCell(), MotionPrior.defaults().cellSteps()).cell();
        for (Split s : out.splits()) {
            assertTrue(s.variable().equals("x") && s.threshold() > 4.9 - cell && s.threshold() < 5.1 + cell,
                    "in the wall: " + s);
        }
        for (QState q : out.model().abstraction().qtree().states()) {
            assertFalse(q.box().lo(0) < 4.9 - cell && q.box().hi(0) > 5.1 + cell, q + " holds both sides of the wall");
        }
        Run open = learn(world("open", List.of(new Region("goal", new Rect(8, 10, 8, 10), 10)), List.of()));
        Refinement none = Refiner.refine(open.base(), open.data(),
                RefineOptions.defaults().withCriteria(Set.of(Criterion.OBSTACLE)).withMaxQStates(64));
        assertTrue(none.splits().isEmpty(), "splits in the open: " + none.splits());
    }

    private static int[] actions(TransitionDataset d) {
        int[] a = new int[d.size()];
        for (int r = 0; r < a.length; r++) {
            a[r] = d.action(r);
        }
        return a;
    }

    /**
     * A goal inside a U that opens upwards (u-trap's obstacles): no q-state keeps samples from the
     * U's inside and from below its bottom wall, where a move between them is always blocked. The
     * base tree's boxes join the two around the U's arms (an L-shaped free space that leaves no
     * band across the whole box), so this needs the gap after a cut.
     */
    @Test
    void gapSeparatesTheInsideOfAUFromTheStripBelowIt() {
        Run r = learn(world("u", List.of(new Region("goal", new Rect(4.2, 5.8, 3.4, 5.0), 10)),
                List.of(new Rect(3.3, 3.5, 2.5, 7.0), new Rect(6.5, 6.7, 2.5, 7.0), new Rect(3.3, 6.7, 2.5, 2.7))));
        Refinement out = alone(r, Criterion.GAP, 64);
        QTree qt = out.model().abstraction().qtree();
        boolean[][] holds = new boolean[qt.size()][2];
        double[] x = r.data().columnT(0);
        double[] y = r.data().columnT(1);
        for (int i = 0; i < x.length; i++) {
            boolean inside = x[i] > 3.5 && x[i] < 6.5 && y[i] > 2.7 && y[i] < 7.0;
            boolean below = x[i] > 3.3 && x[i] < 6.7 && y[i] < 2.5;
            if (inside || below) {
                holds[qt.lookup(new double[] {x[i], y[i]})][inside ? 1 : 0] = true;
            }
        }
        for (int q = 0; q < qt.size(); q++) {
            assertFalse(holds[q][0] && holds[q][1], qt.state(q) + " holds the U's inside and the strip below it");
        }
    }
}
