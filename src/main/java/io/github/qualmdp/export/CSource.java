package io.github.qualmdp.export;

import java.util.List;

/**
 * C99: {@code const char *qualmdp_action(const double *x)} and {@code qualmdp_action_clip}, with
 * {@code x} the state variables in schema order (a nominal variable as its value's index); the
 * plain one returns {@code NULL} where {@code act} refuses a state. Needs {@code <math.h>} for
 * {@code isnan} and {@code isinf} only (no {@code -lm}); must not be compiled with
 * {@code -ffast-math}, which drops NaN checks.
 */
public final class CSource implements SourceLanguage {
    @Override
    public String name() {
        return "c";
    }

    @Override
    public String write(PolicyProgram p, String unit) {
        StringBuilder b = new StringBuilder("/*\n");
        for (String h : SourceLanguage.header(p, "const char *qualmdp_action(const double *x)",
                "const char *qualmdp_action_clip(const double *x)", "NULL")) {
            b.append((" * " + h).stripTrailing()).append('\n');
        }
        b.append(" * x[i] holds variable i; a nominal variable as its value's index (0 for the first value).\n");
        if (p.anyPeriodic()) {
            b.append(" * A periodic variable is folded into its period with fmod: link with -lm.\n");
        }
        b.append(" * Declare in the caller: const char *qualmdp_action(const double *x);\n */\n");
        b.append("#include <math.h>\n#include <stddef.h>\n\n");
        b.append("const char *qualmdp_action(const double *x);\nconst char *qualmdp_action_clip(const double *x);\n\n");
        b.append("const char *const qualmdp_model_sha256 = \"").append(p.digest()).append("\";\n");
        b.append("const char *const qualmdp_version = ").append(Literals.string(p.version(), Literals.Strings.C))
                .append(";\n\n");
        b.append("static const char *const qualmdp_actions[").append(p.actions().size()).append("] = {");
        b.append(String.join(", ", p.actions().stream().map(a -> Literals.string(a, Literals.Strings.C)).toList()));
        b.append("};\n\n");
        int max = p.actions().size() - 1;
        String type = max <= 255 ? "unsigned char" : max <= 65535 ? "unsigned short" : "unsigned int";
        b.append("static const ").append(type).append(" qualmdp_table[").append(p.table().length).append("] = {\n");
        ints(b, p.table(), "    ", 24);
        b.append("};\n\n");
        List<String> fns = TreeCode.functions(p.root(), SYNTAX);
        for (int i = 0; i < fns.size(); i++) {
            b.append("static int qualmdp_q").append(i).append("(const double *x);\n");
        }
        b.append('\n');
        for (String f : fns) {
            b.append(f).append('\n');
        }
        bins(b, p);
        if (p.anyPeriodic()) {
            b.append(FOLD);
        }
        act(b, p);
        b.append("const char *qualmdp_action(const double *x)\n{\n    return qualmdp_act(x, 0);\n}\n\n");
        b.append("const char *qualmdp_action_clip(const double *x)\n{\n    return qualmdp_act(x, 1);\n}\n");
        return b.toString();
    }

    static void ints(StringBuilder b, int[] a, String indent, int perLine) {
        for (int i = 0; i < a.length; i += perLine) {
            b.append(indent);
            for (int j = i; j < Math.min(a.length, i + perLine); j++) {
                b.append(a[j]).append(j + 1 < a.length ? (j + 1 < i + perLine ? ", " : ",") : "");
            }
            b.append('\n');
        }
    }

    private static void bins(StringBuilder b, PolicyProgram p) {
        for (int v = 0; v < p.inputs().size(); v++) {
            PolicyProgram.Input in = p.inputs().get(v);
            if (in.kind() != PolicyProgram.Kind.BINNED) {
                continue;
            }
            b.append("/* ").append(Literals.comment(in.name())).append(": the number of cut points below x */\n");
            b.append("static int qualmdp_bin").append(v).append("(double x)\n{\n");
            double[] c = in.cuts();
            for (int i = 0; i < c.length; i++) {
                b.append("    if (x <= ").append(Literals.decimal(c[i])).append(") return ").append(i).append(";\n");
            }
            b.append("    return ").append(c.length).append(";\n}\n\n");
        }
    }

    /** The fold of a value into {@code [lo, hi)}, the operations of {@code VariableRange.fold} in order (fmod is Java's %). */
    private static final String FOLD = """
            /* a periodic variable's value folded into its period [lo, hi), as act does */
            static double qualmdp_fold(double x, double lo, double hi)
            {
                double p, w;
                if (isinf(x) || isnan(x) || (x >= lo && x < hi)) return x;
                p = hi - lo;
                w = lo + fmod(fmod(x - lo, p) + p, p);
                return w >= hi ? lo : w;
            }

            """;

    private static void act(StringBuilder b, PolicyProgram p) {
        int k = p.inputs().size();
        b.append("static const char *qualmdp_act(const double *x, int clip)\n{\n");
        b.append("    double v[").append(k).append("];\n    long s;\n\n");
        for (int v = 0; v < k; v++) {
            PolicyProgram.Input in = p.inputs().get(v);
            String x = "v[" + v + "]";
            b.append("    /* ").append(v).append(": ").append(Literals.comment(in.name())).append(" */\n");
            b.append("    ").append(x).append(" = x[").append(v).append("];\n");
            if (in.periodic()) {
                b.append("    ").append(x).append(" = qualmdp_fold(").append(x).append(", ")
                        .append(Literals.decimal(in.periodLo())).append(", ").append(Literals.decimal(in.periodHi()))
                        .append(");\n");
            }
            switch (in.kind()) {
                case BOUNDED -> {
                    String lo = Literals.decimal(in.lo());
                    String hi = Literals.decimal(in.hi());
                    b.append("    if (isnan(").append(x).append(")) return NULL;\n");
                    b.append("    if (!(").append(x).append(" >= ").append(lo).append(" && ").append(x).append(" <= ")
                            .append(hi).append(")) {\n");
                    b.append("        if (!clip) return NULL;\n");
                    b.append("        ").append(x).append(" = ").append(x).append(" < ").append(lo).append(" ? ")
                            .append(lo).append(" : ").append(hi).append(";\n    }\n");
                }
                case BINNED -> b.append("    if (isnan(").append(x).append(") || (isinf(").append(x)
                        .append(") && !clip)) return NULL;\n");
                case NOMINAL -> b.append("    if (!(").append(x).append(" >= 0 && ").append(x).append(" < ")
                        .append(in.values().size()).append(") || ").append(x).append(" != (double) (int) ").append(x)
                        .append(") return NULL;\n");
            }
        }
        b.append("\n    s = qualmdp_q0(v);\n");
        int[] factors = p.factors();
        int[] radix = p.radix();
        for (int f = 0; f < factors.length; f++) {
            int v = factors[f];
            String value = p.inputs().get(v).kind() == PolicyProgram.Kind.BINNED ? "qualmdp_bin" + v + "(v[" + v + "])"
                    : "(int) v[" + v + "]";
            b.append("    s = s * ").append(radix[f + 1]).append(" + ").append(value).append(";\n");
        }
        b.append("    return qualmdp_actions[qualmdp_table[s]];\n}\n\n");
    }

    private static final TreeCode.Syntax SYNTAX = new TreeCode.Braces(
            fn -> "static int qualmdp_q" + fn + "(const double *x)\n{", "qualmdp_q");
}
