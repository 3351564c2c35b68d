package io.github.qualmdp.job;

import io.github.qualmdp.data.StateVariable;
import io.github.qualmdp.data.TransitionDataset;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * Suggests {@code --periodic} for a numeric variable that looks like an angle logged as it wraps:
 * more than {@value #SHARE} of the transitions jump by more than half its observed range. A step of
 * a system in motion changes a variable by a small part of its range; a jump across half of it is
 * the variable wrapping from one end of its period to the other (a pendulum's θ from π to −π, 5% of
 * the transitions of a swinging one), which, undeclared, the model takes for a move across the whole
 * domain. A robot's position never jumps so (its moves are a twentieth of the area). Not asked of a
 * variable already declared periodic.
 */
final class PeriodHint {
    /** The share of the transitions over which the hint is given: a few in a hundred. */
    static final double SHARE = 0.02;

    private PeriodHint() {
    }

    /** One line per variable of {@code log} that jumps so, naming it, the share, its range and the flag. */
    static List<String> of(TransitionDataset log) {
        List<String> out = new ArrayList<>();
        int n = log.size();
        for (int v = 0; v < log.schema().size(); v++) {
            StateVariable sv = log.schema().variable(v);
            if (!sv.isNumeric() || sv.periodic() || n == 0) {
                continue;
            }
            double[] t = log.columnT(v);
            double[] t1 = log.columnT1(v);
            double lo = Double.POSITIVE_INFINITY;
            double hi = Double.NEGATIVE_INFINITY;
            for (int r = 0; r < n; r++) {
                lo = Math.min(lo, Math.min(t[r], t1[r]));
                hi = Math.max(hi, Math.max(t[r], t1[r]));
            }
            double half = (hi - lo) / 2;
            if (!(half > 0)) {
                continue;
            }
            long jumps = 0;
            for (int r = 0; r < n; r++) {
                if (Math.abs(t1[r] - t[r]) > half) {
                    jumps++;
                }
            }
            if (jumps > SHARE * n) {
                out.add(String.format(Locale.ROOT, "'%s' jumps by more than half its range [%.6g, %.6g] in %.1f%% of "
                        + "the transitions: if it is an angle that wraps, say --periodic %s=LO:HI (its period), so "
                        + "that a move across the ends is a small step", sv.name(), lo, hi, 100.0 * jumps / n,
                        sv.name()));
            }
        }
        return out;
    }
}
