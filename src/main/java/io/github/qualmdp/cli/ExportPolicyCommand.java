package io.github.qualmdp.cli;

import io.github.qualmdp.job.ExportPolicyJob;

import java.nio.file.Path;
import java.util.concurrent.Callable;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code qualmdp export-policy}: a model's policy as a self-contained source file ({@link ExportPolicyJob}). */
@Command(name = "export-policy", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = {"Writes a learned policy as one self-contained source file with no dependency, for a controller "
                + "that runs no JVM: the Q-tree's nested <= tests, the discretizers and the action table.",
            "%nPython: action(state: dict, clip=False) -> str, state from variable names to values (a nominal "
                + "variable's value name). C: const char *qualmdp_action(const double *x) and qualmdp_action_clip, "
                + "x in the model's schema order, a nominal variable as its value's index. Java: a final class named "
                + "after the file with static action(double[]) and actionClipped(double[]). Each answers exactly as "
                + "act (and act --clip) and refuses what act refuses (None/NULL/exception); its header comment names "
                + "the variables, the model's SHA-256 and the qualmdp version.%n"})
public final class ExportPolicyCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Option(names = "--model", required = true, paramLabel = "MODEL", description = "A model.json written by run or learn.")
    Path model;

    @Option(names = "--lang", required = true, paramLabel = "LANG", description = "python, c or java.")
    String lang;

    @Option(names = "--out", required = true, paramLabel = "FILE", description = "The source file, written atomically "
            + "(for java, named after its class, e.g. QualmdpPolicy.java).")
    Path out;

    @Mixin
    ForceFlag force = new ForceFlag();

    @Override
    public Integer call() {
        ExportPolicyJob.Result r = new ExportPolicyJob(new ExportPolicyJob.Settings(model, lang, out, force.force)).run();
        spec.commandLine().getErr().printf("qualmdp: export-policy: wrote %s (%,d bytes: %d q-states, %d factored "
                + "states)%n", r.out(), r.bytes(), r.qStates(), r.states());
        spec.commandLine().getErr().flush();
        return 0;
    }
}
