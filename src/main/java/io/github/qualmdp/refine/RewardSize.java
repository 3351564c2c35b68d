package io.github.qualmdp.refine;

import io.github.qualmdp.qtree.QState;

import java.util.ArrayList;
import java.util.List;

/**
 * {@link Criterion#REWARD_SIZE}: a rewarded q-state (mean reward above the background's, the
 * reward of the base Q-tree's q-state with most samples) wider than {@code limit} metres on a side
 * is halved at the middle of its longest side, so that "stay inside" becomes representable: from
 * one half the robot can move into the other. Penalised q-states are only to be left and are not
 * halved. Gain: the length of the halved side (m).
 */
final class RewardSize implements SplitCriterion {
    private final double limit;
    private final double background;

    RewardSize(double limit, double background) {
        this.limit = limit;
        this.background = background;
    }

    @Override
    public Criterion kind() {
        return Criterion.REWARD_SIZE;
    }

    @Override
    public List<Candidate> propose(Round round) {
        List<Candidate> out = new ArrayList<>();
        for (QState s : round.qtree().states()) {
            boolean rewarded = !Double.isNaN(s.reward())
                    && s.reward() - background > 1e-9 * Math.max(1, Math.abs(background));
            Candidate c = rewarded ? Thresholds.halving(round, s.id(), limit, kind()) : null;
            if (c != null) {
                out.add(c);
            }
        }
        return out;
    }
}
