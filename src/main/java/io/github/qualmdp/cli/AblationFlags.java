package io.github.qualmdp.cli;

import picocli.CommandLine.Option;

/**
 * {@code --ablation}: with refinement, also refine with each criterion alone and score it against
 * the oracle. A mixin of the commands that have a simulator ({@code run}, {@code compare}), apart
 * from {@link RefineFlags}, which {@code learn} shares.
 */
public final class AblationFlags {
    @Option(names = "--ablation", description = "With refinement: also refine with each criterion alone and report the ablation table.")
    boolean ablation;
}
