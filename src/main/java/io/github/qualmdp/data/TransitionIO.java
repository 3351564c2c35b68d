package io.github.qualmdp.data;

import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.OutputFiles;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import weka.core.Attribute;
import weka.core.DenseInstance;
import weka.core.Instance;
import weka.core.Instances;
import weka.core.converters.ArffLoader;
import weka.core.converters.ArffSaver;

/**
 * Reads and writes transition logs (DESIGN.md §3). Writing produces the exploration ARFF through
 * Weka's {@link ArffSaver} with enough decimal places ({@value #MAX_DECIMAL_PLACES}) that every number
 * reads back exactly (the shortest decimal that does, never padded).
 * Reading accepts ARFF or CSV ({@code .csv}) of the exploration shape with any variable names:
 * state variables as pairs {@code name_t} / {@code name_t1}, a nominal attribute {@code action}
 * and a numeric attribute {@code reward}; attributes may come in any order. In CSV a column is
 * nominal when any of its values is not a number; its values are ordered by first appearance.
 * Every problem is an {@link InvalidInputException} naming the file (and line for CSV).
 */
public final class TransitionIO {
    /**
     * Decimal places for ArffSaver. Weka formats with a DecimalFormat that starts from the shortest
     * decimal that reads back as the same double and only cuts it at this many places: 17 cut
     * values below 0.1 (0.012345678901234567 has 18 places), so allow as many as a double can have.
     */
    static final int MAX_DECIMAL_PLACES = 340;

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

    /** Writes the exploration ARFF atomically; refuses an existing file unless {@code force}. */
    public static void writeArff(TransitionDataset data, String relation, Path file, boolean force) {
        writeArff(toInstances(data, relation), file, force);
    }

    /** Writes any instances as ARFF with full precision, atomically. */
    public static void writeArff(Instances instances, Path file, boolean force) {
        WekaSupport.init();
        OutputFiles.write(file, force, out -> {
            ArffSaver saver = new ArffSaver();
            saver.setMaxDecimalPlaces(MAX_DECIMAL_PLACES);
            saver.setInstances(instances);
            saver.setDestination(out);
            saver.writeBatch();
        });
    }

    /** Reads a log, ARFF or CSV by its extension ({@code .csv} is CSV, anything else ARFF). */
    public static TransitionDataset read(Path file) {
        if (!Files.isRegularFile(file)) {
            throw InvalidInputException.at(file, "no such file");
        }
        String name = file.getFileName().toString().toLowerCase(Locale.ROOT);
        return name.endsWith(".csv") ? readCsv(file) : readArff(file);
    }

    /** Reads an ARFF log through Weka's {@link ArffLoader}. */
    public static TransitionDataset readArff(Path file) {
        WekaSupport.init();
        Instances inst;
        try {
            ArffLoader loader = new ArffLoader();
            loader.setFile(file.toFile());
            inst = loader.getDataSet();
        } catch (IOException | RuntimeException e) {
            String msg = e.getMessage() == null ? e.toString() : e.getMessage().replace('\n', ' ');
            throw InvalidInputException.at(file, "not a readable ARFF file: " + msg);
        }
        return fromInstances(inst, file.toString());
    }

    /** Converts Weka instances of the exploration shape; {@code source} names them in errors. */
    public static TransitionDataset fromInstances(Instances inst, String source) {
        List<String> names = new ArrayList<>();
        List<Boolean> nominal = new ArrayList<>();
        List<List<String>> values = new ArrayList<>();
        for (int a = 0; a < inst.numAttributes(); a++) {
            Attribute att = inst.attribute(a);
            names.add(att.name());
            if (att.isNominal()) {
                nominal.add(true);
                List<String> vs = new ArrayList<>();
                for (int i = 0; i < att.numValues(); i++) {
                    vs.add(att.value(i));
                }
                values.add(vs);
            } else if (att.isNumeric()) {
                nominal.add(false);
                values.add(List.of());
            } else {
                throw new InvalidInputException(source + ": attribute " + att.name()
                        + " is neither numeric nor nominal");
            }
        }
        Layout layout = Layout.of(names, nominal, values, source);
        if (inst.numInstances() == 0) {
            throw new InvalidInputException(source + ": holds no data rows");
        }
        TransitionDataset.Builder b = new TransitionDataset.Builder(layout.schema, inst.numInstances());
        int k = layout.schema.size();
        double[] t = new double[k];
        double[] t1 = new double[k];
        for (int r = 0; r < inst.numInstances(); r++) {
            Instance row = inst.instance(r);
            for (int a = 0; a < inst.numAttributes(); a++) {
                if (row.isMissing(a)) {
                    throw new InvalidInputException(source + ": data row " + (r + 1) + ": missing value for "
                            + names.get(a));
                }
            }
            for (int v = 0; v < k; v++) {
                t[v] = layout.remapT(v, row.value(layout.colT[v]));
                t1[v] = layout.remapT1(v, row.value(layout.colT1[v]));
            }
            b.add(t, (int) row.value(layout.colAction), t1, row.value(layout.colReward));
        }
        return b.build();
    }

