package io.github.qualmdp.bn;

import java.util.Locale;
import java.util.Objects;

/**
 * How CPTs are estimated from counts: a Dirichlet pseudo-count {@code alpha} (finite, ≥ 0) added to
 * the values of its {@code support}, and the distribution of a parent configuration that the data
 * never shows ({@code unseen}). For a seen configuration j with counts N_ijk and N_ij = Σ_k N_ijk:
 * <ul>
 * <li>{@link Support#SEEN} (default): P(k | j) = (N_ijk + α) / (N_ij + α·s_j) for the s_j values
 * with N_ijk &gt; 0, and 0 for the others: smoothing never moves mass to a value that was never
 * seen after j (docs/architecture.md §4: pseudo-counts over all 20 values of a q-state swamp the real ones);</li>
 * <li>{@link Support#ALL}: P(k | j) = (N_ijk + α) / (N_ij + α·r) over all r values (what Weka's
 * {@code SimpleEstimator} does, with its default α = 0.5).</li>
 * </ul>
 * An unseen configuration gets {@link Unseen#STAY} (default): all mass on the value of the
 * node's own t copy when that copy is a parent with the same values (the state persists: no
 * evidence of a move is no move), else the marginal; or {@link Unseen#MARGINAL}: the node's
 * marginal distribution in the whole data set, smoothed the same way (uniform when the data set
 * is empty). Never NaN. Defaults: α = 0.5, SEEN, STAY. Why STAY: on a 50 cm grid a cell's
 * parent configurations that the data never shows (a cell with a bound-sensor value it cannot
 * have) got the marginal over all 400 cells, a teleport that made every factored state reachable
 * and took the grid policy's normalized score on one-goal from 0.97 to 0.78 (measured with
 * {@code qualmdp run one-goal --cpt-prior seen:0.5:marginal} against the default).
 */
public record CptPrior(double alpha, Support support, Unseen unseen) {
    /** The values that receive the pseudo-count. */
    public enum Support { SEEN, ALL }

    /** The distribution of a parent configuration absent from the data. */
    public enum Unseen { MARGINAL, STAY }

    /** Default α. */
    public static final double DEFAULT_ALPHA = 0.5;

    public CptPrior {
        if (!(alpha >= 0) || Double.isInfinite(alpha)) {
            throw new IllegalArgumentException("CPT prior alpha " + alpha + ": expected a finite number >= 0");
        }
        Objects.requireNonNull(support, "support");
        Objects.requireNonNull(unseen, "unseen");
    }

    /** α = 0.5 over the seen values, unseen configurations stay in their value. */
    public static CptPrior defaults() {
        return new CptPrior(DEFAULT_ALPHA, Support.SEEN, Unseen.STAY);
    }

    /**
     * Reads {@code <support>:<alpha>[:<unseen>]}, e.g. {@code seen:0.5}, {@code all:1},
     * {@code seen:0.5:marginal}; case-insensitive; the unseen rule defaults to STAY.
     *
     * @throws IllegalArgumentException naming the text
     */
    public static CptPrior parse(String text) {
        String[] parts = text == null ? new String[0] : text.trim().toLowerCase(Locale.ROOT).split(":");
        if (parts.length < 2 || parts.length > 3) {
            throw new IllegalArgumentException("CPT prior '" + text + "': expected <seen|all>:<alpha>[:<marginal|stay>]");
        }
        try {
            Support s = Support.valueOf(parts[0].trim().toUpperCase(Locale.ROOT));
            double a = Double.parseDouble(parts[1].trim());
            Unseen u = parts.length == 3 ? Unseen.valueOf(parts[2].trim().toUpperCase(Locale.ROOT)) : Unseen.STAY;
            return new CptPrior(a, s, u);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("CPT prior '" + text + "': expected <seen|all>:<alpha>[:<marginal|stay>] ("
                    + e.getMessage() + ")");
        }
    }

    /** The text {@link #parse(String)} reads back. */
    public String label() {
        return support.name().toLowerCase(Locale.ROOT) + ":" + alpha + ":" + unseen.name().toLowerCase(Locale.ROOT);
    }
}
