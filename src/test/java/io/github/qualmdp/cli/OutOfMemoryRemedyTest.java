package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.junit.jupiter.api.Test;

import picocli.CommandLine;

/** The out-of-memory line's remedy names only options of the command that failed. */
class OutOfMemoryRemedyTest {
    @Test
    void everyOptionTheRemedyNamesIsAnOptionOfItsCommand() {
        CommandLine cl = Cli.commandLine();
        int named = 0;
        for (String name : new String[] {"learn", "run", "compare", "evaluate", "abstract", "explore", "act"}) {
            CommandLine.Model.CommandSpec spec = cl.getSubcommands().get(name).getCommandSpec();
            String less = Cli.less(spec);
            Matcher m = Pattern.compile("--[a-z0-9-]+").matcher(less);
            while (m.find()) {
                String opt = m.group();
                boolean has = spec.findOption(opt) != null
                        || opt.startsWith("--no-") && spec.findOption("--" + opt.substring(5)) != null;
                assertTrue(has, name + " has no " + opt + ": " + less);
                named++;
            }
            if (name.equals("learn")) {
                assertFalse(less.contains("--transitions") || less.contains("--oracle-cell"), less);
                assertTrue(less.contains("--grid-cell") && less.contains("a smaller log"), less);
            }
            if (name.equals("run")) {
                assertTrue(less.contains("--transitions") && less.contains("--oracle-cell"), less);
            }
        }
        assertTrue(named > 5, named + " options named in all");
    }
}
