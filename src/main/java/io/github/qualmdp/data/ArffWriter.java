package io.github.qualmdp.data;

import io.github.qualmdp.files.OutputFiles;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

import weka.core.Attribute;
import weka.core.Instance;
import weka.core.Instances;
import weka.core.Utils;

/**
 * Writes ARFF files in the layout of Weka's {@code ArffSaver} (its header, quoting, {@code ?} for a
 * missing value and {@code ,{w}} for a weight other than 1), with every number as the shortest
 * decimal that reads back as the same double ({@link ShortestDecimal}), so that Weka's
 * {@code ArffLoader} reads back exactly the values written. Rows are streamed from columns (or from
 * Weka instances) into a byte buffer: no text per row, several times faster than the saver, whose
 * DecimalFormat is most of its time. Files are written atomically ({@link OutputFiles}).
 */
public final class ArffWriter {
    private static final int BUFFER = 1 << 16;

    private ArffWriter() {
    }

    /**
     * One attribute with its values: numeric when {@code labels} is empty, else nominal with the
     * values' indices in {@code codes} (as ints or as doubles). Every column of a file has the same
     * length; a NaN is written as a missing value.
     */
    public record Column(String name, List<String> labels, double[] numbers, int[] codes) {
        public Column {
            Objects.requireNonNull(name, "name");
            labels = List.copyOf(labels);
            if ((numbers == null) == (codes == null)) {
                throw new IllegalArgumentException("column " + name + ": give numbers or codes");
            }
            if (labels.isEmpty() && codes != null) {
                throw new IllegalArgumentException("column " + name + ": int codes need labels");
            }
        }

        /** A numeric column. */
        public static Column numeric(String name, double[] values) {
            return new Column(name, List.of(), values, null);
        }

        /** A nominal column whose codes are stored as doubles (as in {@link TransitionDataset}). */
        public static Column nominal(String name, List<String> labels, double[] codes) {
            if (labels.isEmpty()) {
                throw new IllegalArgumentException("nominal column " + name + " has no labels");
            }
            return new Column(name, labels, codes, null);
        }

        /** A nominal column of int codes. */
        public static Column nominal(String name, List<String> labels, int[] codes) {
            return new Column(name, labels, null, codes);
        }

        public boolean isNominal() {
            return !labels.isEmpty();
        }

        public int length() {
            return numbers != null ? numbers.length : codes.length;
        }
    }

    /** Writes {@code columns} as relation {@code relation} to {@code file}; refuses an existing file unless {@code force}. */
    public static void write(Path file, boolean force, String relation, List<Column> columns) {
        OutputFiles.write(file, force, out -> write(out, relation, columns));
    }

    /** Writes {@code columns} as relation {@code relation} to {@code out} (not closed). */
    public static void write(OutputStream out, String relation, List<Column> columns) throws IOException {
        if (columns.isEmpty()) {
            throw new IllegalArgumentException("an ARFF file needs at least one attribute");
        }
        int rows = columns.get(0).length();
        for (Column c : columns) {
            if (c.length() != rows) {
                throw new IllegalArgumentException("column " + c.name() + " has " + c.length() + " rows, expected "
                        + rows);
            }
        }
        ArrayList<Attribute> atts = new ArrayList<>();
        for (Column c : columns) {
            atts.add(c.isNominal() ? new Attribute(c.name(), new ArrayList<>(c.labels())) : new Attribute(c.name()));
        }
        Sink s = new Sink(out);
        s.header(atts, relation);
        int w = columns.size();
        byte[][][] labels = new byte[w][][];
        for (int c = 0; c < w; c++) {
            labels[c] = columns.get(c).isNominal() ? quoted(columns.get(c).labels()) : null;
        }
        for (int r = 0; r < rows; r++) {
            for (int c = 0; c < w; c++) {
                if (c > 0) {
                    s.put((byte) ',');
                }
                Column col = columns.get(c);
                if (labels[c] == null) {
                    s.number(col.numbers()[r]);
                } else if (col.codes() != null) {
                    s.put(labels[c][col.codes()[r]]);
                } else {
                    double v = col.numbers()[r];
                    if (Double.isNaN(v)) {
                        s.put((byte) '?');
                    } else {
                        s.put(labels[c][(int) v]);
                    }
                }
            }
            s.put((byte) '\n');
        }
        s.flush();
    }

