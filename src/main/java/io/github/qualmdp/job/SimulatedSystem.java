package io.github.qualmdp.job;

import io.github.qualmdp.scenario.Scenario;

import java.util.Objects;

/**
 * The system a {@link RunJob} explores, learns and scores policies in. Today it is always the robot
 * world of a scenario ({@link Robot}); a control system ({@code sim.DynamicSystem}) is the next kind,
 * added as another record here and a case in {@link RunJob}.
 */
public sealed interface SimulatedSystem permits SimulatedSystem.Robot {
    /** The system's name (the run folder's default name). */
    String name();

    /**
     * The robot world of scenario {@code scenario}.
     *
     * @param scenario     the scenario, with any discount given on the command line applied
     * @param scenarioJson the text the run folder keeps as {@code scenario.json}: the scenario file's own,
     *                     or the scenario rewritten when a setting changed it
     */
    record Robot(Scenario scenario, String scenarioJson) implements SimulatedSystem {
        public Robot {
            Objects.requireNonNull(scenario, "scenario");
            Objects.requireNonNull(scenarioJson, "scenarioJson");
        }

        @Override
        public String name() {
            return scenario.name();
        }
    }
}
