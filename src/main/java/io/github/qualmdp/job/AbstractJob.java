package io.github.qualmdp.job;

import io.github.qualmdp.data.LogFormat;
import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.data.TransitionIO;
import io.github.qualmdp.eval.RunRecords;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.files.RunFolder;
import io.github.qualmdp.files.RunLayout;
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

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * Steps 1 to 6 on a log: the reward tree, the Q-tree and the qualified data sets, the use case of
 * {@code qualmdp abstract}. Writes into the output folder {@code reward.arff}, {@code qualified.arff},
 * {@code qualified-<action>.arff}, {@code qtree.txt} and {@code qtree.json}, and last its record
 * {@code run.json} with the manifest of these files (a {@link RunFolder}).
 */
public final class AbstractJob {
    /**
     * What to abstract and where to write.
     *
     * @param data          the transition log
     * @param format        how to read it
     * @param out           the output folder
     * @param force         write into a folder that qualmdp did not write
     * @param rewardVars    variables the reward tree may split on (empty: every numeric one)
     * @param rewardClasses most reward classes, at least 1
     * @param j48           J48's settings
     * @param discretizers  the discretizers of variables outside the reward tree
     * @param limits        the size limits
     */
    public record Settings(Path data, LogFormat format, Path out, boolean force, List<String> rewardVars,
                           int rewardClasses, J48Options j48, List<Discretizer.Spec> discretizers, Limits limits) {
        public Settings {
            Objects.requireNonNull(data, "data");
            Objects.requireNonNull(format, "format");
            Objects.requireNonNull(out, "out");
            Objects.requireNonNull(j48, "j48");
            Objects.requireNonNull(limits, "limits");
            rewardVars = List.copyOf(rewardVars);
            discretizers = List.copyOf(discretizers);
            if (rewardClasses < 1) {
                throw new InvalidInputException("--reward-classes must be at least 1, got " + rewardClasses);
            }
        }

        /** The settings of abstraction settings {@code a}, each checked. */
        public static Settings of(Path data, LogSettings log, Path out, boolean force, AbstractionSettings a) {
            J48Options j48 = a.j48();
            int classes = a.checkedRewardClasses();
            List<Discretizer.Spec> specs = a.discretizers();
            Limits limits = a.sizeLimits();
            return new Settings(data, log.format(), out, force, a.rewardVars(), classes, j48, specs, limits);
        }
    }

    /** A discretized variable: its name, its bins and their values. */
    public record Bins(String variable, int bins, List<String> values) {
        public Bins {
            values = List.copyOf(values);
        }
    }

    /**
     * What was abstracted: the folder, the rows, the reward tree's variables and classes, J48's options
     * as Weka spells them, the Q-tree's size and depth, the discretized variables and the factors
     * ({@code name(cardinality)}).
     */
    public record Result(Path folder, int rows, List<String> rewardVariables, int rewardClasses, String j48,
                         int qStates, int depth, List<Bins> discretized, List<String> factors) {
        public Result {
            rewardVariables = List.copyOf(rewardVariables);
            discretized = List.copyOf(discretized);
            factors = List.copyOf(factors);
        }
    }

    private final Settings st;
    private final Reporter reporter;

    public AbstractJob(Settings settings, Reporter reporter) {
        this.st = Objects.requireNonNull(settings, "settings");
        this.reporter = Objects.requireNonNull(reporter, "reporter");
    }

    /** Reads the log, abstracts it and writes the folder. */
    public Result run() {
        Path data = st.data();
        OutputFiles.checkFolder(st.out());
        TransitionDataset log = TransitionIO.read(data, st.format(), note -> reporter.warn(data + ": " + note));
        try {
            RewardTree.resolveVariables(log.schema(), st.rewardVars());
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException(data + ": --reward-vars: " + e.getMessage());
        }
        Learner.checkInputs(log.schema(), st.rewardVars(), st.rewardClasses(), st.discretizers(), st.limits());
        RewardTree tree = RewardTree.learn(log, st.rewardVars(), st.rewardClasses(), st.j48());
        QTree q = tree.qtree();
        Abstraction abs;
        try {
            abs = Abstraction.build(log, q, st.discretizers());
        } catch (IllegalArgumentException e) {
            throw new InvalidInputException(data + ": --discretize: " + e.getMessage());
        }
        Learner.checkAbstraction(abs, st.limits());
        QualifiedDataset qd = abs.qualify(log);
        write(log, tree, q, qd);
        List<Bins> bins = new ArrayList<>();
        for (Discretizer d : abs.discretizers()) {
            bins.add(new Bins(d.variable(), d.bins(), d.values()));
        }
        return new Result(st.out(), log.size(), tree.variables(), tree.classes().size(), st.j48().wekaOptions(),
                q.size(), q.depth(), bins,
                abs.factors().stream().map(f -> f.name() + "(" + f.cardinality() + ")").toList());
    }

    private void write(TransitionDataset log, RewardTree tree, QTree q, QualifiedDataset qd) {
        Path out = st.out();
        List<String> files = new ArrayList<>(List.of(RunLayout.REWARD_ARFF, RunLayout.QUALIFIED_ARFF));
        qd.actions().forEach(a -> files.add(RunLayout.qualified(a)));
        files.addAll(List.of(RunLayout.QTREE_TXT, RunLayout.QTREE_JSON));
        String sha = TransitionIO.sha256(st.data());
        try (RunFolder.Session folder = RunFolder.open(out, "abstract", RunLayout.RECORD, files, st.force(),
                List.of(st.data()))) {
            WekaExports.writeReward(tree, folder.file(RunLayout.REWARD_ARFF), true);
            WekaExports.writeQualified(qd, folder.file(RunLayout.QUALIFIED_ARFF), true);
            qd.actions().forEach(a -> folder.file(RunLayout.qualified(a)));
            WekaExports.writePerAction(qd, out, true);
            OutputFiles.writeString(folder.file(RunLayout.QTREE_TXT), true, QTreeText.format(q));
            QTreeJson.write(q, folder.file(RunLayout.QTREE_JSON), true);
            folder.commit(RunRecords.abstraction(st.data().toString(), sha, log.size(), st.format()));
        }
    }
}
