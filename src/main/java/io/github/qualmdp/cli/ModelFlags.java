package io.github.qualmdp.cli;

import io.github.qualmdp.bn.CptPrior;
import io.github.qualmdp.bn.K2Options;
import io.github.qualmdp.bn.Score;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.learn.LearnOptions;
import io.github.qualmdp.mdp.Sweep;
import io.github.qualmdp.mdp.ValueIterationOptions;
import io.github.qualmdp.motion.MotionPrior;

import java.util.Locale;

import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * The flags of the whole learning pipeline: the abstraction's ({@link AbstractionFlags}), K2's
 * ({@code --max-parents}, {@code --score}, {@code --alpha}), the CPT prior, and the solver's.
 * {@link #options(double)} turns them into validated {@link LearnOptions}; their motion prior is for
 * the grid and refined models (the callers learn the paper's model without it).
 */
public final class ModelFlags {
    @Mixin
    AbstractionFlags abstraction = new AbstractionFlags();

    @Option(names = "--max-parents", paramLabel = "U",
            description = "K2: most parents per node (default: ${DEFAULT-VALUE}).")
    int maxParents = K2Options.DEFAULT_MAX_PARENTS;

    @Option(names = "--score", paramLabel = "SCORE",
            description = "K2's Bayesian-Dirichlet score: ch (Cooper-Herskovits, alpha = 1; default), "
                    + "dirichlet (alpha per cell, see --alpha) or bdeu (equivalent sample size --alpha).")
    String score = "ch";

    @Option(names = "--alpha", paramLabel = "A",
            description = "Pseudo-count of the dirichlet score, or equivalent sample size of bdeu (1 when not given).")
    Double alpha;

    @Option(names = "--cpt-prior", paramLabel = "PRIOR",
            description = "CPT estimation: <seen|all>:<alpha>[:<stay|marginal>]; seen puts pseudo-counts only on the "
                    + "values seen after a parent configuration, stay keeps an unseen configuration's node value "
                    + "(default: ${DEFAULT-VALUE}).")
    String cptPrior = CptPrior.defaults().label();

    @Option(names = "--motion-prior", paramLabel = "KAPPA",
            description = "Pseudo-samples of the motion prior in the CPT of Q_t1 of the grid and refined models "
                    + "(the robot's displacements applied to the log's positions, stopped by the free space the log "
                    + "shows), with Q_t always a parent of Q_t1; 0 leaves K2's DBNs as they are. The paper's "
                    + "qualitative model never has it "
                    + "(default: ${DEFAULT-VALUE}).")
    double motionPrior = MotionPrior.defaults().kappa();

    @Option(names = "--motion-lattice", paramLabel = "W",
            description = "Weight, in positions, of an even lattice over a state's free box (where the occupancy map "
                    + "shows no obstacle) mixed into the motion prior's starting points, so that a state with few "
                    + "positions does not move by chance where they lie; 0: the log's positions alone "
                    + "(default: ${DEFAULT-VALUE}).")
    double motionLattice = MotionPrior.defaults().lattice();

    @Option(names = "--epsilon", paramLabel = "EPS",
            description = "Value iteration: the greedy policy is EPS-optimal (default: ${DEFAULT-VALUE}).")
    double epsilon = ValueIterationOptions.DEFAULT_EPSILON;

    @Option(names = "--sweep", paramLabel = "SWEEP",
            description = "Value iteration sweep: jacobi or gauss-seidel (default: ${DEFAULT-VALUE}).")
    String sweep = "gauss-seidel";

    /** The learning options with discount {@code gamma}. */
    public LearnOptions options(double gamma) {
        Score s = score();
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
            vi = ValueIterationOptions.defaults().withGamma(gamma).withEpsilon(epsilon).withSweep(sweep());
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
        abstraction.limits().requireHorizon("the discount", gamma);
        return new LearnOptions(abstraction.rewardVars(), abstraction.rewardClasses(), abstraction.j48(),
                abstraction.discretizers(), k2, prior, vi, null, abstraction.limits(), motion);
    }

    private Sweep sweep() {
        return switch (sweep.toLowerCase(Locale.ROOT)) {
            case "jacobi" -> Sweep.JACOBI;
            case "gauss-seidel", "gs", "gauss_seidel" -> Sweep.GAUSS_SEIDEL;
            default -> throw new InvalidInputException("--sweep: '" + sweep + "', expected jacobi or gauss-seidel");
        };
    }

    private Score score() {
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
