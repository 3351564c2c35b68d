package io.github.qualmdp.data;

import io.github.qualmdp.files.OutputFiles;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;

/**
 * Writes columns as CSV: a header line of the names, then one line per row, comma-separated;
 * numbers as the shortest decimal that reads back exactly ({@link ShortestDecimal}), nominal values
 * by name; a name or value with a comma, quote, leading or trailing blank or line break is quoted
 * ({@code "a,b"}, a quote doubled). Written atomically.
 */
final class CsvWriter {
    private CsvWriter() {
    }

    static void write(Path file, boolean force, List<ArffWriter.Column> columns) {
        OutputFiles.write(file, force, out -> write(out, columns));
    }

    static void write(OutputStream out, List<ArffWriter.Column> columns) throws IOException {
        int w = columns.size();
        int rows = columns.get(0).length();
        byte[][][] labels = new byte[w][][];
        StringBuilder head = new StringBuilder();
        for (int c = 0; c < w; c++) {
            ArffWriter.Column col = columns.get(c);
            if (col.length() != rows) {
                throw new IllegalArgumentException("column " + col.name() + " has " + col.length() + " rows");
            }
            head.append(c == 0 ? "" : ",").append(quote(col.name()));
            if (col.isNominal()) {
                labels[c] = new byte[col.labels().size()][];
                for (int i = 0; i < labels[c].length; i++) {
                    labels[c][i] = quote(col.labels().get(i)).getBytes(StandardCharsets.UTF_8);
                }
            }
        }
        head.append('\n');
        out.write(head.toString().getBytes(StandardCharsets.UTF_8));
        byte[] buf = new byte[1 << 16];
        int n = 0;
        ShortestDecimal.Cache cache = new ShortestDecimal.Cache();
        for (int r = 0; r < rows; r++) {
            for (int c = 0; c < w; c++) {
                if (buf.length - n < ShortestDecimal.MAX_CHARS + 2) {
                    out.write(buf, 0, n);
                    n = 0;
                }
                if (c > 0) {
                    buf[n++] = ',';
                }
                ArffWriter.Column col = columns.get(c);
                if (labels[c] == null) {
                    n = cache.write(col.numbers()[r], buf, n);
                } else {
                    byte[] l = labels[c][col.codes() != null ? col.codes()[r] : (int) col.numbers()[r]];
                    if (l.length > buf.length - n) {
                        out.write(buf, 0, n);
                        n = 0;
                        out.write(l);
                    } else {
                        System.arraycopy(l, 0, buf, n, l.length);
                        n += l.length;
                    }
                }
            }
            if (n == buf.length) {
                out.write(buf, 0, n);
                n = 0;
            }
            buf[n++] = '\n';
        }
        out.write(buf, 0, n);
    }

    /** A CSV field for {@code s}: as it is, or in double quotes when it needs them. */
    static String quote(String s) {
        boolean needs = s.isEmpty() || s.equals("?") || !s.strip().equals(s);
        for (int i = 0; i < s.length() && !needs; i++) {
            char c = s.charAt(i);
            needs = c == ',' || c == '"' || c == '\n' || c == '\r' || c == ';' || c == '\t' || c == '|';
        }
        return needs ? "\"" + s.replace("\"", "\"\"") + "\"" : s;
    }
}
