package io.github.qualmdp.scenario;

import io.github.qualmdp.files.InvalidInputException;

import java.util.Locale;

/**
 * Whether a scenario can be scored at all, checked before a run or an evaluation starts: the
 * normalized score (J − J_random) / (J_oracle − J_random) is 0 / 0 when every policy earns the same,
 * and an oracle of cells coarser than a move cannot tell apart positions a move apart. A
 * degenerate scenario (no regions, a constant reward, every goal under an obstacle, an oracle
 * coarser than a step), one of more shapes than the geometry is scanned for in reasonable time
 * and one of rewards whose sums overflow are refused, naming why, instead of running for minutes or printing {@code NaN}.
 */
public final class Scorable {
    /** The most regions and obstacles together, by default: the simulator and the oracle scan them all per move. */
    public static final int DEFAULT_MAX_SHAPES = 1_000;
    /**
     * The most obstacles, by default: the oracle checks every sampled move near one against all of
     * them (999 small ones took two minutes on two cores, 100 about 12 s).
     */
    public static final int DEFAULT_MAX_OBSTACLES = 50;
    /** Most sample points per side of the reward check. */
    static final int SAMPLES = 400;

    private Scorable() {
    }

    /**
     * Refuses {@code s} when it has more than {@code maxShapes} regions and obstacles (or more than
     * {@code maxObstacles} obstacles), when
     * {@code oracleCell} is coarser than its step, or when every free position earns the same reward.
     *
     * @param raise how to raise a limit, for the message, NAME standing for the limit's name
     *              ({@code --limit NAME=N raises it})
     */
    public static void require(Scenario s, double oracleCell, int maxShapes, int maxObstacles, String raise) {
        int shapes = s.regions().size() + s.obstacles().size();
        if (shapes > maxShapes) {
            throw new InvalidInputException(String.format(Locale.ROOT, "scenario %s: %s and %s, more than the limit of "
                    + "%,d shapes that every move and every oracle cell is checked against (%s)", s.name(),
                    count(s.regions().size(), "region"), count(s.obstacles().size(), "obstacle"), maxShapes,
                    raise.replace("NAME", "shapes")));
        }
        if (s.obstacles().size() > maxObstacles) {
            throw new InvalidInputException(String.format(Locale.ROOT, "scenario %s: %,d obstacles, more than the "
                    + "limit of %,d that the oracle checks every sampled move against (%s)", s.name(),
                    s.obstacles().size(), maxObstacles, raise.replace("NAME", "obstacles")));
        }
        rewardInRange(s, "defaultReward", s.defaultReward());
        for (int i = 0; i < s.regions().size(); i++) {
            rewardInRange(s, "regions[" + i + "] (" + s.regions().get(i).name() + ") reward",
                    s.regions().get(i).reward());
        }
        if (oracleCell > s.step()) {
            throw new InvalidInputException("--oracle-cell " + oracleCell + " is coarser than the step of scenario "
                    + s.name() + " (" + s.step() + " m): the oracle could not tell apart positions a move apart; "
                    + "give at most " + s.step());
        }
        if (s.regions().isEmpty()) {
            throw new InvalidInputException("scenario " + s.name() + " has no regions: every position earns "
                    + "defaultReward (" + s.defaultReward() + "), every policy scores the same and the normalized "
                    + "score is undefined; add a region whose reward differs from it");
        }
        double r = constantReward(s);
        if (!Double.isNaN(r)) {
            throw new InvalidInputException("scenario " + s.name() + ": every free position earns the same reward, "
                    + r + " (the regions of other rewards lie under obstacles or under an earlier region that covers "
                    + "them): every policy scores the same and the normalized score is undefined; give some free "
                    + "position another reward");
        }
    }

    /** {@code 1 region}, {@code 2 regions}, {@code 10,000 regions}. */
    private static String count(int n, String noun) {
        return String.format(Locale.ROOT, "%,d %s%s", n, noun, n == 1 ? "" : "s");
    }

    /** The largest reward magnitude of a scenario that is run, that of a log ({@code TransitionDataset.MAX_REWARD}). */
    public static final double MAX_REWARD = 1e100;

    /**
     * Refuses a reward beyond {@link #MAX_REWARD} in magnitude: the solvers sum rewards over a horizon
     * and the evaluation squares returns, and ±1e308 overflows to infinity there (a scenario file
     * may hold such a reward; it is refused when the scenario is to be run, not when it is read).
     */
    private static void rewardInRange(Scenario s, String what, double r) {
        if (!(Math.abs(r) <= MAX_REWARD)) {
            throw new InvalidInputException("scenario " + s.name() + ": " + what + " = " + r + " is beyond the largest "
                    + "reward magnitude, " + MAX_REWARD + " (sums over a horizon and squares of returns must stay "
                    + "finite); rescale the rewards");
        }
    }

    /**
     * The one reward that every free sample position earns (NaN when two differ), on a grid of at
     * most {@value #SAMPLES} points per side plus the regions' own centres and corners, so that a
     * region smaller than the grid's spacing is not missed.
     */
    static double constantReward(Scenario s) {
        Area a = s.area();
        double[] seen = {Double.NaN};
        int nx = SAMPLES;
        int ny = SAMPLES;
        for (int i = 0; i < nx; i++) {
            double x = a.xMin() + (i + 0.5) * a.width() / nx;
            for (int j = 0; j < ny; j++) {
                double y = a.yMin() + (j + 0.5) * a.height() / ny;
                if (differs(s, x, y, seen)) {
                    return Double.NaN;
                }
            }
        }
        for (Region g : s.regions()) {
            Shape sh = g.shape();
            double cx = (sh.minX() + sh.maxX()) / 2;
            double cy = (sh.minY() + sh.maxY()) / 2;
            double[][] points = {{cx, cy}, {sh.minX(), sh.minY()}, {sh.minX(), sh.maxY()}, {sh.maxX(), sh.minY()},
                {sh.maxX(), sh.maxY()}};
            for (double[] p : points) {
                if (differs(s, p[0], p[1], seen)) {
                    return Double.NaN;
                }
            }
        }
        return seen[0];
    }

    /** True when the free position (x, y) earns a reward other than {@code seen[0]} (set when NaN). */
    private static boolean differs(Scenario s, double x, double y, double[] seen) {
        for (Shape o : s.obstacles()) {
            if (o.contains(x, y)) {
                return false;
            }
        }
        double r = s.defaultReward();
        for (Region g : s.regions()) {
            if (g.shape().contains(x, y)) {
                r = g.reward();
                break;
            }
        }
        if (Double.isNaN(seen[0])) {
            seen[0] = r;
            return false;
        }
        return r != seen[0];
    }
}
