package io.github.qualmdp.cli;

import io.github.qualmdp.job.Flags;
import picocli.CommandLine.Option;

/**
 * {@code --force}, declared once for every command that writes: what it lets a command replace
 * differs (a folder that qualmdp did not write, an existing file, the figures of a folder), so its
 * description is the command's, looked up in the {@code Help} resource bundle under
 * {@code qualmdp.<command>.force}; {@link #FOLDER} is the one for a run folder and the fallback.
 */
public final class ForceFlag {
    /** The name of the option. */
    public static final String NAME = Flags.FORCE;

    /** What {@code --force} does for a command that writes a run folder. */
    static final String FOLDER = "Write into a folder that qualmdp did not write (its files are never deleted; those "
            + "of the same names are overwritten).";

    @Option(names = NAME, descriptionKey = "force", description = FOLDER)
    boolean force;
}