    /** Reads a CSV log: a header line, then one transition per line, comma-separated. */
    public static TransitionDataset readCsv(Path file) {
        List<String[]> rows = new ArrayList<>();
        List<Long> lines = new ArrayList<>();
        String[] header;
        try (BufferedReader in = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            String line = in.readLine();
            if (line == null || line.isBlank()) {
                throw InvalidInputException.at(file, 1, "empty file, expected a header line");
            }
            header = splitCsv(stripBom(line));
            long lineNo = 1;
            while ((line = in.readLine()) != null) {
                lineNo++;
                if (line.isBlank()) {
                    continue;
                }
                String[] f = splitCsv(line);
                if (f.length != header.length) {
                    throw InvalidInputException.at(file, lineNo, f.length + " fields, header has " + header.length);
                }
                for (int i = 0; i < f.length; i++) {
                    if (f[i].isEmpty() || f[i].equals("?")) {
                        throw InvalidInputException.at(file, lineNo, "missing value for " + header[i]);
                    }
                }
                rows.add(f);
                lines.add(lineNo);
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + file + ": " + e.getMessage(), e);
        }
        int w = header.length;
        List<String> names = List.of(header);
        List<Boolean> nominal = new ArrayList<>();
        List<List<String>> values = new ArrayList<>();
        for (int c = 0; c < w; c++) {
            boolean isNominal = names.get(c).equals(TransitionSchema.ACTION);
            if (!isNominal) {
                for (int i = 0; i < rows.size(); i++) {
                    if (!isNumber(rows.get(i)[c])) {
                        if (names.get(c).equals(TransitionSchema.REWARD)) {
                            throw InvalidInputException.at(file, lines.get(i), "reward '" + rows.get(i)[c]
                                    + "' is not a number");
                        }
                        isNominal = true;
                        break;
                    }
                }
            }
            nominal.add(isNominal);
            if (isNominal) {
                LinkedHashMap<String, Integer> seen = new LinkedHashMap<>();
                for (String[] r : rows) {
                    seen.putIfAbsent(r[c], seen.size());
                }
                values.add(new ArrayList<>(seen.keySet()));
            } else {
                values.add(List.of());
            }
        }
        if (rows.isEmpty()) {
            // before the layout: with no rows the action column has no values, and a schema needs one
            throw InvalidInputException.at(file, "holds no data rows");
        }
        Layout layout = Layout.of(names, nominal, values, file.toString());
        List<Map<String, Integer>> index = new ArrayList<>();
        for (int c = 0; c < w; c++) {
            Map<String, Integer> m = new LinkedHashMap<>();
            List<String> vs = values.get(c);
            for (int i = 0; i < vs.size(); i++) {
                m.put(vs.get(i), i);
            }
            index.add(m);
        }
        int k = layout.schema.size();
        TransitionDataset.Builder b = new TransitionDataset.Builder(layout.schema, rows.size());
        double[] t = new double[k];
        double[] t1 = new double[k];
        for (String[] r : rows) {
            for (int v = 0; v < k; v++) {
                t[v] = layout.remapT(v, cell(r, layout.colT[v], nominal, index));
                t1[v] = layout.remapT1(v, cell(r, layout.colT1[v], nominal, index));
            }
            b.add(t, (int) cell(r, layout.colAction, nominal, index), t1, cell(r, layout.colReward, nominal, index));
        }
        return b.build();
    }

    private static double cell(String[] r, int c, List<Boolean> nominal, List<Map<String, Integer>> index) {
        return nominal.get(c) ? index.get(c).get(r[c]) : Double.parseDouble(r[c]);
    }

    private static String stripBom(String s) {
        return !s.isEmpty() && s.charAt(0) == '\uFEFF' ? s.substring(1) : s;
    }

    /** Splits one CSV line on commas, trimming fields and removing surrounding double quotes. */
    static String[] splitCsv(String line) {
        List<String> out = new ArrayList<>();
        StringBuilder cur = new StringBuilder();
        boolean quoted = false;
        for (int i = 0; i < line.length(); i++) {
            char ch = line.charAt(i);
            if (ch == '"') {
                if (quoted && i + 1 < line.length() && line.charAt(i + 1) == '"') {
                    cur.append('"');
                    i++;
                } else {
                    quoted = !quoted;
                }
            } else if (ch == ',' && !quoted) {
                out.add(cur.toString().trim());
                cur.setLength(0);
            } else {
                cur.append(ch);
            }
        }
        out.add(cur.toString().trim());
        return out.toArray(new String[0]);
    }

