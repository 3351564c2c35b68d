package io.github.qualmdp.job;

import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.mdp.Discount;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.ScenarioWriter;
import io.github.qualmdp.scenario.Scenarios;

import java.util.Objects;

/**
 * The system a {@link RunJob} explores, learns and scores policies in. Today it is always the robot
 * world of a scenario ({@link Robot}); a control system ({@code sim.DynamicSystem}) is the next kind,
 * added as another record here and a case in {@link RunJob}.
 */
public sealed interface SimulatedSystem permits SimulatedSystem.Robot {
    /** The scenario a run or an exploration takes when none is named. */
    String DEFAULT_SCENARIO = Scenarios.DEFAULT;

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

        /**
         * The robot world of {@code scenario} (a file or a bundled name), its discount replaced by
         * {@code discount} unless that is null; {@link #scenarioJson()} is the file's text, or the
         * scenario rewritten when the discount changed it.
         */
        public static Robot load(String scenario, Double discount) {
            Scenario s = Scenarios.load(scenario);
            if (discount == null) {
                return new Robot(s, Scenarios.text(scenario));
            }
            try {
                s = s.withDiscount(Discount.check("--discount", discount));
            } catch (IllegalArgumentException e) {
                throw new InvalidInputException(e.getMessage());
            }
            return new Robot(s, ScenarioWriter.json(s));
        }

        @Override
        public String name() {
            return scenario.name();
        }
    }
}
