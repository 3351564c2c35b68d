package io.github.qualmdp.motion;

import io.github.qualmdp.data.TransitionDataset;

import java.util.Arrays;
import java.util.List;
import java.util.Locale;

/**
 * The test on the data that decides whether the {@link MotionPrior} may be used: the prior assumes
 * that a move's displacement does not depend on where it starts (a robot's, away from obstacles),
 * so it holds when, for every action and every variable the prior moves, the displacement's
 * distribution is (nearly) the same in every region of the domain. The domain of the variables is
 * cut into {@value #BINS} equal bins a variable; for each action and variable, the displacements of
 * the moves that changed the state (a blocked move of a robot stays put and tells nothing of how a
 * move goes) are ranked and the share of their rank variance that the bin of the start explains is
 * measured (ε², the Kruskal–Wallis effect size: between-bin sum of squares of mean ranks over the
 * total, less its chance level, so that a small log's few rows a bin do not look like an effect).
 * The prior holds when the largest ε² over actions and variables is below
 * {@value #THRESHOLD}. Ranks make it indifferent to the displacements' units and to the rare huge
 * jumps of an angle that wraps.
 *
 * <p>Why {@value #THRESHOLD}: on robot logs the bins explain at most about 15% of the rank
 * variance (walls across the area, 2,000 rows), on a pendulum's about 76% (its velocity changes
 * with its angle); the threshold sits between them, and docs/systems.md gives the measured values. Deterministic: a function of the rows alone, at most {@value #MAX_ROWS} of an
 * action's rows at an even stride.
 *
 * @param holds     whether the prior's assumption holds on the data
 * @param effect    the largest ε² over actions and variables
 * @param action    the action of the largest ε²
 * @param variable  the variable of the largest ε²
 */
public record MotionCheck(boolean holds, double effect, String action, String variable) {
    /** Bins a variable over the domain. */
    public static final int BINS = 4;
    /** The largest effect under which the prior's assumption holds. */
    public static final double THRESHOLD = 0.4;
    /** Most rows of an action that the test reads (an even stride over them). */
    static final int MAX_ROWS = 20_000;

    /** One line that says what the test chose and why. */
    public String summary() {
        return String.format(Locale.ROOT, "motion prior %s: the start's region explains %.1f%% of the rank variance of "
                + "%s's displacement under %s (%s %.0f%%)", holds ? "on" : "off", 100 * effect, variable, action,
                holds ? "under" : "at or over", 100 * THRESHOLD);
    }

    /**
     * Tests {@code data} on the state variables {@code variables} (numeric, of the data's schema).
     * A log with no move that changed the state holds trivially (effect 0).
     */
    public static MotionCheck test(TransitionDataset data, List<String> variables) {
        // a data set is immutable and the test a function of it: the learner asks once per model and
        // the refinement once per round, so a log's answer is kept while the log lives
        synchronized (CACHE) {
            MotionCheck known = CACHE.computeIfAbsent(data, k -> new java.util.HashMap<>()).get(variables);
            if (known != null) {
                return known;
            }
        }
        MotionCheck c = compute(data, List.copyOf(variables));
        synchronized (CACHE) {
            CACHE.get(data).put(List.copyOf(variables), c);
        }
        return c;
    }

    /** Answers already computed, per data set (weakly held) and variables. */
    private static final java.util.Map<TransitionDataset, java.util.Map<List<String>, MotionCheck>> CACHE =
            new java.util.WeakHashMap<>();