    /** True when {@code s} parses as a finite or infinite double. */
    static boolean isNumber(String s) {
        try {
            double d = Double.parseDouble(s);
            return !Double.isNaN(d);
        } catch (NumberFormatException e) {
            return false;
        }
    }

    /** Where each part of the schema sits among a file's columns, and how nominal codes remap. */
    private static final class Layout {
        TransitionSchema schema;
        int[] colT;
        int[] colT1;
        int colAction;
        int colReward;
        int[][] mapT;
        int[][] mapT1;

        static Layout of(List<String> names, List<Boolean> nominal, List<List<String>> values, String source) {
            Layout l = new Layout();
            l.colAction = names.indexOf(TransitionSchema.ACTION);
            l.colReward = names.indexOf(TransitionSchema.REWARD);
            if (l.colReward < 0) {
                throw new InvalidInputException(source + ": no '" + TransitionSchema.REWARD
                        + "' attribute (expected a numeric reward column)");
            }
            if (nominal.get(l.colReward)) {
                throw new InvalidInputException(source + ": attribute '" + TransitionSchema.REWARD
                        + "' is not numeric");
            }
            if (l.colAction < 0) {
                throw new InvalidInputException(source + ": no '" + TransitionSchema.ACTION
                        + "' attribute (expected a nominal action column)");
            }
            if (!nominal.get(l.colAction)) {
                throw new InvalidInputException(source + ": attribute '" + TransitionSchema.ACTION
                        + "' is not nominal");
            }
            List<Integer> ts = new ArrayList<>();
            List<Integer> t1s = new ArrayList<>();
            for (int c = 0; c < names.size(); c++) {
                String n = names.get(c);
                if (n.endsWith(StateVariable.AT_T)) {
                    ts.add(c);
                    String twin = n + "1";
                    int c1 = names.indexOf(twin);
                    if (c1 < 0) {
                        throw new InvalidInputException(source + ": attribute " + n + " has no partner " + twin);
                    }
                    t1s.add(c1);
                } else if (n.endsWith(StateVariable.AT_T1)) {
                    String twin = n.substring(0, n.length() - 1);
                    if (!names.contains(twin)) {
                        throw new InvalidInputException(source + ": attribute " + n + " has no partner " + twin);
                    }
                } else if (c != l.colAction && c != l.colReward) {
                    throw new InvalidInputException(source + ": attribute " + n
                            + " is neither a state variable (name_t / name_t1) nor action nor reward");
                }
            }
            if (ts.isEmpty()) {
                throw new InvalidInputException(source + ": no state variables (attributes named name_t and name_t1)");
            }
            int k = ts.size();
            l.colT = new int[k];
            l.colT1 = new int[k];
            l.mapT = new int[k][];
            l.mapT1 = new int[k][];
            List<StateVariable> vars = new ArrayList<>();
            for (int v = 0; v < k; v++) {
                int ct = ts.get(v);
                int c1 = t1s.get(v);
                l.colT[v] = ct;
                l.colT1[v] = c1;
                String base = names.get(ct).substring(0, names.get(ct).length() - StateVariable.AT_T.length());
                if (nominal.get(ct) != nominal.get(c1)) {
                    throw new InvalidInputException(source + ": " + names.get(ct) + " and " + names.get(c1)
                            + " must both be numeric or both nominal");
                }
                if (nominal.get(ct)) {
                    List<String> union = new ArrayList<>(values.get(ct));
                    for (String s : values.get(c1)) {
                        if (!union.contains(s)) {
                            union.add(s);
                        }
                    }
                    l.mapT[v] = remap(values.get(ct), union);
                    l.mapT1[v] = remap(values.get(c1), union);
                    vars.add(StateVariable.nominal(base, union));
                } else {
                    vars.add(StateVariable.numeric(base));
                }
            }
            l.schema = new TransitionSchema(vars, TransitionSchema.ACTION, values.get(l.colAction),
                    TransitionSchema.REWARD);
            return l;
        }

        private static int[] remap(List<String> from, List<String> to) {
            int[] m = new int[from.size()];
            for (int i = 0; i < m.length; i++) {
                m[i] = to.indexOf(from.get(i));
            }
            return m;
        }

        double remapT(int v, double value) {
            return mapT[v] == null ? value : mapT[v][(int) value];
        }

        double remapT1(int v, double value) {
            return mapT1[v] == null ? value : mapT1[v][(int) value];
        }
    }
}
