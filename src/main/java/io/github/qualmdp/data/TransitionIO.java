package io.github.qualmdp.data;

import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.OutputFiles;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import weka.core.Attribute;
import weka.core.DenseInstance;
import weka.core.Instances;

/**
 * Reads and writes transition logs (docs/architecture.md §3).
 *
 * <p>Writing: the exploration ARFF through {@link ArffWriter} (Weka's ArffSaver layout, every
 * number the shortest decimal that reads back exactly), or CSV ({@link #writeCsv}) with the same
 * header names and numbers.
 *
 * <p>Reading: ARFF ({@link ArffLogReader}) or CSV ({@link CsvLogReader}), in one pass straight
 * into the columns of a {@link TransitionDataset}, of the exploration shape with any variable
 * names: state variables as pairs {@code name_t} / {@code name_t1}, a nominal action column and a
 * numeric reward column, named by a {@link LogFormat} (default {@code action} and {@code reward}),
 * in any order, and columns to ignore (a gzip file, told by its first bytes, is read as it is; lines end in \n, \r\n or \r); or, with {@link LogFormat#steps()}, a CSV of one row per
 * time step whose rows the CSV reader pairs into transitions within each episode. A file ending in {@code .csv}, {@code .tsv} or {@code .txt}
 * is CSV, {@code .arff} is ARFF, any other is ARFF when its first line that is not blank starts
 * with {@code @} or {@code %}. Missing values are errors; numbers are strict
 * ({@link StrictNumbers}). Every problem is an {@link InvalidInputException} naming the file (and
 * line and column where there is one); so is a log that cannot fit in the heap, estimated before it
 * is read whole.
 */
public final class TransitionIO {
    private TransitionIO() {
    }

    /** The data set as Weka instances, attributes in file order, relation {@code relation}. */
    public static Instances toInstances(TransitionDataset data, String relation) {
        WekaSupport.init();
        TransitionSchema s = data.schema();
        ArrayList<Attribute> atts = new ArrayList<>();
        for (StateVariable v : s.variables()) {
            atts.add(v.isNumeric() ? new Attribute(v.atT()) : new Attribute(v.atT(), new ArrayList<>(v.values())));
        }
        atts.add(new Attribute(s.actionName(), new ArrayList<>(s.actions())));
        for (StateVariable v : s.variables()) {
            atts.add(v.isNumeric() ? new Attribute(v.atT1()) : new Attribute(v.atT1(), new ArrayList<>(v.values())));
        }
        atts.add(new Attribute(s.rewardName()));
        Instances inst = new Instances(relation, atts, data.size());
        int k = s.size();
        for (int r = 0; r < data.size(); r++) {
            double[] vals = new double[2 * k + 2];
            for (int v = 0; v < k; v++) {
                vals[v] = data.valueT(v, r);
                vals[k + 1 + v] = data.valueT1(v, r);
            }
            vals[k] = data.action(r);
            vals[2 * k + 1] = data.reward(r);
            inst.add(new DenseInstance(1.0, vals));
        }
        return inst;
    }

    /** The data set's columns in file order ({@code v_t…, action, v_t1…, reward}, {@link #TERMINAL}), for the writers. */
    static List<ArffWriter.Column> columns(TransitionDataset data) {
        TransitionSchema s = data.schema();
        List<ArffWriter.Column> cols = new ArrayList<>();
        for (int v = 0; v < s.size(); v++) {
            cols.add(column(s.variable(v), s.variable(v).atT(), data.columnT(v)));
        }
        cols.add(ArffWriter.Column.nominal(s.actionName(), s.actions(), data.actions()));
        for (int v = 0; v < s.size(); v++) {
            cols.add(column(s.variable(v), s.variable(v).atT1(), data.columnT1(v)));
        }
        cols.add(ArffWriter.Column.numeric(s.rewardName(), data.rewards()));
        if (data.hasTerminals()) {
            double[] end = new double[data.size()];
            for (int r = 0; r < end.length; r++) {
                end[r] = data.terminal(r) ? 1 : 0;
            }
            cols.add(ArffWriter.Column.numeric(TERMINAL, end));
        }
        return cols;
    }

    /**
     * The column, last, of a written log some of whose rows end their episode: 1 where the row's
     * state at t+1 is terminal, else 0; {@code learn --terminal-col terminal} reads it back. A log
     * without a terminal row has no such column, as before.
     */
    public static final String TERMINAL = "terminal";

    private static ArffWriter.Column column(StateVariable v, String name, double[] values) {
        return v.isNumeric() ? ArffWriter.Column.numeric(name, values) : ArffWriter.Column.nominal(name, v.values(), values);
    }

    /** Writes the exploration ARFF atomically; refuses an existing file unless {@code force}. */
    public static void writeArff(TransitionDataset data, String relation, Path file, boolean force) {
        ArffWriter.write(file, force, relation, columns(data));
    }

