package io.github.qualmdp.bn;

import java.util.Locale;

/**
 * A Bayesian-Dirichlet score of one node given its parents, from the counts N_ijk:
 * {@code Σ_j [lnΓ(r·α) − lnΓ(N_ij + r·α) + Σ_k (lnΓ(N_ijk + α) − lnΓ(α))]}, where r is the node's
 * number of values, q its number of parent configurations and α the pseudo-count of every cell
 * ({@link #cellAlpha(int, int)}). The network's score is the sum over nodes. Three members:
 * <ul>
 * <li>{@link CooperHerskovits}: α = 1 (the K2 metric of Cooper and Herskovits 1992; the default);</li>
 * <li>{@link Dirichlet}: any fixed α &gt; 0 (Weka's BAYES score is α = 0.5);</li>
 * <li>{@link BDeu}: α = ess / (q·r) for an equivalent sample size ess &gt; 0.</li>
 * </ul>
 * lnΓ is commons-math's {@code Gamma.logGamma}; the search reads it from cached tables of
 * lnΓ(n + a) for integer n, which hold exactly the same numbers.
 */
public sealed interface Score permits Score.CooperHerskovits, Score.Dirichlet, Score.BDeu {

    /** The pseudo-count α of each cell for a node of {@code r} values and {@code q} parent configurations. */
    double cellAlpha(int q, int r);

    /** The text that {@link #parse(String)} reads back: {@code ch}, {@code dirichlet:0.5}, {@code bdeu:10}. */
    String label();

    /**
     * The score of the counts in {@code table}. K2 numbers the configurations of a parent set in
     * another order (first-added parent fastest), so its node scores may differ in the last bits.
     */
    default double logScore(CountTable table) {
        return new LocalScorer(this, 0).logScore(table.countsView(), table.rows(), table.cardinality());
    }

    /** The default score, Cooper–Herskovits. */
    static Score cooperHerskovits() {
        return new CooperHerskovits();
    }

    /**
     * Reads {@code ch} (or {@code k2}, {@code cooper-herskovits}), {@code dirichlet:<alpha>} (or
     * {@code bayes:<alpha>}) and {@code bdeu:<ess>}; case-insensitive.
     *
     * @throws IllegalArgumentException naming the text and what is accepted
     */
    static Score parse(String text) {
        if (text == null) {
            throw new IllegalArgumentException("score: null; expected ch, dirichlet:<alpha> or bdeu:<ess>");
        }
        String t = text.trim().toLowerCase(Locale.ROOT);
        int colon = t.indexOf(':');
        String kind = colon < 0 ? t : t.substring(0, colon);
        String arg = colon < 0 ? null : t.substring(colon + 1).trim();
        try {
            switch (kind) {
                case "ch", "k2", "cooper-herskovits":
                    if (arg != null) {
                        break;
                    }
                    return new CooperHerskovits();
                case "dirichlet", "bayes":
                    if (arg == null) {
                        break;
                    }
                    return new Dirichlet(Double.parseDouble(arg));
                case "bdeu":
                    if (arg == null) {
                        break;
                    }
                    return new BDeu(Double.parseDouble(arg));
                default:
                    break;
            }
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("score '" + text + "': '" + arg + "' is not a number");
        }
        throw new IllegalArgumentException("score '" + text + "': expected ch, dirichlet:<alpha> or bdeu:<ess>");
    }

    /** Cooper–Herskovits: one pseudo-count per cell (α = 1). */
    record CooperHerskovits() implements Score {
        @Override
        public double cellAlpha(int q, int r) {
            return 1.0;
        }

        @Override
        public String label() {
            return "ch";
        }
    }

    /** A fixed pseudo-count {@code alpha} per cell (finite, &gt; 0). */
    record Dirichlet(double alpha) implements Score {
        public Dirichlet {
            if (!(alpha > 0) || Double.isInfinite(alpha)) {
                throw new IllegalArgumentException("dirichlet alpha " + alpha + ": expected a finite number > 0");
            }
        }

        @Override
        public double cellAlpha(int q, int r) {
            return alpha;
        }

        @Override
        public String label() {
            return "dirichlet:" + alpha;
        }
    }

    /** BDeu with equivalent sample size {@code ess} (finite, &gt; 0): α_ijk = ess / (q·r). */
    record BDeu(double ess) implements Score {
        public BDeu {
            if (!(ess > 0) || Double.isInfinite(ess)) {
                throw new IllegalArgumentException("bdeu ess " + ess + ": expected a finite number > 0");
            }
        }

        @Override
        public double cellAlpha(int q, int r) {
            return ess / ((double) q * r);
        }

        @Override
        public String label() {
            return "bdeu:" + ess;
        }
    }
}
