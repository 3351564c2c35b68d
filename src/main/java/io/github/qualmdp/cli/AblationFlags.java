package io.github.qualmdp.cli;

import io.github.qualmdp.eval.Ablation;
import io.github.qualmdp.eval.Experiment;

import java.util.List;

import picocli.CommandLine.Option;

/**
 * {@code --ablation}: with refinement, also refine with each criterion alone and score it against
 * the oracle. A mixin of the commands that have a simulator ({@code run}, {@code compare}), apart
 * from {@link RefineFlags}, which {@code learn} shares.
 */
public final class AblationFlags {
    @Option(names = "--ablation", description = "With refinement: also refine with each criterion alone and report the ablation table.")
    boolean ablation;

    /** The ablation rows of {@code o} when {@code --ablation} and refinement were asked for, else null. */
    List<Ablation.Row> ablation(Experiment.Outcome o, Experiment.Settings st) {
        if (!ablation || st.refine() == null) {
            return null;
        }
        return Ablation.run(o, st, st.refine());
    }
}