    private static MotionCheck compute(TransitionDataset data, List<String> variables) {
        int d = variables.size();
        int[] col = variables.stream().mapToInt(data.schema()::indexOf).toArray();
        double[] lo = new double[d];
        double[] hi = new double[d];
        Arrays.fill(lo, Double.POSITIVE_INFINITY);
        Arrays.fill(hi, Double.NEGATIVE_INFINITY);
        int n = data.size();
        for (int r = 0; r < n; r++) {
            for (int j = 0; j < d; j++) {
                double v = data.valueT(col[j], r);
                lo[j] = Math.min(lo[j], v);
                hi[j] = Math.max(hi[j], v);
            }
        }
        List<String> actions = data.schema().actions();
        double worst = 0;
        String worstAction = actions.isEmpty() ? "" : actions.get(0);
        String worstVariable = variables.isEmpty() ? "" : variables.get(0);
        for (int a = 0; a < actions.size(); a++) {
            int[] rows = movingRows(data, a, col);
            if (rows.length < 2) {
                continue;
            }
            int[] bin = new int[rows.length];
            int bins = 1;
            for (int j = 0; j < d; j++) {
                bins *= BINS;
            }
            for (int i = 0; i < rows.length; i++) {
                int b = 0;
                for (int j = 0; j < d; j++) {
                    double w = hi[j] - lo[j];
                    int k = w > 0 ? (int) ((data.valueT(col[j], rows[i]) - lo[j]) / w * BINS) : 0;
                    b = b * BINS + Math.min(BINS - 1, Math.max(0, k));
                }
                bin[i] = b;
            }
            for (int j = 0; j < d; j++) {
                double[] disp = new double[rows.length];
                for (int i = 0; i < rows.length; i++) {
                    disp[i] = data.schema().variable(col[j]).displacement(data.valueT(col[j], rows[i]), data.valueT1(col[j], rows[i]));
                }
                double e = effect(disp, bin, bins);
                if (e > worst) {
                    worst = e;
                    worstAction = actions.get(a);
                    worstVariable = variables.get(j);
                }
            }
        }
        return new MotionCheck(worst < THRESHOLD, worst, worstAction, worstVariable);
    }

    /** The rows of action {@code a} whose state changed on some variable, at most {@link #MAX_ROWS} at an even stride. */
    private static int[] movingRows(TransitionDataset data, int a, int[] col) {
        int n = data.size();
        int[] all = new int[n];
        int m = 0;
        for (int r = 0; r < n; r++) {
            if (data.action(r) != a) {
                continue;
            }
            for (int c : col) {
                if (data.valueT1(c, r) != data.valueT(c, r)) {
                    all[m++] = r;
                    break;
                }
            }
        }
        if (m <= MAX_ROWS) {
            return Arrays.copyOf(all, m);
        }
        int[] picked = new int[MAX_ROWS];
        for (int i = 0; i < MAX_ROWS; i++) {
            picked[i] = all[(int) ((long) i * m / MAX_ROWS)];
        }
        return picked;
    }

    /**
     * ε² of {@code values} grouped by {@code group} (0..groups-1): mid-ranks, between-group SS over
     * total SS, less what as many groups of random rows explain by chance ((G − 1)/(n − 1) for G
     * groups that hold rows), rescaled to [0, 1].
     */
    static double effect(double[] values, int[] group, int groups) {
        int n = values.length;
        Integer[] order = new Integer[n];
        for (int i = 0; i < n; i++) {
            order[i] = i;
        }
        Arrays.sort(order, (x, y) -> Double.compare(values[x], values[y]));
        double[] rank = new double[n];
        for (int i = 0; i < n; ) {
            int e = i;
            while (e < n && values[order[e]] == values[order[i]]) {
                e++;
            }
            double mid = (i + e - 1) / 2.0 + 1;
            for (int k = i; k < e; k++) {
                rank[order[k]] = mid;
            }
            i = e;
        }
        double mean = (n + 1) / 2.0;
        double total = 0;
        double[] sum = new double[groups];
        int[] count = new int[groups];
        for (int i = 0; i < n; i++) {
            total += (rank[i] - mean) * (rank[i] - mean);
            sum[group[i]] += rank[i];
            count[group[i]]++;
        }
        if (total == 0) {
            return 0;
        }
        double between = 0;
        int used = 0;
        for (int g = 0; g < groups; g++) {
            if (count[g] > 0) {
                double m = sum[g] / count[g];
                between += count[g] * (m - mean) * (m - mean);
                used++;
            }
        }
        // what groups of random rows explain by chance, (G - 1) / (n - 1), taken off
        double chance = n > 1 ? (used - 1) / (double) (n - 1) : 0;
        return chance >= 1 ? 0 : Math.max(0, (between / total - chance) / (1 - chance));
    }
}
