package io.github.qualmdp.export;

/**
 * Python 3: {@code def action(state: dict, clip: bool = False) -> str}, the state a dict from each
 * variable's base name to its value (a number; a nominal variable's value name), other keys
 * ignored; a state that {@code act} refuses raises {@code ValueError}. Needs the standard
 * {@code math} module only.
 */
public final class PythonSource implements SourceLanguage {
    @Override
    public String name() {
        return "python";
    }

    @Override
    public String write(PolicyProgram p, String unit) {
        StringBuilder b = new StringBuilder("\"\"\"\n");
        for (String h : SourceLanguage.header(p, "action(state)", "action(state, clip=True)", "ValueError")) {
            b.append(h.replace("\"\"\"", "'''")).append('\n');
        }
        b.append("state maps each variable's name to its value: a number, or a nominal variable's value name.\n");
        b.append("\"\"\"\n\nimport math\n\n");
        b.append("MODEL_SHA256 = \"").append(p.digest()).append("\"\n");
        b.append("QUALMDP_VERSION = ").append(str(p.version())).append("\n");
        b.append("VARIABLES = (").append(String.join(", ", p.inputs().stream().map(i -> str(i.name())).toList()))
                .append(",)\n");
        b.append("ACTIONS = (").append(String.join(", ", p.actions().stream().map(PythonSource::str).toList()))
                .append(",)\n");
        for (int v = 0; v < p.inputs().size(); v++) {
            PolicyProgram.Input in = p.inputs().get(v);
            if (in.kind() == PolicyProgram.Kind.NOMINAL) {
                b.append("_VALUES").append(v).append(" = {");
                for (int i = 0; i < in.values().size(); i++) {
                    b.append(i == 0 ? "" : ", ").append(str(in.values().get(i))).append(": ").append(i);
                }
                b.append("}\n");
            }
        }
        b.append("_TABLE = (\n");
        CSource.ints(b, p.table(), "    ", 24);
        b.append(")\n\n\n");
        for (String f : TreeCode.functions(p.root(), SYNTAX)) {
            b.append(f).append("\n\n");
        }
        for (int v = 0; v < p.inputs().size(); v++) {
            PolicyProgram.Input in = p.inputs().get(v);
            if (in.kind() == PolicyProgram.Kind.BINNED) {
                b.append("def _bin").append(v).append("(x):\n");
                double[] c = in.cuts();
                for (int i = 0; i < c.length; i++) {
                    b.append("    if x <= ").append(Literals.decimal(c[i])).append(":\n        return ").append(i)
                            .append('\n');
                }
                b.append("    return ").append(c.length).append("\n\n\n");
            }
        }
        b.append(HELPERS);
        if (p.anyPeriodic()) {
            b.append(FOLD);
        }
        act(b, p);
        return b.toString();
    }

    private static String str(String s) {
        return Literals.string(s, Literals.Strings.PYTHON);
    }

    /** Folds x into a periodic input's period, as act does (math.fmod is Java's and C's remainder). */
    private static void fold(StringBuilder b, PolicyProgram.Input in) {
        if (in.periodic()) {
            b.append("    x = _fold(x, ").append(Literals.decimal(in.periodLo())).append(", ")
                    .append(Literals.decimal(in.periodHi())).append(")\n");
        }
    }

    /** The fold of a value into {@code [lo, hi)}, the operations of {@code VariableRange.fold} in order. */
    static final String FOLD = """
            def _fold(x, lo, hi):
                if math.isinf(x) or lo <= x < hi:
                    return x
                p = hi - lo
                w = lo + math.fmod(math.fmod(x - lo, p) + p, p)
                return lo if w >= hi else w


            """;

    private static final String HELPERS = """
            def _number(state, name):
                try:
                    value = state[name]
                except KeyError:
                    raise ValueError("no value for " + repr(name)) from None
                if isinstance(value, bool) or not isinstance(value, (int, float)):
                    raise ValueError(name + " = " + repr(value) + " is not a number")
                try:
                    value = float(value)
                except OverflowError:
                    raise ValueError(name + " = " + repr(value) + " is beyond the range of a double") from None
                if math.isnan(value):
                    raise ValueError(name + " is NaN")
                return value


            def _nominal(state, name, values):
                try:
                    value = state[name]
                except KeyError:
                    raise ValueError("no value for " + repr(name)) from None
                index = values.get(value) if isinstance(value, str) else None
                if index is None:
                    raise ValueError(name + " = " + repr(value) + " is not one of " + ", ".join(values))
                return index


            """;

    private static void act(StringBuilder b, PolicyProgram p) {
        b.append("def action(state: dict, clip: bool = False) -> str:\n");
        b.append("    \"\"\"The policy's action in state; clip as act --clip (see the module's comment).\"\"\"\n");
        b.append("    v = [0.0] * ").append(p.inputs().size()).append('\n');
        for (int v = 0; v < p.inputs().size(); v++) {
            PolicyProgram.Input in = p.inputs().get(v);
            String name = str(in.name());
            switch (in.kind()) {
                case BOUNDED -> {
                    String lo = Literals.decimal(in.lo());
                    String hi = Literals.decimal(in.hi());
                    b.append("    x = _number(state, ").append(name).append(")\n");
                    fold(b, in);
                    b.append("    if not (").append(lo).append(" <= x <= ").append(hi).append("):\n");
                    b.append("        if not clip:\n");
                    b.append("            raise ValueError(").append(name).append(" + \" = \" + repr(x) + \" is outside ")
                            .append("the model's domain [").append(lo).append(", ").append(hi).append("]\")\n");
                    b.append("        x = ").append(lo).append(" if x < ").append(lo).append(" else ").append(hi)
                            .append('\n');
                    b.append("    v[").append(v).append("] = x\n");
                }
                case BINNED -> {
                    b.append("    x = _number(state, ").append(name).append(")\n");
                    fold(b, in);
                    b.append("    if math.isinf(x) and not clip:\n");
                    b.append("        raise ValueError(").append(name).append(" + \" is not finite\")\n");
                    b.append("    v[").append(v).append("] = x\n");
                }
                case NOMINAL -> b.append("    v[").append(v).append("] = _nominal(state, ").append(name)
                        .append(", _VALUES").append(v).append(")\n");
            }
        }
        b.append("    s = _q0(v)\n");
        int[] factors = p.factors();
        int[] radix = p.radix();
        for (int f = 0; f < factors.length; f++) {
            int v = factors[f];
            String value = p.inputs().get(v).kind() == PolicyProgram.Kind.BINNED ? "_bin" + v + "(v[" + v + "])"
                    : "v[" + v + "]";
            b.append("    s = s * ").append(radix[f + 1]).append(" + ").append(value).append('\n');
        }
        b.append("    return ACTIONS[_TABLE[s]]\n");
    }

    private static final TreeCode.Syntax SYNTAX = new TreeCode.Syntax() {
        public String open(int fn) {
            return "def _q" + fn + "(x):";
        }

        public String close() {
            return "";
        }

        public String ifLe(int var, String threshold) {
            return "if x[" + var + "] <= " + threshold + ":";
        }

        public String orElse() {
            return "else:";
        }

        public String endIf() {
            return "";
        }

        public String ret(String expr) {
            return "return " + expr;
        }

        public String call(int fn) {
            return "_q" + fn + "(x)";
        }

        public String indent() {
            return "    ";
        }
    };
}
