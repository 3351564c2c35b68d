package io.github.qualmdp.cli;

import io.github.qualmdp.chart.Figures;
import io.github.qualmdp.chart.RunData;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.RunFolder;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code qualmdp figures DIR}: redraws the figures of any folder from its files: a run's or a log's
 * (from its models, scenario, oracle and diagnostics), or a comparison's (from {@code table.csv}).
 * In a folder qualmdp wrote, the record's manifest is updated ({@link RunFolder#amend}); in any
 * other folder an existing file of a figure's name is replaced only with {@code --force}.
 */
@Command(name = "figures", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = {"Redraws the figures of a folder (run, learn or compare) from its files.",
            "%nA run's or a log's folder gets its partition, reward tree, policy, value and coverage figures (and "
                + "with a scenario the area's, the oracle's and where each model loses against the oracle), a "
                + "comparison's its charts; the folder's record lists the new files.%n"})
public final class FiguresCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "DIR", description = "The folder whose figures to redraw.")
    Path dir;

    @Option(names = "--force", description = "Replace files of the figures' names in a folder qualmdp did not "
            + "write, or redraw a run folder whose files changed since.")
    boolean force;

    @Option(names = "--quiet", description = OutputFlags.QUIET)
    boolean quiet;

    @Override
    public Integer call() {
        if (!Files.isDirectory(dir)) {
            throw new InvalidInputException(dir + ": no such folder");
        }
        Progress progress = Progress.of(spec.commandLine().getErr(), quiet).live();
        boolean comparison = Files.isRegularFile(dir.resolve(RunFolder.TABLE_CSV))
                && !Files.isRegularFile(dir.resolve(RunFolder.MODEL));
        List<String> names = new ArrayList<>();
        List<String> drawn = new ArrayList<>();
        java.util.function.Supplier<List<Path>> writer;
        if (comparison) {
            drawn.addAll(RunFolder.comparisonFigures());
            names.addAll(drawn);
            writer = () -> Figures.writeComparisonFigures(dir.resolve(RunFolder.TABLE_CSV), dir);
        } else {
            RunData run = RunData.load(dir);
            drawn.addAll(Figures.runFigureFiles(run));
            names.addAll(drawn);
            names.addAll(RunFolder.runFigures(true, true, true, true, true));
            writer = () -> Figures.writeRunFigures(dir, run);
        }
        List<Path> written = new ArrayList<>();
        RunFolder.Status st = RunFolder.status(dir);
        try (io.github.qualmdp.learn.Stages.Stage x = progress.begin("figures", 0)) {
            if (st.ours()) {
                RunFolder.amend(dir, "figures", names, drawn, force, () -> {
                    written.addAll(writer.get());
                    return written;
                });
            } else {
                if (!force) {
                    for (String n : names) {
                        if (Files.exists(dir.resolve(n), java.nio.file.LinkOption.NOFOLLOW_LINKS)) {
                            throw new InvalidInputException(dir.resolve(n) + ": exists and " + dir + " holds no qualmdp "
                                    + "record; pass --force to replace it");
                        }
                    }
                }
                written.addAll(writer.get());
            }
        }
        for (Path p : written) {
            spec.commandLine().getOut().println("wrote " + p);
        }
        spec.commandLine().getOut().flush();
        return 0;
    }
}