    /** Writes Weka instances (numeric and nominal attributes only), with their weights, to {@code file}. */
    public static void write(Path file, boolean force, Instances instances) {
        OutputFiles.write(file, force, out -> write(out, instances));
    }

    /** Writes Weka instances (numeric and nominal attributes only) to {@code out} (not closed). */
    public static void write(OutputStream out, Instances instances) throws IOException {
        int w = instances.numAttributes();
        byte[][][] labels = new byte[w][][];
        for (int a = 0; a < w; a++) {
            Attribute att = instances.attribute(a);
            if (att.isNominal()) {
                List<String> vs = new ArrayList<>();
                for (int i = 0; i < att.numValues(); i++) {
                    vs.add(att.value(i));
                }
                labels[a] = quoted(vs);
            } else if (!att.isNumeric()) {
                throw new IllegalArgumentException("attribute " + att.name() + " is neither numeric nor nominal");
            }
        }
        ArrayList<Attribute> atts = new ArrayList<>();
        for (int a = 0; a < w; a++) {
            atts.add(instances.attribute(a));
        }
        Sink s = new Sink(out);
        s.header(atts, instances.relationName());
        for (int r = 0; r < instances.numInstances(); r++) {
            Instance in = instances.instance(r);
            for (int a = 0; a < w; a++) {
                if (a > 0) {
                    s.put((byte) ',');
                }
                double v = in.value(a);
                if (Double.isNaN(v)) {
                    s.put((byte) '?');
                } else if (labels[a] != null) {
                    s.put(labels[a][(int) v]);
                } else {
                    s.number(v);
                }
            }
            if (in.weight() != 1.0) {
                s.put((byte) ',');
                s.put((byte) '{');
                s.number(in.weight());
                s.put((byte) '}');
            }
            s.put((byte) '\n');
        }
        s.flush();
    }

    private static byte[][] quoted(List<String> labels) {
        byte[][] b = new byte[labels.size()][];
        for (int i = 0; i < b.length; i++) {
            b[i] = Utils.quote(labels.get(i)).getBytes(StandardCharsets.UTF_8);
        }
        return b;
    }

    /** A byte buffer in front of the output stream. */
    private static final class Sink {
        private final OutputStream out;
        private final byte[] buf = new byte[BUFFER];
        private int n;
        private final ShortestDecimal.Cache cache = new ShortestDecimal.Cache();

        Sink(OutputStream out) {
            this.out = out;
        }

        void header(ArrayList<Attribute> atts, String relation) throws IOException {
            WekaSupport.init();
            // Weka's own header text (relation, attributes, "@data"), as ArffSaver writes it
            put(new Instances(relation, atts, 0).toString().getBytes(StandardCharsets.UTF_8));
        }

        void put(byte b) throws IOException {
            if (n == buf.length) {
                flush();
            }
            buf[n++] = b;
        }

        void put(byte[] b) throws IOException {
            if (b.length > buf.length - n) {
                flush();
                if (b.length > buf.length) {
                    out.write(b);
                    return;
                }
            }
            System.arraycopy(b, 0, buf, n, b.length);
            n += b.length;
        }

        void number(double v) throws IOException {
            if (Double.isNaN(v)) {
                put((byte) '?');
                return;
            }
            if (buf.length - n < ShortestDecimal.MAX_CHARS) {
                flush();
            }
            n = cache.write(v, buf, n);
        }

        void flush() throws IOException {
            out.write(buf, 0, n);
            n = 0;
        }
    }
}
