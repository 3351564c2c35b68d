package io.github.qualmdp.cli;

import io.github.qualmdp.job.Flags;

import org.junit.jupiter.api.Test;

import picocli.CommandLine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;

/** The names the viewer and the jobs spell the command line by are the command line's own. */
class FlagsTest {
    @Test
    void theMainClassAndEveryOptionNameOfFlagsAreTheCommandLines() throws IllegalAccessException {
        assertEquals(Main.class.getName(), Flags.MAIN_CLASS);
        CommandLine run = Cli.commandLine().getSubcommands().get(Flags.RUN);
        assertNotNull(run, "no command " + Flags.RUN);
        for (java.lang.reflect.Field f : Flags.class.getFields()) {
            String name = (String) f.get(null);
            if (name.startsWith("--")) {
                assertNotNull(run.getCommandSpec().findOption(name), "run has no option " + name);
            }
        }
    }

    @Test
    void forceAndGridCellAreDeclaredOnce() {
        assertEquals(Flags.FORCE, ForceFlag.NAME);
        assertEquals(Flags.GRID_CELL, GridCellFlag.NAME);
        for (String c : new String[] {"explore", "abstract", "learn", "run", "act", "figures", "generate"}) {
            CommandLine.Model.OptionSpec force = Cli.commandLine().getSubcommands().get(c).getCommandSpec()
                    .findOption(Flags.FORCE);
            assertNotNull(force, c + " --force");
            assertEquals(ForceFlag.class, ((java.lang.reflect.Field) force.userObject()).getDeclaringClass(), c);
        }
    }
}
