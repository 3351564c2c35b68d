package io.github.qualmdp.refine;

import io.github.qualmdp.learn.LearnedModel;

import java.util.ArrayList;
import java.util.List;

/**
 * {@link Criterion#REGRET}: q-states where the refined model's own policy loses value by the
 * reference's Q-values ({@link ReferenceValues}). Every sample's regret is
 * {@code max_a Q(s, a) − Q(s, π(s))}, {@code π} the current model's greedy action at the sample's
 * state at t, weighed by how much {@code π} itself visits that state in the reference's MDP
 * ({@link ReferenceValues#weightsUnder}); a q-state's regret is the sum over its samples. By the
 * performance-difference lemma these weighted regrets add up to what {@code π} loses against the
 * reference's optimum in the reference's MDP, so a trap (two boxes whose actions send the robot
 * back and forth, a box that pushes it into a wall) counts with all the mass it holds, where the
 * reference policy's occupancy saw only a one-step loss. The reference policy criterion cannot see
 * these boxes: they may prefer one action throughout, and the coarse model picks another because
 * its moves out of a large box are blurred. The split proposed is the one that most reduces the
 * reference's policy loss under the same weights, or when the sides keep one action the one that
 * most reduces its values' squared error, so that the model sees finer moves where it errs. Gain:
 * the q-state's regret per sample of the log.
 */
final class ReferenceRegret implements SplitCriterion {
    private final ReferenceValues ref;
    private final double minSide;

    /** The criterion on {@code ref}, whose splits leave at least {@code minSide} metres on each side. */
    ReferenceRegret(ReferenceValues ref, double minSide) {
        this.ref = ref;
        this.minSide = minSide;
    }

    @Override
    public Criterion kind() {
        return Criterion.REGRET;
    }

    @Override
    public List<Candidate> propose(Round round) {
        LearnedModel m = round.model();
        Samples smp = round.samples();
        List<String> names = m.policy().actionNames();
        int[] toRef = new int[names.size()];
        for (int a = 0; a < toRef.length; a++) {
            toRef[a] = ref.actions().indexOf(names.get(a));
        }
        double[] state = new double[smp.schemaSize];
        int[] act = new int[ref.size()];
        for (int r = 0; r < act.length; r++) {
            smp.stateT(r, state);
            int a = m.policy().act(state);
            act[r] = a >= 0 && a < toRef.length ? toRef[a] : -1;
        }
        double[] w = ref.weightsUnder(act);
        List<Candidate> out = new ArrayList<>();
        for (int s = 0; s < round.qtree().size(); s++) {
            double regret = 0;
            for (int r : round.rows(s)) {
                int ra = act[r];
                if (ra >= 0) {
                    regret += w[r] * (ref.value(r) - ref.q(r, ra));
                }
            }
            if (!(regret > 1e-12)) {
                continue;
            }
            Candidate c = ref.split(round, s, minSide, false, kind(), w);
            if (c == null) {
                c = ref.split(round, s, minSide, true, kind());
            }
            if (c != null) {
                out.add(new Candidate(s, c.var(), c.threshold(), kind(), regret / ref.size()));
            }
        }
        return out;
    }
}
