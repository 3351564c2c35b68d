package io.github.qualmdp.cli;

import io.github.qualmdp.job.ActJob;
import io.github.qualmdp.learn.PolicyStream;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.concurrent.Callable;

import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code qualmdp act}: a learned model's policy on given continuous states, answered by the
 * {@link ActJob}: a states CSV in, the same rows with an {@code action} column out; or one
 * {@code --state}, answered by the action's name.
 */
@Command(name = "act", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = {"Answers a learned policy's action for continuous states.",
            "%nStates come from a CSV file whose header names each state variable once (x,y,boundX,boundY or "
                + "x_t,…, any order, other columns kept) or from --state x=1.2,y=3.4,boundX=none,boundY=none. The "
                + "output repeats each row with an action column added (for --state: the action alone). A state "
                + "outside the model's domain or with an infinite value is refused, naming its line and column, "
                + "unless --clip is given.%n",
            "With --stream, states come from standard input (a header line, then one state a line) and each line is "
                + "answered by its action alone, flushed at once, until the end of input; a bad line is answered ? "
                + "(and named on standard error) and the stream goes on, unless --strict. Exit 0 when every line "
                + "got an action, 2 when one was answered ?.%n"})
public final class ActCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Option(names = "--model", required = true, paramLabel = "MODEL", description = "A model.json written by run or learn.")
    Path model;

    @ArgGroup(exclusive = true, multiplicity = "1")
    Input input;

    static final class Input {
        @Option(names = "--states", paramLabel = "CSV", description = "States to answer, one per line after a header.")
        Path states;

        @Option(names = "--state", paramLabel = "VAR=VALUE,…", description = "One state, e.g. x=1.2,y=3.4,boundX=none,boundY=none.")
        String state;

        @Option(names = "--stream", description = "Read a header and then one state a line from standard input, until "
                + "its end, and answer each line with its action alone, at once: for a control loop, which pays the "
                + "start-up once. A bad line is answered ? and described on standard error (line and column).")
        boolean stream;
    }

    @Option(names = "--strict", description = "With --stream: stop at the first bad line (exit 2) instead of answering "
            + "it ? and going on. Off by default, so that one bad reading does not stop a robot's controller.")
    boolean strict;

    @Option(names = "--out", paramLabel = "FILE", description = "Where to write the answers (default: standard output); "
            + "written atomically, so nothing is written on an error.")
    Path out;

    @Mixin
    ForceFlag force = new ForceFlag();

    @Option(names = "--clip", description = "Clip states outside the model's domain to it (and infinite values of "
            + "discretized variables to their outermost bin) instead of refusing them; says how many were clipped.")
    boolean clip;

    @Override
    public Integer call() {
        ActJob job = new ActJob(new ActJob.Settings(model, input.states, input.state, out, force.force, clip,
                input.stream, strict));
        if (input.stream) {
            return stream(job);
        }
        ActJob.Result r = job.run(spec.commandLine().getOut());
        spec.commandLine().getOut().flush();
        PrintWriter err = spec.commandLine().getErr();
        if (input.state != null) {
            if (r.clipped() > 0) {
                err.println("qualmdp: act: clipped the state to the model's domain");
            }
            return 0;
        }
        if (r.clipped() > 0) {
            err.printf("qualmdp: act: clipped %d of %d rows to the model's domain%n", r.clipped(), r.rows());
        }
        err.flush();
        return 0;
    }

    /** Exit 0 when every line got an action, 2 when some were answered ? (the input was at fault). */
    private int stream(ActJob job) {
        PrintWriter err = spec.commandLine().getErr();
        PolicyStream.Answered a = job.stream(System.in, spec.commandLine().getOut(), err);
        if (a.clipped() > 0) {
            err.printf("qualmdp: act: clipped %d of %d rows to the model's domain%n", a.clipped(), a.rows() + a.bad());
        }
        if (a.bad() > 0) {
            err.printf("qualmdp: act: answered %d of %d lines ? (each named above)%n", a.bad(), a.rows() + a.bad());
        }
        err.flush();
        return a.bad() > 0 ? Cli.BAD_INPUT : 0;
    }
}
