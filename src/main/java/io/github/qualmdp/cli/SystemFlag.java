package io.github.qualmdp.cli;

import io.github.qualmdp.job.SimulatedSystem;
import io.github.qualmdp.sim.control.ControlFamilies;

import java.util.Iterator;

import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;

/**
 * {@code --system FAMILY:SEED}: a control system instead of a scenario's robot world, for
 * {@code run} and {@code explore}. The families in its help come from {@link ControlFamilies}, so
 * that a new family is listed where it is declared.
 */
final class SystemFlag {
    @Option(names = "--system", paramLabel = "FAMILY:SEED", completionCandidates = Families.class,
            description = "A control system instead of a scenario's robot world: FAMILY one of ${COMPLETION-CANDIDATES}, "
                    + "its constants drawn from SEED, e.g. pendulum:3. It brings its own discount, episode length and "
                    + "oracle grid, and explores " + SimulatedSystem.Control.DEFAULT_TRANSITIONS + " transitions unless "
                    + "--transitions (default: none, the scenario's robot world).")
    String system;

    /**
     * The system asked for: {@code --system}'s control system, else the robot world of
     * {@code scenario} (the positional, or its default); both given on the command line is a usage error.
     */
    SimulatedSystem resolve(CommandSpec spec, String scenario, Double discount) {
        if (system == null) {
            return SimulatedSystem.Robot.load(scenario, discount);
        }
        if (spec.commandLine().getParseResult().hasMatchedPositional(0)) {
            throw new ParameterException(spec.commandLine(), "give a SCENARIO or --system, not both");
        }
        return SimulatedSystem.Control.parse(system, discount);
    }

    /** The control families' names, for the help. */
    static final class Families implements Iterable<String> {
        @Override
        public Iterator<String> iterator() {
            return ControlFamilies.names().iterator();
        }
    }
}
