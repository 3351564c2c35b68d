package io.github.qualmdp.job;

import io.github.qualmdp.bn.CptPrior;
import io.github.qualmdp.bn.K2Options;
import io.github.qualmdp.bn.Score;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.mdp.Sweep;
import io.github.qualmdp.mdp.ValueIterationOptions;
import io.github.qualmdp.motion.MotionPrior;

import java.util.Locale;

/**
 * The settings of the whole learning pipeline as a user gives them: the abstraction's
 * ({@link AbstractionSettings}), K2's, the CPT prior, the motion prior and the solver's.
 * {@link #options(double)} turns them into validated {@link LearnOptions}; their motion prior is
 * for the grid and refined models (the jobs learn the paper's model without it).
 *
 * @param abstraction   steps 1–3
 * @param maxParents    K2: most parents per node
 * @param score         K2's score: {@code ch}, {@code dirichlet}, {@code bdeu} or {@code KIND:VALUE}
 * @param alpha         the dirichlet score's pseudo-count or bdeu's equivalent sample size (null: 1)
 * @param cptPrior      the CPT prior's label, {@code <seen|all>:<alpha>[:<stay|marginal>]}
 * @param motionPrior   pseudo-samples of the motion prior (0: none)
 * @param motionLattice weight of the motion prior's lattice
 * @param epsilon       value iteration's epsilon
 * @param sweep         value iteration's sweep: {@code jacobi} or {@code gauss-seidel}
 */
public record ModelSettings(AbstractionSettings abstraction, int maxParents, String score, Double alpha,
                            String cptPrior, double motionPrior, double motionLattice, double epsilon, String sweep) {
    /** The defaults of every learning flag. */
    public static final ModelSettings DEFAULTS = new ModelSettings(AbstractionSettings.DEFAULTS,
            K2Options.DEFAULT_MAX_PARENTS, "ch", null, CptPrior.defaults().label(), MotionPrior.defaults().kappa(),
            MotionPrior.defaults().lattice(), ValueIterationOptions.DEFAULT_EPSILON, "gauss-seidel");

    /** The learning options with discount {@code gamma}. */
    public LearnOptions options(double gamma) {
        Score s = parseScore();
        K2Options k2;
        try {
            k2 = K2Options.defaults().withMaxParents(maxParents).withScore(s);
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException("--max-parents: " + e.getMessage());
        }
        CptPrior prior;
        try {
            prior = CptPrior.parse(cptPrior);
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException("--cpt-prior: " + e.getMessage());
        }
        ValueIterationOptions vi;
        try {
            vi = ValueIterationOptions.defaults().withGamma(gamma).withEpsilon(epsilon).withSweep(parseSweep());
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException("solver: " + e.getMessage());
        }
        MotionPrior motion;
        try {
            motion = motionPrior == 0 ? null : MotionPrior.defaults().withKappa(motionPrior);
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException("--motion-prior: " + e.getMessage());
        }
        try {
            motion = motion == null ? null : motion.withLattice(motionLattice);
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException("--motion-lattice: " + e.getMessage());
        }
        AbstractionSettings a = abstraction;
        a.sizeLimits().requireHorizon("the discount", gamma);
        return new LearnOptions(a.rewardVars(), a.checkedRewardClasses(), a.j48(), a.discretizers(), k2, prior, vi,
                null, a.sizeLimits(), motion);
    }

    private Sweep parseSweep() {
        return switch (sweep.toLowerCase(Locale.ROOT)) {
            case "jacobi" -> Sweep.JACOBI;
            case "gauss-seidel", "gs", "gauss_seidel" -> Sweep.GAUSS_SEIDEL;
            default -> throw new InvalidInputException("--sweep: '" + sweep + "', expected jacobi or gauss-seidel");
        };
    }

    private Score parseScore() {
        String kind = score.toLowerCase(Locale.ROOT);
        try {
            if (kind.contains(":")) {
                if (alpha != null) {
                    throw new InvalidInputException("--alpha: give either --score KIND:VALUE or --alpha, not both");
                }
                return Score.parse(kind);
            }
            return switch (kind) {
                case "ch", "k2", "cooper-herskovits" -> {
                    if (alpha != null) {
                        throw new InvalidInputException("--alpha: the ch score has alpha = 1; use --score dirichlet");
                    }
                    yield Score.parse("ch");
                }
                case "dirichlet", "bayes" -> Score.parse("dirichlet:" + (alpha == null ? 1.0 : alpha));
                case "bdeu" -> Score.parse("bdeu:" + (alpha == null ? 1.0 : alpha));
                default -> throw new InvalidInputException("--score: '" + score
                        + "', expected ch, dirichlet or bdeu");
            };
        } catch (InvalidInputException e) {
            throw e;
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException("--score/--alpha: " + e.getMessage());
        }
    }
}
