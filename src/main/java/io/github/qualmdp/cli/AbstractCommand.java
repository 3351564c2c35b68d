package io.github.qualmdp.cli;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.TransitionIO;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.OutputFiles;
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
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code qualmdp abstract}: steps 1 to 6 on a log. Writes into the output folder
 * {@code reward.arff}, {@code qualified.arff}, {@code qualified-<action>.arff}, {@code qtree.txt}
 * and last {@code qtree.json}, which marks the folder as this command's: a folder that is empty,
 * missing or holds {@code qtree.json} is (re)written file by file; any other non-empty folder
 * needs {@code --force}.
 */
@Command(name = "abstract", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = {"Learns the reward tree (J48) and the Q-tree from a transition log, discretizes the other",
            "continuous variables and writes the qualified data sets (steps 1-6) for K2 and the Weka GUI."})
public final class AbstractCommand implements Callable<Integer> {
    /** The marker file of an output folder written by this command. */
    public static final String MARKER = "qtree.json";

    @Spec
    CommandSpec spec;

    @Option(names = "--data", required = true, paramLabel = "LOG", description = "Transition log, ARFF or CSV.")
    Path data;

    @Option(names = "--reward-vars", split = ",", paramLabel = "VAR",
            description = "Numeric state variables the reward tree may split on (default: every numeric one).")
    List<String> rewardVars = new ArrayList<>();

    @Option(names = "--discretize", paramLabel = "VAR=CUTS",
            description = {"Discretizer of a numeric variable outside the reward tree: VAR=c1,c2,… (cut points;",
                "bins x<=c1, c1<x<=c2, …) or VAR=#N (N equal-width bins over the observed range). Repeatable;",
                "default #" + Abstraction.DEFAULT_BINS + "."})
    List<String> discretize = new ArrayList<>();

    @Option(names = "--j48-min-leaf", paramLabel = "M", description = "J48 -M: minimum instances per leaf (default: ${DEFAULT-VALUE}).")
    int minLeaf = J48Options.DEFAULTS.minLeaf();

    @Option(names = "--j48-unpruned", negatable = true, defaultValue = "true", fallbackValue = "true",
            description = "J48 -U: unpruned tree (default); --no-j48-unpruned prunes.")
    boolean unpruned;

    @Option(names = "--j48-pruned", description = "Same as --no-j48-unpruned.")
    boolean pruned;

    @Option(names = "--j48-confidence", paramLabel = "C", description = "J48 -C: pruning confidence (implies pruning; default 0.25).")
    Double confidence;

    @Option(names = "--j48-mdl", negatable = true, defaultValue = "false", fallbackValue = "true",
            description = "J48's MDL correction of numeric splits (default off, i.e. -J).")
    boolean mdl;

    @Option(names = "--j48-no-mdl", description = "Same as --no-j48-mdl (the default).")
    boolean noMdl;

    @Option(names = "--j48-split-at-data-value", description = "Move split points to a data value as J48 does by default (default: midpoints).")
    boolean splitAtDataValue;

    @Option(names = "--reward-classes", paramLabel = "N",
            description = "Most reward classes before binning distinct rewards by 1-D k-means (default: ${DEFAULT-VALUE}).")
    int rewardClasses = RewardTree.DEFAULT_MAX_CLASSES;

    @Option(names = "--out", required = true, paramLabel = "DIR", description = "Output folder.")
    Path out;

    @Option(names = "--force", description = "Write into a non-empty folder that holds no " + MARKER + ".")
    boolean force;

    @Override
    public Integer call() {
        PrintWriter w = spec.commandLine().getOut();
        J48Options j48 = j48Options();
        if (rewardClasses < 1) {
            throw new InvalidInputException("--reward-classes must be at least 1, got " + rewardClasses);
        }
        List<Discretizer.Spec> specs = new ArrayList<>();
        for (String d : discretize) {
            try {
                specs.add(Discretizer.parse(d));
            } catch (IllegalArgumentException e) {
                throw new InvalidInputException("--discretize: " + e.getMessage());
            }
        }
        TransitionDataset log = TransitionIO.read(data);
        RewardTree tree;
        Abstraction abs;
        try {
            RewardTree.resolveVariables(log.schema(), rewardVars);
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException(data + ": --reward-vars: " + e.getMessage());
        }
        tree = RewardTree.learn(log, rewardVars, rewardClasses, j48);
        QTree q = tree.qtree();
        try {
            abs = Abstraction.build(log, q, specs);
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException(data + ": --discretize: " + e.getMessage());
        }
        QualifiedDataset qd = abs.qualify(log);
        OutputFiles.prepareFolder(out, MARKER, force);
        WekaExports.writeReward(tree, out.resolve("reward.arff"), true);
        WekaExports.writeQualified(qd, out.resolve("qualified.arff"), true);
        WekaExports.writePerAction(qd, out, true);
        OutputFiles.writeString(out.resolve("qtree.txt"), true, QTreeText.format(q));
        QTreeJson.write(q, out.resolve(MARKER), true);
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

    private J48Options j48Options() {
        boolean u = unpruned && !pruned && confidence == null;
        boolean useMdl = mdl && !noMdl;
        try {
            return new J48Options(u, confidence == null ? 0.25 : confidence, minLeaf, useMdl, splitAtDataValue);
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException("J48 options: " + e.getMessage());
        }
    }
}
