package io.github.qualmdp.cli;

import io.github.qualmdp.data.LogFormat;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.TransitionIO;
import io.github.qualmdp.eval.RunRecords;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.files.RunFolder;
import io.github.qualmdp.learn.Learner;
import io.github.qualmdp.learn.Limits;
import io.github.qualmdp.qtree.Abstraction;
import io.github.qualmdp.qtree.Discretizer;
import io.github.qualmdp.qtree.J48Options;
import io.github.qualmdp.qtree.QTree;
import io.github.qualmdp.qtree.QTreeJson;
import io.github.qualmdp.qtree.QTreeText;
import io.github.qualmdp.qtree.QualifiedDataset;
import io.github.qualmdp.qtree.RewardTree;
import io.github.qualmdp.qtree.WekaExports;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code qualmdp abstract}: steps 1 to 6 on a log. Writes into the output folder
 * {@code reward.arff}, {@code qualified.arff}, {@code qualified-<action>.arff}, {@code qtree.txt}
 * and {@code qtree.json}, and last its record {@code run.json} with the manifest of these files
 * (a {@link RunFolder}: an earlier qualmdp folder is replaced, any other non-empty folder needs
 * {@code --force}).
 */
@Command(name = "abstract", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = {"Steps 1-6: the reward tree, the Q-tree and the qualified data sets.",
            "%nLearns the reward tree with J48 and the Q-tree from a transition log, discretizes the other "
                + "continuous variables and writes reward.arff, qualified.arff, qualified-<action>.arff, qtree.txt "
                + "and qtree.json for K2 and the Weka GUI.%n"})
public final class AbstractCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Option(names = "--data", required = true, paramLabel = "LOG", description = "Transition log, ARFF or CSV.")
    Path data;

    @Mixin
    AbstractionFlags flags = new AbstractionFlags();

    @Mixin
    LogFlags logFlags = new LogFlags();

    @Option(names = "--out", required = true, paramLabel = "DIR", description = "Output folder.")
    Path out;

    @Option(names = "--force", description = "Write into a folder that qualmdp did not write (its files are never "
            + "deleted; those of the same names are overwritten).")
    boolean force;

    @Override
    public Integer call() {
        PrintWriter w = spec.commandLine().getOut();
        J48Options j48 = flags.j48();
        int rewardClasses = flags.rewardClasses();
        List<String> rewardVars = flags.rewardVars();
        List<Discretizer.Spec> specs = flags.discretizers();
        Limits limits = flags.limits();
        OutputFiles.checkFolder(out);
        LogFormat format = logFlags.format();
        TransitionDataset log = TransitionIO.read(data, format, note -> {
            spec.commandLine().getErr().println("qualmdp: warning: " + data + ": " + note);
            spec.commandLine().getErr().flush();
        });
        RewardTree tree;
        Abstraction abs;
        try {
            RewardTree.resolveVariables(log.schema(), rewardVars);
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException(data + ": --reward-vars: " + e.getMessage());
        }
        Learner.checkInputs(log.schema(), rewardVars, rewardClasses, specs, limits);
        tree = RewardTree.learn(log, rewardVars, rewardClasses, j48);
        QTree q = tree.qtree();
        try {
            abs = Abstraction.build(log, q, specs);
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException(data + ": --discretize: " + e.getMessage());
        }
        Learner.checkAbstraction(abs, limits);
        QualifiedDataset qd = abs.qualify(log);
        List<String> files = new ArrayList<>(List.of(RunFolder.REWARD_ARFF, RunFolder.QUALIFIED_ARFF));
        qd.actions().forEach(a -> files.add(RunFolder.qualified(a)));
        files.addAll(List.of(RunFolder.QTREE_TXT, RunFolder.QTREE_JSON));
        String sha = TransitionIO.sha256(data);
        try (RunFolder.Session folder = RunFolder.open(out, "abstract", RunFolder.RECORD, files, force, List.of(data))) {
            WekaExports.writeReward(tree, folder.file(RunFolder.REWARD_ARFF), true);
            WekaExports.writeQualified(qd, folder.file(RunFolder.QUALIFIED_ARFF), true);
            qd.actions().forEach(a -> folder.file(RunFolder.qualified(a)));
            WekaExports.writePerAction(qd, out, true);
            OutputFiles.writeString(folder.file(RunFolder.QTREE_TXT), true, QTreeText.format(q));
            QTreeJson.write(q, folder.file(RunFolder.QTREE_JSON), true);
            folder.commit(RunRecords.abstraction(data.toString(), sha, log.size(), format));
        }
        w.printf("%d transitions, reward variables %s, %d reward classes, J48 %s%n", log.size(), tree.variables(),
                tree.classes().size(), j48.wekaOptions());
        w.printf("Q-tree: %d q-states, depth %d%n", q.size(), q.depth());
        for (Discretizer d : abs.discretizers()) {
            w.printf("discretized %s into %d bins %s%n", d.variable(), d.bins(), d.values());
        }
        w.printf("factors %s; wrote %s%n", abs.factors().stream().map(f -> f.name() + "(" + f.cardinality() + ")")
                .toList(), out);
        w.flush();
        return 0;
    }
}
