package io.github.qualmdp.refine;

import java.util.ArrayList;
import java.util.List;

/**
 * {@link Criterion#SIZE_CAP}: a q-state wider than {@code limit} metres on a side is halved at the
 * middle of its longest side. A floor on resolution: one action for a whole large box cannot follow
 * a policy that turns inside it, and the value-driven criteria see only a box's edges. Gain: the
 * length of the halved side (m).
 */
final class SizeCap implements SplitCriterion {
    private final double limit;

    SizeCap(double limit) {
        this.limit = limit;
    }

    @Override
    public Criterion kind() {
        return Criterion.SIZE_CAP;
    }

    @Override
    public List<Candidate> propose(Round round) {
        List<Candidate> out = new ArrayList<>();
        for (int s = 0; s < round.qtree().size(); s++) {
            Candidate c = Thresholds.halving(round, s, limit, kind());
            if (c != null) {
                out.add(c);
            }
        }
        return out;
    }
}
