package io.github.qualmdp.export;

/**
 * Java: a final class named after the file with {@code static String action(double[] x)} and
 * {@code actionClipped}, {@code x} the state variables in schema order (a nominal variable as its
 * value's index); a state that {@code act} refuses throws {@code IllegalArgumentException}. The
 * action table is kept as base-36 text decoded once, so a large table stays within a class file's
 * limits.
 */
public final class JavaSource implements SourceLanguage {
    /** Characters of one string literal of the table (a class file's constant holds at most 65,535 bytes). */
    static final int CHUNK = 60_000;

    @Override
    public String name() {
        return "java";
    }

    /** Whether {@code unit} can name the class: a Java identifier that is no keyword. */
    public static boolean isClassName(String unit) {
        return javax.lang.model.SourceVersion.isName(unit) && !unit.contains(".");
    }

    @Override
    public String write(PolicyProgram p, String unit) {
        if (!isClassName(unit)) {
            throw new IllegalArgumentException("'" + unit + "' cannot name a Java class");
        }
        StringBuilder b = new StringBuilder("/**\n");
        for (String h : SourceLanguage.header(p, unit + ".action(x)", unit + ".actionClipped(x)",
                "IllegalArgumentException")) {
            b.append((" * " + h.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
                    .replace("@", "&#64;")).stripTrailing()).append('\n');
        }
        b.append(" * x[i] holds variable i; a nominal variable as its value's index (0 for the first value).\n */\n");
        b.append("public final class ").append(unit).append(" {\n");
        b.append("    /** The SHA-256 of the model file this class was generated from. */\n");
        b.append("    public static final String MODEL_SHA256 = \"").append(p.digest()).append("\";\n");
        b.append("    /** The qualmdp version that generated it. */\n");
        b.append("    public static final String QUALMDP_VERSION = ").append(str(p.version())).append(";\n");
        b.append("    /** The state variables, in the order of {@code x}. */\n");
        b.append("    public static final java.util.List<String> VARIABLES = java.util.List.of(")
                .append(String.join(", ", p.inputs().stream().map(i -> str(i.name())).toList())).append(");\n");
        b.append("    private static final String[] ACTIONS = {")
                .append(String.join(", ", p.actions().stream().map(JavaSource::str).toList())).append("};\n");
        b.append("    private static final int[] TABLE = table();\n\n");
        b.append("    private ").append(unit).append("() {\n    }\n\n");
        b.append("    /** The action in state {@code x}; throws IllegalArgumentException where act refuses it. */\n");
        b.append("    public static String action(double[] x) {\n        return act(x, false);\n    }\n\n");
        b.append("    /** The action in state {@code x} clipped to the domain, as act --clip. */\n");
        b.append("    public static String actionClipped(double[] x) {\n        return act(x, true);\n    }\n\n");
        act(b, p);
        b.append(HELPERS);
        if (p.anyPeriodic()) {
            b.append(FOLD);
        }
        for (String f : TreeCode.functions(p.root(), SYNTAX)) {
            b.append(f.indent(4)).append('\n');
        }
        bins(b, p);
        table(b, p.table(), p.actions().size());
        b.append("}\n");
        return b.toString();
    }

    private static String str(String s) {
        return Literals.string(s, Literals.Strings.JAVA);
    }

    /** {@code x[v]}, folded into its period first when the input is periodic (as act does). */
    private static String folded(int v, PolicyProgram.Input in) {
        return in.periodic() ? "fold(x[" + v + "], " + Literals.decimal(in.periodLo()) + ", "
                + Literals.decimal(in.periodHi()) + ")" : "x[" + v + "]";
    }

    /** The fold of a value into {@code [lo, hi)}, the operations of {@code VariableRange.fold} in order. */
    private static final String FOLD = """
                private static double fold(double x, double lo, double hi) {
                    if (!Double.isFinite(x) || (x >= lo && x < hi)) {
                        return x;
                    }
                    double p = hi - lo;
                    double w = lo + ((x - lo) % p + p) % p;
                    return w >= hi ? lo : w;
                }

            """;

