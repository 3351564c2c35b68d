package io.github.qualmdp.cli;

import io.github.qualmdp.job.Flags;
import io.github.qualmdp.job.ModelSettings;

import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * The flags of the whole learning pipeline: the abstraction's ({@link AbstractionFlags}), K2's
 * ({@code --max-parents}, {@code --score}, {@code --alpha}), the CPT prior, and the solver's.
 * {@link #settings()} gathers them into {@link ModelSettings}, which checks them and makes the
 * {@code learn.LearnOptions}.
 */
public final class ModelFlags {
    @Mixin
    AbstractionFlags abstraction = new AbstractionFlags();

    @Option(names = Flags.MAX_PARENTS, paramLabel = "U",
            description = "K2: most parents per node (default: ${DEFAULT-VALUE}).")
    int maxParents = ModelSettings.DEFAULTS.maxParents();

    @Option(names = Flags.SCORE, paramLabel = "SCORE",
            description = "K2's Bayesian-Dirichlet score: ch (Cooper-Herskovits, alpha = 1; default), "
                    + "dirichlet (alpha per cell, see --alpha) or bdeu (equivalent sample size --alpha).")
    String score = ModelSettings.DEFAULTS.score();

    @Option(names = "--alpha", paramLabel = "A",
            description = "Pseudo-count of the dirichlet score, or equivalent sample size of bdeu (1 when not given).")
    Double alpha;

    @Option(names = "--cpt-prior", paramLabel = "PRIOR",
            description = "CPT estimation: <seen|all>:<alpha>[:<stay|marginal>]; seen puts pseudo-counts only on the "
                    + "values seen after a parent configuration, stay keeps an unseen configuration's node value "
                    + "(default: ${DEFAULT-VALUE}).")
    String cptPrior = ModelSettings.DEFAULTS.cptPrior();

    @Option(names = "--motion-prior", paramLabel = "KAPPA",
            description = "Pseudo-samples of the motion prior in the CPT of Q_t1 of the grid and refined models "
                    + "(the robot's displacements applied to the log's positions, stopped by the free space the log "
                    + "shows), with Q_t always a parent of Q_t1; 0 leaves K2's DBNs as they are. The paper's "
                    + "qualitative model never has it "
                    + "(default: ${DEFAULT-VALUE}).")
    double motionPrior = ModelSettings.DEFAULTS.motionPrior();

    @Option(names = "--motion-lattice", paramLabel = "W",
            description = "Weight, in positions, of an even lattice over a state's free box (where the occupancy map "
                    + "shows no obstacle) mixed into the motion prior's starting points, so that a state with few "
                    + "positions does not move by chance where they lie; 0: the log's positions alone "
                    + "(default: ${DEFAULT-VALUE}).")
    double motionLattice = ModelSettings.DEFAULTS.motionLattice();

    @Option(names = "--epsilon", paramLabel = "EPS",
            description = "Value iteration: the greedy policy is EPS-optimal (default: ${DEFAULT-VALUE}).")
    double epsilon = ModelSettings.DEFAULTS.epsilon();

    @Option(names = "--sweep", paramLabel = "SWEEP",
            description = "Value iteration sweep: jacobi or gauss-seidel (default: ${DEFAULT-VALUE}).")
    String sweep = ModelSettings.DEFAULTS.sweep();

    /** The settings these flags give. */
    public ModelSettings settings() {
        return new ModelSettings(abstraction.settings(), maxParents, score, alpha, cptPrior, motionPrior, motionLattice,
                epsilon, sweep);
    }
}