    /** Writes any numeric and nominal instances as ARFF with full precision, atomically. */
    public static void writeArff(Instances instances, Path file, boolean force) {
        ArffWriter.write(file, force, instances);
    }

    /** Writes the log as CSV: a header of the ARFF's attribute names, then one row per transition. */
    public static void writeCsv(TransitionDataset data, Path file, boolean force) {
        CsvWriter.write(file, force, columns(data));
    }

    /** Writes the log as CSV when {@code file} ends in {@code .csv}, else as ARFF of relation {@code relation}. */
    public static void write(TransitionDataset data, String relation, Path file, boolean force) {
        String name = file.getFileName() == null ? "" : file.getFileName().toString().toLowerCase(Locale.ROOT);
        if (name.endsWith(".csv")) {
            writeCsv(data, file, force);
        } else {
            writeArff(data, relation, file, force);
        }
    }

    private static boolean isCsvName(Path file) {
        String name = plainName(file);
        return name.endsWith(".csv") || name.endsWith(".tsv") || name.endsWith(".txt");
    }

    /** Reads a log with the default {@link LogFormat}. */
    public static TransitionDataset read(Path file) {
        return read(file, LogFormat.DEFAULT);
    }

    /** Reads a log, ARFF or CSV (see the class comment for which). */
    public static TransitionDataset read(Path file, LogFormat format) {
        return read(file, format, s -> {
        });
    }

    /**
     * Reads a log, ARFF or CSV, telling {@code notes} what the reader did that the data set does not
     * show (rows skipped for a missing value, with {@link LogFormat#skipIncomplete()}).
     */
    public static TransitionDataset read(Path file, LogFormat format, java.util.function.Consumer<String> notes) {
        if (Files.isDirectory(file)) {
            throw InvalidInputException.at(file, "is a folder, expected a log file (ARFF or CSV)");
        }
        if (!Files.exists(file)) {
            throw InvalidInputException.at(file, "no such file");
        }
        if (!Files.isRegularFile(file)) {
            throw InvalidInputException.at(file, "is not a regular file, expected a log file (ARFF or CSV)");
        }
        String name = plainName(file);
        if (isCsvName(file)) {
            return CsvLogReader.read(file, format, notes);
        }
        if (name.endsWith(".arff") || looksLikeArff(file)) {
            if (format.steps()) {
                throw InvalidInputException.at(file, "--steps reads a CSV log of one row per step; this is an ARFF "
                        + "file (write its steps as CSV, or pair them into transitions first: docs/logs.md)");
            }
            return ArffLogReader.read(file, format, notes);
        }
        return CsvLogReader.read(file, format, notes);
    }

    /** Reads an ARFF log. */
    public static TransitionDataset readArff(Path file) {
        return ArffLogReader.read(file, LogFormat.DEFAULT, s -> {
        });
    }

    /** Reads a CSV log. */
    public static TransitionDataset readCsv(Path file) {
        return CsvLogReader.read(file, LogFormat.DEFAULT, s -> {
        });
    }

    /** True when the first line that is not blank starts with '@' or '%' (after a UTF-8 byte-order mark). */
    private static boolean looksLikeArff(Path file) {
        try (InputStream in = Compression.open(file)) {
            byte[] b = in.readNBytes(1 << 16);
            String s = new String(b, StandardCharsets.ISO_8859_1);
            if (s.startsWith("\u00EF\u00BB\u00BF")) {
                s = s.substring(3);
            }
            s = s.stripLeading();
            return s.startsWith("@") || s.startsWith("%");
        } catch (IOException e) {
            throw InvalidInputException.at(file, Compression.readError(file, e));
        }
    }

    /** The file's name in lower case without a ".gz" (a gzip log is read as what it holds). */
    private static String plainName(Path file) {
        String name = file.getFileName() == null ? "" : file.getFileName().toString().toLowerCase(Locale.ROOT);
        return name.endsWith(".gz") ? name.substring(0, name.length() - 3) : name;
    }

    /**
     * The SHA-256 of a log's content, as the readers read it: a gzip log's decompressed bytes, so that
     * a log and its gzip copy learn to the same model files.
     */
    public static String sha256(Path file) {
        if (!Compression.isGzip(file)) {
            return io.github.qualmdp.files.Hashes.sha256(file);
        }
        try (InputStream in = Compression.open(file)) {
            java.security.MessageDigest md = java.security.MessageDigest.getInstance("SHA-256");
            byte[] buf = new byte[1 << 16];
            for (int n; (n = in.read(buf)) > 0; ) {
                md.update(buf, 0, n);
            }
            return java.util.HexFormat.of().formatHex(md.digest());
        } catch (IOException e) {
            throw InvalidInputException.at(file, Compression.readError(file, e));
        } catch (java.security.NoSuchAlgorithmException e) {
            throw new IllegalStateException("SHA-256 missing from this JVM", e);
        }
    }
}
