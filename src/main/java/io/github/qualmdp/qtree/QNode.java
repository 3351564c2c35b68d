package io.github.qualmdp.qtree;

import java.util.Objects;

/**
 * A node of a Q-tree: a {@link Split} on one variable or a {@link Leaf} holding a q-state.
 */
public sealed interface QNode permits QNode.Split, QNode.Leaf {
    /**
     * A binary split: a point whose value of variable {@code var} is {@code <= threshold} goes to
     * {@code le}, one with a value {@code > threshold} (or NaN) to {@code gt}.
     *
     * @param var       index into the Q-tree's {@code variables()}
     * @param threshold a finite split point
     */
    record Split(int var, double threshold, QNode le, QNode gt) implements QNode {
        public Split {
            if (var < 0) {
                throw new IllegalArgumentException("split variable must be >= 0, got " + var);
            }
            if (!Double.isFinite(threshold)) {
                throw new IllegalArgumentException("split threshold must be finite, got " + threshold);
            }
            Objects.requireNonNull(le, "le");
            Objects.requireNonNull(gt, "gt");
        }
    }

    /** A leaf: one q-state. */
    record Leaf(QState state) implements QNode {
        public Leaf {
            Objects.requireNonNull(state, "state");
        }
    }
}
