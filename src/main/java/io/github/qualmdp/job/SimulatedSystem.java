package io.github.qualmdp.job;

import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.mdp.Discount;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.ScenarioWriter;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.DynamicSystem;
import io.github.qualmdp.sim.RobotSystem;
import io.github.qualmdp.sim.World;
import io.github.qualmdp.sim.control.ControlFamilies;
import io.github.qualmdp.sim.control.ControlSystem;

import java.util.Objects;

/**
 * The system a job explores, learns and scores policies in: the robot world of a scenario
 * ({@link Robot}) or a control task of a family ({@link Control}); both are a
 * {@code sim.DynamicSystem} (docs/architecture.md §2b). The robot world brings what only it has
 * (a scenario file, an oracle cache, the area figures); a job asks for those by kind.
 */
public sealed interface SimulatedSystem permits SimulatedSystem.Robot, SimulatedSystem.Control {
    /** The scenario a run or an exploration takes when none is named. */
    String DEFAULT_SCENARIO = Scenarios.DEFAULT;

    /** The system's name (the run folder's default name). */
    String name();

    /** The system behind the seam: what exploration and evaluation step. */
    DynamicSystem dynamics();

    /** The discount the system is solved and scored at. */
    double discount();

    /** Transitions an exploration takes when none are given. */
    int defaultTransitions();

    /** Steps per exploration episode when none are given. */
    int defaultEpisodeLength();

    /** Exploration seed when none is given. */
    long defaultSeed();

    /** Where {@link #defaultTransitions()} comes from, as an error names it. */
    String transitionsOrigin();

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

        /**
         * The robot world of scenario {@code s} (a generated world, say), its discount replaced by
         * {@code discount} unless that is null; {@link #scenarioJson()} is the scenario written out.
         */
        public static Robot of(Scenario s, Double discount) {
            if (discount != null) {
                try {
                    s = s.withDiscount(Discount.check("--discount", discount));
                } catch (IllegalArgumentException e) {
                    throw new InvalidInputException(e.getMessage());
                }
            }
            return new Robot(s, ScenarioWriter.json(s));
        }

        @Override
        public String name() {
            return scenario.name();
        }

        @Override
        public DynamicSystem dynamics() {
            return new RobotSystem(new World(scenario));
        }

        @Override
        public double discount() {
            return scenario.discount();
        }

        @Override
        public int defaultTransitions() {
            return scenario.exploration().transitions();
        }

        @Override
        public int defaultEpisodeLength() {
            return scenario.exploration().episodeLength();
        }

        @Override
        public long defaultSeed() {
            return scenario.exploration().seed();
        }

        @Override
        public String transitionsOrigin() {
            return "the scenario's exploration.transitions";
        }
    }

    /**
     * A control system of a family ({@code pendulum}, {@code mountain-car}, ...), with the discount
     * it is solved and scored at.
     *
     * @param system   the system, its constants drawn from its seed
     * @param discount the discount (the family's unless a setting replaced it)
     */
    record Control(ControlSystem system, double discount) implements SimulatedSystem {
        public Control {
            Objects.requireNonNull(system, "system");
            Discount.check("discount", discount);
        }

        /** {@code system} at its family's discount. */
        public Control(ControlSystem system) {
            this(system, system.discount());
        }

        /**
         * The system of {@code spec}, {@code FAMILY:SEED} ({@code pendulum:3}), at {@code discount}
         * unless that is null (then its family's).
         *
         * @throws InvalidInputException naming the families, or the seed, when {@code spec} is not one
         */
        public static Control parse(String spec, Double discount) {
            int colon = spec.indexOf(':');
            String family = colon < 0 ? spec.strip() : spec.substring(0, colon).strip();
            if (!ControlFamilies.names().contains(family)) {
                throw new InvalidInputException("--system " + spec + ": unknown family '" + family
                        + "', expected FAMILY:SEED with FAMILY one of " + String.join(", ", ControlFamilies.names()));
            }
            long seed;
            try {
                seed = Long.parseLong(colon < 0 ? "" : spec.substring(colon + 1).strip());
            } catch (NumberFormatException e) {
                throw new InvalidInputException("--system " + spec + ": expected FAMILY:SEED with SEED a whole number, "
                        + "e.g. " + family + ":1");
            }
            ControlSystem c = ControlFamilies.system(family, seed);
            if (discount == null) {
                return new Control(c);
            }
            try {
                return new Control(c, Discount.check("--discount", discount));
            } catch (IllegalArgumentException e) {
                throw new InvalidInputException(e.getMessage());
            }
        }

        /** Transitions a control system's exploration takes when none are given. */
        public static final int DEFAULT_TRANSITIONS = 20_000;

        @Override
        public String name() {
            return system.name();
        }

        @Override
        public DynamicSystem dynamics() {
            return system;
        }

        @Override
        public int defaultTransitions() {
            return DEFAULT_TRANSITIONS;
        }

        @Override
        public int defaultEpisodeLength() {
            return system.episodeLength();
        }

        @Override
        public long defaultSeed() {
            return system.seed();
        }

        @Override
        public String transitionsOrigin() {
            return "the default of a control system";
        }
    }
}
