package io.github.qualmdp.bn;

import io.github.qualmdp.data.DiscreteDataset;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;

/**
 * Learns the two-stage {@link Dbn} of one action (step 7 of the method) from that action's
 * qualified data: 2n columns, the slice t ({@code Q_t, d_t…}) then the slice t+1
 * ({@code Q_t1, d_t1…}) in the same variable order. {@link K2} runs in the temporal order with the
 * t nodes barred from taking parents; each t+1 node may take parents among every node before it
 * (the whole t slice and the earlier t+1 nodes), at most u of them. CPTs are then estimated with
 * the {@link CptPrior}; a CPT lists its parents in ascending node order (the t slice first).
 * Stateless and thread-safe.
 *
 * <p>With {@code positionParent}, {@code Q_t1} takes {@code Q_t} as a parent whatever its score
 * (K2 then adds further parents by score, up to u). This is for models whose {@code Q_t1} CPT a
 * motion prior completes: the prior says where a move from each q-state lands, but K2's score
 * sees only the counts, and on a fine partition from few samples (under one sample per cell and
 * action on a 22 cm grid from 5,000 transitions) the counts alone can favour no {@code Q_t}
 * parent at all, and then every move of the model lands anywhere in the area.
 */
public final class DbnLearner {
    private final K2Options options;
    private final CptPrior prior;
    private final boolean positionParent;

    /** A learner with these search settings (ordering must be null: the temporal order) and CPT prior. */
    public DbnLearner(K2Options options, CptPrior prior) {
        this(options, prior, false);
    }

    /**
     * A learner with these search settings (ordering must be null: the temporal order) and CPT
     * prior; with {@code positionParent}, {@code Q_t} is always a parent of {@code Q_t1}.
     */
    public DbnLearner(K2Options options, CptPrior prior, boolean positionParent) {
        this.options = Objects.requireNonNull(options, "options");
        this.prior = Objects.requireNonNull(prior, "prior");
        this.positionParent = positionParent;
        int[] o = options.ordering();
        if (o != null) {
            for (int i = 0; i < o.length; i++) {
                if (o[i] != i) {
                    throw new IllegalArgumentException("a DBN is learned in the temporal order; got ordering "
                            + Arrays.toString(o));
                }
            }
        }
    }

    /** Default settings: {@link K2Options#defaults()} and {@link CptPrior#defaults()}. */
    public DbnLearner() {
        this(K2Options.defaults(), CptPrior.defaults());
    }

    public K2Options options() {
        return options;
    }

    public CptPrior prior() {
        return prior;
    }

    /** Whether {@code Q_t} is always a parent of {@code Q_t1}. */
    public boolean positionParent() {
        return positionParent;
    }

    /** A learned DBN together with the search result behind it. */
    public record Learned(Dbn dbn, Structure structure) {
        public Learned {
            Objects.requireNonNull(dbn, "dbn");
            Objects.requireNonNull(structure, "structure");
        }
    }

    /** The DBN of {@code action} learned from {@code data}. */
    public Dbn learn(String action, DiscreteDataset data) {
        return learnDetailed(action, data).dbn();
    }

    /** The DBN and the K2 result (parents in the order added, node scores). */
    public Learned learnDetailed(String action, DiscreteDataset data) {
        Objects.requireNonNull(action, "action");
        Objects.requireNonNull(data, "data");
        int width = data.width();
        if (width < 2 || width % 2 != 0) {
            throw new IllegalArgumentException("data set for action " + action + " has " + width
                    + " columns; expected 2n (slice t then slice t+1)");
        }
        int n = width / 2;
        for (int i = 0; i < n; i++) {
            if (data.variable(i).cardinality() != data.variable(n + i).cardinality()) {
                throw new IllegalArgumentException("columns " + data.variable(i).name() + " and "
                        + data.variable(n + i).name() + " (t and t+1 copies) have " + data.variable(i).cardinality()
                        + " and " + data.variable(n + i).cardinality() + " values");
            }
        }
        Structure s = K2.search(data, options.withOrdering(null), (child, parent) -> child >= n,
                (child, parent) -> positionParent && child == n && parent == 0);
        List<Cpt> cpts = new ArrayList<>(n);
        for (int i = 0; i < n; i++) {
            int node = n + i;
            cpts.add(CptEstimator.estimate(data, node, s.sortedParentsOf(node), prior, i));
        }
        return new Learned(new Dbn(action, data.variables(), n, cpts), s);
    }
}
