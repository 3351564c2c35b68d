package io.github.qualmdp.scenario;

import io.github.qualmdp.files.InvalidInputException;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.List;

/**
 * Finds and reads scenarios: a file path, or the name of a scenario bundled in the jar (classpath
 * {@code scenarios/<name>.json}, from the repository's top-level {@code scenarios/} folder).
 */
public final class Scenarios {
    /** The scenario used when a command is given none. */
    public static final String DEFAULT = "goals-and-pits";

    private static final List<String> PAPER = List.of("one-goal", "multi-goal", "goals-and-pits", "mixed");
    private static final List<String> BUNDLED = List.of("one-goal", "multi-goal", "goals-and-pits", "mixed",
            "u-trap", "many-goals", "walls-with-gaps");

    private Scenarios() {
    }

    /**
     * The names of the bundled scenarios: the paper's four configurations in its order, then the
     * harder ones (u-trap, many-goals, walls-with-gaps).
     */
    public static List<String> bundledNames() {
        return BUNDLED;
    }

    /** The names of the paper's four configurations, in its order (the first four bundled ones). */
    public static List<String> paperNames() {
        return PAPER;
    }

    /**
     * Loads {@code nameOrPath}: an existing file, else a bundled scenario by name.
     *
     * @throws InvalidInputException for a missing file or unknown name (listing the bundled names),
     *                               or a file that does not parse or validate
     */
    public static Scenario load(String nameOrPath) {
        Source src = source(nameOrPath);
        try (InputStream in = new ByteArrayInputStream(src.bytes())) {
            return ScenarioReader.read(in, src.label(), src.base());
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + src.label(), e);
        }
    }

    /**
     * The JSON text of {@code nameOrPath} as {@link #load} finds it, so that a run can keep a copy
     * of the scenario it used.
     */
    public static String text(String nameOrPath) {
        return new String(source(nameOrPath).bytes(), StandardCharsets.UTF_8);
    }

    /** A scenario's bytes, the label that names it in errors and its default name. */
    private record Source(byte[] bytes, String label, String base) {
    }

    private static Source source(String nameOrPath) {
        Path file = null;
        try {
            file = Path.of(nameOrPath);
        } catch (InvalidPathException e) {
            // not a path: try it as a name
        }
        if (file != null && Files.isRegularFile(file)) {
            String base = file.getFileName().toString();
            if (base.toLowerCase(java.util.Locale.ROOT).endsWith(".json")) {
                base = base.substring(0, base.length() - 5);
            }
            try {
                return new Source(Files.readAllBytes(file), file.toString(), base);
            } catch (IOException e) {
                throw new InvalidInputException(file + ": cannot read: " + e.getMessage(), e);
            }
        }
        if (BUNDLED.contains(nameOrPath)) {
            String res = "scenarios/" + nameOrPath + ".json";
            try (InputStream in = Scenarios.class.getClassLoader().getResourceAsStream(res)) {
                if (in == null) {
                    throw new IllegalStateException("bundled scenario " + res + " is missing from the classpath");
                }
                return new Source(in.readAllBytes(), res + " (bundled)", nameOrPath);
            } catch (IOException e) {
                throw new UncheckedIOException("cannot read bundled " + res, e);
            }
        }
        if (file != null && Files.exists(file)) {
            throw new InvalidInputException(nameOrPath + ": " + notRegular(file));
        }
        throw new InvalidInputException(nameOrPath + ": no such scenario file, nor a bundled scenario (bundled: "
                + String.join(", ", BUNDLED) + ")");
    }

    /** What a path that exists but is no regular file is, for a message: a folder, a device or a pipe. */
    private static String notRegular(Path file) {
        return (Files.isDirectory(file) ? "is a folder" : "is not a regular file (a device, a pipe or a socket)")
                + ", expected a scenario file (JSON) or a bundled name";
    }

    /** Reads and validates a scenario file. */
    public static Scenario read(Path file) {
        if (!Files.isRegularFile(file)) {
            throw InvalidInputException.at(file, Files.exists(file) ? notRegular(file) : "no such file");
        }
        String base = file.getFileName().toString();
        if (base.toLowerCase(java.util.Locale.ROOT).endsWith(".json")) {
            base = base.substring(0, base.length() - 5);
        }
        try (InputStream in = Files.newInputStream(file)) {
            return ScenarioReader.read(in, file.toString(), base);
        } catch (IOException e) {
            throw new InvalidInputException(file + ": cannot read: " + e.getMessage(), e);
        }
    }
}
