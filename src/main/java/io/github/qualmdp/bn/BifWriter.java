package io.github.qualmdp.bn;

import io.github.qualmdp.data.DiscreteVariable;
import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.files.RunLayout;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

/**
 * Writes a {@link Dbn} as XML BIF 0.3 ({@code dbn-<action>.xml}), the format Weka's Bayes net
 * editor and {@code weka.classifiers.bayes.net.BIFReader} read. Every node becomes a VARIABLE
 * (names and values XML-escaped); a t+1 node's DEFINITION lists its parents as GIVEN in the CPT's
 * parent order and its TABLE row by row in the CPT's row order (last parent fastest, which is
 * Weka's order too), probabilities in Java's shortest round-trip decimal form. The t nodes, which
 * the DBN conditions on, get a uniform table. Layout ({@link #positions}): every node on one circle,
 * slice t down its left half and slice t+1 down its right half, so that no arc (a chord of the
 * circle) passes through a node.
 * Names must be non-empty, unique, free of control characters and of leading or trailing blanks
 * (Weka trims some of them), else {@link IllegalArgumentException}.
 */
public final class BifWriter {
    private BifWriter() {
    }

    /** The file name of an action's DBN: {@code dbn-<action>.xml}. */
    public static String fileName(String action) {
        return io.github.qualmdp.files.RunLayout.dbn(action);
    }

    /** Writes {@code dbn} to {@code folder/dbn-<action>.xml} atomically; returns the path. */
    public static Path write(Dbn dbn, Path folder, boolean force) {
        Path target = folder.resolve(fileName(dbn.action()));
        String xml = toXml(dbn);
        OutputFiles.writeString(target, force, xml);
        return target;
    }

