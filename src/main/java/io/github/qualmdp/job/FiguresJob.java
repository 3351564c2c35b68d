package io.github.qualmdp.job;

import io.github.qualmdp.chart.Figures;
import io.github.qualmdp.chart.RunData;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.RunAmendment;
import io.github.qualmdp.files.RunLayout;
import io.github.qualmdp.files.RunStatus;
import io.github.qualmdp.learn.Stages;

import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.function.Supplier;

/**
 * Redraws the figures of any folder from its files: a run's or a log's (from its models, scenario,
 * oracle and diagnostics), or a comparison's (from {@code table.csv}): the use case of
 * {@code qualmdp figures}. In a folder qualmdp wrote, the record's manifest is updated
 * ({@link RunAmendment#amend}); in any other folder an existing file of a figure's name is replaced only
 * when forced.
 */
public final class FiguresJob {
    /**
     * Which folder.
     *
     * @param dir   the folder whose figures to redraw; it must exist
     * @param force replace files of the figures' names in a folder qualmdp did not write, or redraw a
     *              run folder whose files changed since
     */
    public record Settings(Path dir, boolean force) {
        public Settings {
            Objects.requireNonNull(dir, "dir");
            if (!Files.isDirectory(dir)) {
                throw new InvalidInputException(dir + ": no such folder");
            }
        }
    }

    /** The files written, in order. */
    public record Result(List<Path> written) {
        public Result {
            written = List.copyOf(written);
        }
    }

    private final Settings st;
    private final Reporter reporter;

    public FiguresJob(Settings settings, Reporter reporter) {
        this.st = Objects.requireNonNull(settings, "settings");
        this.reporter = Objects.requireNonNull(reporter, "reporter");
    }

    /** Redraws the figures. */
    public Result run() {
        Path dir = st.dir();
        reporter.live();
        boolean comparison = Files.isRegularFile(dir.resolve(RunLayout.TABLE_CSV))
                && !Files.isRegularFile(dir.resolve(RunLayout.MODEL));
        List<String> names = new ArrayList<>();
        List<String> drawn = new ArrayList<>();
        Supplier<List<Path>> writer;
        if (comparison) {
            drawn.addAll(RunLayout.comparisonFigures());
            names.addAll(drawn);
            writer = () -> Figures.writeComparisonFigures(dir.resolve(RunLayout.TABLE_CSV), dir);
        } else {
            RunData run = RunData.load(dir);
            drawn.addAll(Figures.runFigureFiles(run));
            names.addAll(drawn);
            names.addAll(RunLayout.runFigures(true, true, true, true, true));
            writer = () -> Figures.writeRunFigures(dir, run);
        }
        List<Path> written = new ArrayList<>();
        RunStatus.Status status = RunStatus.status(dir);
        try (Stages.Stage x = reporter.begin("figures", 0)) {
            if (status.ours()) {
                RunAmendment.amend(dir, "figures", names, drawn, st.force(), () -> {
                    written.addAll(writer.get());
                    return written;
                });
            } else {
                if (!st.force()) {
                    for (String n : names) {
                        if (Files.exists(dir.resolve(n), LinkOption.NOFOLLOW_LINKS)) {
                            throw new InvalidInputException(dir.resolve(n) + ": exists and " + dir + " holds no qualmdp "
                                    + "record; pass --force to replace it");
                        }
                    }
                }
                written.addAll(writer.get());
            }
        }
        return new Result(written);
    }
}