    private static final String HELPERS = """
                private static double bounded(double x, double lo, double hi, boolean clip, String name) {
                    if (Double.isNaN(x)) {
                        throw new IllegalArgumentException(name + " is NaN");
                    }
                    if (x >= lo && x <= hi) {
                        return x;
                    }
                    if (!clip) {
                        throw new IllegalArgumentException(name + " = " + x + " is outside the model's domain [" + lo
                                + ", " + hi + "]");
                    }
                    return x < lo ? lo : hi;
                }

                private static double binned(double x, boolean clip, String name) {
                    if (Double.isNaN(x) || (Double.isInfinite(x) && !clip)) {
                        throw new IllegalArgumentException(name + " = " + x + " is not finite");
                    }
                    return x;
                }

                private static int nominal(double x, int values, String name) {
                    if (!(x >= 0 && x < values) || x != (int) x) {
                        throw new IllegalArgumentException(name + " = " + x + " is not a value index in [0, " + values + ")");
                    }
                    return (int) x;
                }

            """;

    private static void act(StringBuilder b, PolicyProgram p) {
        int k = p.inputs().size();
        b.append("    private static String act(double[] x, boolean clip) {\n");
        b.append("        if (x.length != ").append(k).append(") {\n");
        b.append("            throw new IllegalArgumentException(\"expected ").append(k)
                .append(" values, in the order of VARIABLES, got \" + x.length);\n        }\n");
        b.append("        double[] v = new double[").append(k).append("];\n");
        for (int v = 0; v < k; v++) {
            PolicyProgram.Input in = p.inputs().get(v);
            String name = str(in.name());
            b.append("        v[").append(v).append("] = ");
            switch (in.kind()) {
                case BOUNDED -> b.append("bounded(").append(folded(v, in)).append(", ").append(Literals.decimal(in.lo()))
                        .append(", ").append(Literals.decimal(in.hi())).append(", clip, ").append(name).append(");\n");
                case BINNED -> b.append("binned(").append(folded(v, in)).append(", clip, ").append(name).append(");\n");
                case NOMINAL -> b.append("nominal(x[").append(v).append("], ").append(in.values().size()).append(", ")
                        .append(name).append(");\n");
            }
        }
        b.append("        int s = q0(v);\n");
        int[] factors = p.factors();
        int[] radix = p.radix();
        for (int f = 0; f < factors.length; f++) {
            int v = factors[f];
            String value = p.inputs().get(v).kind() == PolicyProgram.Kind.BINNED ? "bin" + v + "(v[" + v + "])"
                    : "(int) v[" + v + "]";
            b.append("        s = s * ").append(radix[f + 1]).append(" + ").append(value).append(";\n");
        }
        b.append("        return ACTIONS[TABLE[s]];\n    }\n\n");
    }

    private static void bins(StringBuilder b, PolicyProgram p) {
        for (int v = 0; v < p.inputs().size(); v++) {
            PolicyProgram.Input in = p.inputs().get(v);
            if (in.kind() != PolicyProgram.Kind.BINNED) {
                continue;
            }
            b.append("    private static int bin").append(v).append("(double x) {\n");
            double[] c = in.cuts();
            for (int i = 0; i < c.length; i++) {
                b.append("        if (x <= ").append(Literals.decimal(c[i])).append(") {\n            return ").append(i)
                        .append(";\n        }\n");
            }
            b.append("        return ").append(c.length).append(";\n    }\n\n");
        }
    }

    /** The table as base-36 text, {@code w} digits an entry, in literals of {@link #CHUNK} characters. */
    private static void table(StringBuilder b, int[] table, int actions) {
        int w = 1;
        for (long m = 36; m < actions; m *= 36) {
            w++;
        }
        StringBuilder t = new StringBuilder(table.length * w);
        for (int a : table) {
            String d = Integer.toString(a, 36);
            t.append("0".repeat(w - d.length())).append(d);
        }
        b.append("    private static int[] table() {\n        String t = new StringBuilder(").append(t.length()).append(")");
        for (int i = 0; i < t.length(); i += CHUNK) {
            b.append("\n                .append(\"").append(t, i, Math.min(t.length(), i + CHUNK)).append("\")");
        }
        b.append(".toString();\n");
        b.append("        int[] a = new int[").append(table.length).append("];\n");
        b.append("        for (int i = 0; i < a.length; i++) {\n");
        b.append("            a[i] = Integer.parseInt(t.substring(").append(w).append(" * i, ").append(w)
                .append(" * i + ").append(w).append("), 36);\n        }\n        return a;\n    }\n");
    }

    private static final TreeCode.Syntax SYNTAX = new TreeCode.Braces(
            fn -> "private static int q" + fn + "(double[] x) {", "q");
}