    /** The XML BIF 0.3 text of {@code dbn}. */
    public static String toXml(Dbn dbn) {
        java.io.StringWriter sw = new java.io.StringWriter(1 << 12);
        try {
            write(dbn, sw);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return sw.toString();
    }

    /** Writes the XML BIF 0.3 text of {@code dbn} to {@code out} (not closed). */
    public static void write(Dbn dbn, Writer out) throws IOException {
        List<DiscreteVariable> nodes = dbn.nodes();
        checkNames(nodes);
        int n = dbn.sliceSize();
        out.append("<?xml version=\"1.0\"?>\n")
                .append("<!-- DTD for the XMLBIF 0.3 format -->\n")
                .append("<!DOCTYPE BIF [\n")
                .append("\t<!ELEMENT BIF ( NETWORK )*>\n")
                .append("\t      <!ATTLIST BIF VERSION CDATA #REQUIRED>\n")
                .append("\t<!ELEMENT NETWORK ( NAME, ( PROPERTY | VARIABLE | DEFINITION )* )>\n")
                .append("\t<!ELEMENT NAME (#PCDATA)>\n")
                .append("\t<!ELEMENT VARIABLE ( NAME, ( OUTCOME |  PROPERTY )* ) >\n")
                .append("\t      <!ATTLIST VARIABLE TYPE (nature|decision|utility) \"nature\">\n")
                .append("\t<!ELEMENT OUTCOME (#PCDATA)>\n")
                .append("\t<!ELEMENT DEFINITION ( FOR | GIVEN | TABLE | PROPERTY )* >\n")
                .append("\t<!ELEMENT FOR (#PCDATA)>\n")
                .append("\t<!ELEMENT GIVEN (#PCDATA)>\n")
                .append("\t<!ELEMENT TABLE (#PCDATA)>\n")
                .append("\t<!ELEMENT PROPERTY (#PCDATA)>\n")
                .append("]>\n\n")
                .append("<BIF VERSION=\"0.3\">\n<NETWORK>\n")
                .append("<NAME>").append(escape("dbn-" + dbn.action())).append("</NAME>\n");
        for (int v = 0; v < nodes.size(); v++) {
            DiscreteVariable var = nodes.get(v);
            out.append("<VARIABLE TYPE=\"nature\">\n<NAME>").append(escape(var.name())).append("</NAME>\n");
            for (String value : var.values()) {
                out.append("<OUTCOME>").append(escape(value)).append("</OUTCOME>\n");
            }
            int[] xy = positions(n)[v];
            out.append("<PROPERTY>position = (").append(Integer.toString(xy[0])).append(", ")
                    .append(Integer.toString(xy[1])).append(")</PROPERTY>\n</VARIABLE>\n");
        }
        for (int v = 0; v < n; v++) {
            int r = nodes.get(v).cardinality();
            out.append("<DEFINITION>\n<FOR>").append(escape(nodes.get(v).name())).append("</FOR>\n<TABLE>\n");
            for (int k = 0; k < r; k++) {
                out.append(Double.toString(1.0 / r)).append(' ');
            }
            out.append("\n</TABLE>\n</DEFINITION>\n");
        }
        for (Cpt cpt : dbn.cpts()) {
            out.append("<DEFINITION>\n<FOR>").append(escape(nodes.get(cpt.node()).name())).append("</FOR>\n");
            for (int p : cpt.parents()) {
                out.append("<GIVEN>").append(escape(nodes.get(p).name())).append("</GIVEN>\n");
            }
            out.append("<TABLE>\n");
            for (int row = 0; row < cpt.rows(); row++) {
                for (double p : cpt.distribution(row)) {
                    out.append(Double.toString(p)).append(' ');
                }
                out.append('\n');
            }
            out.append("</TABLE>\n</DEFINITION>\n");
        }
        out.append("</NETWORK>\n</BIF>\n");
    }

    /** Clearance (pixels) kept between a node's position and any arc that does not end at it. */
    public static final int CLEARANCE = 45;

    /**
     * The editor positions of a DBN of {@code n} nodes a slice: all 2n on a circle (slice t from top
     * to bottom on the left half, t+1 on the right half, node i of each slice at the same height),
     * its radius large enough that every chord keeps {@value #CLEARANCE} pixels from the nodes it
     * does not join (the nearest node to a chord is the middle one of three neighbours: at
     * R(1 - cos θ) for the angle θ between neighbours).
     */
    public static int[][] positions(int n) {
        int total = 2 * n;
        double step = Math.PI / n;
        double r = Math.max(160, CLEARANCE / (1 - Math.cos(Math.min(step, Math.PI / 2))) + 10);
        double c = r + 60;
        int[][] out = new int[total][];
        for (int i = 0; i < n; i++) {
            double left = Math.PI / 2 + (i + 0.5) * step;
            double right = Math.PI / 2 - (i + 0.5) * step;
            out[i] = new int[] {(int) Math.round(c + r * Math.cos(left)), (int) Math.round(c - r * Math.sin(left))};
            out[n + i] = new int[] {(int) Math.round(c + r * Math.cos(right)), (int) Math.round(c - r * Math.sin(right))};
        }
        return out;
    }

    private static void checkNames(List<DiscreteVariable> nodes) {
        Set<String> names = new HashSet<>();
        for (DiscreteVariable v : nodes) {
            checkText("node name", v.name());
            if (!names.add(v.name())) {
                throw new IllegalArgumentException("node name '" + v.name() + "' used twice");
            }
            for (String value : v.values()) {
                checkText("value of " + v.name(), value);
            }
        }
    }

    private static void checkText(String what, String s) {
        if (s.isEmpty() || !s.strip().equals(s)) {
            throw new IllegalArgumentException(what + " '" + s + "': empty or with leading/trailing blanks");
        }
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            if (c < 0x20 || c == 0xFFFE || c == 0xFFFF) {
                throw new IllegalArgumentException(what + " '" + s + "' holds control character " + (int) c);
            }
        }
    }

    /** XML escape of the five special characters. */
    static String escape(String s) {
        StringBuilder b = new StringBuilder(s.length() + 8);
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            switch (c) {
                case '&' -> b.append("&amp;");
                case '<' -> b.append("&lt;");
                case '>' -> b.append("&gt;");
                case '"' -> b.append("&quot;");
                case '\'' -> b.append("&apos;");
                default -> b.append(c);
            }
        }
        return b.toString();
    }
}
