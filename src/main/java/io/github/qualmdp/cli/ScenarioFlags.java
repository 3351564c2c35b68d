package io.github.qualmdp.cli;

import io.github.qualmdp.mdp.Discount;

import picocli.CommandLine.Option;

/**
 * The words every command uses for a scenario: a scenario is always the positional
 * {@code SCENARIO} (a file or a bundled name, described by {@link #SCENARIO}), and
 * {@code --discount} overrides its discount (one name, one default, one range check:
 * {@link Discount}). A mixin of run, compare and evaluate.
 */
public final class ScenarioFlags {
    /** The description of a positional SCENARIO. */
    public static final String SCENARIO = "Scenario file or bundled name (one-goal, multi-goal, goals-and-pits, mixed, u-trap, "
            + "many-goals, walls-with-gaps)";

    @Option(names = "--discount", paramLabel = "GAMMA",
            description = "Discount factor in (0, 1) (default: the scenario's discount, " + Discount.DEFAULT
                    + " when its file gives none).")
    Double discount;
}
