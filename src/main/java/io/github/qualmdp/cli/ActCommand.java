package io.github.qualmdp.cli;

import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.learn.ModelJson;
import io.github.qualmdp.learn.PolicyQueries;

import java.io.BufferedWriter;
import java.io.PrintWriter;
import java.io.Writer;
import java.nio.file.Path;
import java.util.concurrent.Callable;

import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code qualmdp act}: a learned model's policy on given continuous states (DESIGN.md §3), parsed
 * and printed here, answered by {@link PolicyQueries}: a states CSV in, the same rows with an
 * {@code action} column out; or one {@code --state}, answered by the action's name.
 */
@Command(name = "act", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = {"Answers a learned policy's action for continuous states.",
            "%nStates come from a CSV file whose header names each state variable once (x,y,boundX,boundY or "
                + "x_t,…, any order, other columns kept) or from --state x=1.2,y=3.4,boundX=none,boundY=none. The "
                + "output repeats each row with an action column added (for --state: the action alone). A state "
                + "outside the model's domain or with an infinite value is refused, naming its line and column, "
                + "unless --clip is given.%n"})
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
    }

    @Option(names = "--out", paramLabel = "FILE", description = "Where to write the answers (default: standard output); "
            + "written atomically, so nothing is written on an error.")
    Path out;

    @Option(names = "--force", description = "Overwrite an existing --out file.")
    boolean force;

    @Option(names = "--clip", description = "Clip states outside the model's domain to it (and infinite values of "
            + "discretized variables to their outermost bin) instead of refusing them; says how many were clipped.")
    boolean clip;

    @Override
    public Integer call() {
        if (out != null) {
            java.util.Map<String, java.nio.file.Path> inputs = new java.util.LinkedHashMap<>();
            inputs.put("--states", input.states);
            inputs.put("--model", model);
            OutputFiles.checkWritable(out, force, inputs);
        }
        PolicyQueries q = new PolicyQueries(ModelJson.readPolicy(model), clip);
        PrintWriter err = spec.commandLine().getErr();
        if (input.state != null) {
            PolicyQueries.State s = q.parseState(input.state, "--state");
            String answer = q.action(s.values()) + "\n";
            if (out == null) {
                spec.commandLine().getOut().print(answer);
                spec.commandLine().getOut().flush();
            } else {
                OutputFiles.writeString(out, force, answer);
            }
            if (s.clipped()) {
                err.println("qualmdp: act: clipped the state to the model's domain");
            }
            return 0;
        }
        PolicyQueries.Answered[] done = new PolicyQueries.Answered[1];
        if (out == null) {
            Writer w = new BufferedWriter(spec.commandLine().getOut(), 1 << 16);
            done[0] = q.answer(input.states, w);
            spec.commandLine().getOut().flush();
        } else {
            OutputFiles.writeText(out, force, w -> done[0] = q.answer(input.states, new BufferedWriter(w, 1 << 16)));
        }
        if (done[0].clipped() > 0) {
            err.printf("qualmdp: act: clipped %d of %d rows to the model's domain%n", done[0].clipped(), done[0].rows());
        }
        err.flush();
        return 0;
    }
}
