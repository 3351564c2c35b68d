package io.github.qualmdp.job;

import io.github.qualmdp.data.VariableRange;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.Quote;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The ranges a user declares on the command line: {@code --bounds VAR=LO:HI} and
 * {@code --periodic VAR=LO:HI}, each repeatable or a comma-separated list, parsed and checked
 * ({@link #parse}) into one range per variable. Whether each names a numeric variable of the log
 * is checked once the log is read ({@link io.github.qualmdp.data.DeclaredRanges}).
 */
public final class DeclaredVariables {
    /** The bounds flag. */
    public static final String BOUNDS = "--bounds";
    /** The period flag. */
    public static final String PERIODIC = "--periodic";

    private DeclaredVariables() {
    }

    /**
     * The ranges of {@code bounds} and {@code periodic} (each entry {@code VAR=LO:HI}), by variable
     * in the order given, bounds first.
     *
     * @throws InvalidInputException one line naming the flag and the entry: not {@code VAR=LO:HI}, a
     *         bound that is not a finite decimal, {@code LO >= HI}, a variable declared twice
     */
    public static Map<String, VariableRange> parse(List<String> bounds, List<String> periodic) {
        Map<String, VariableRange> out = new LinkedHashMap<>();
        for (String b : bounds) {
            add(out, BOUNDS, b, false);
        }
        for (String p : periodic) {
            add(out, PERIODIC, p, true);
        }
        return out;
    }

    private static void add(Map<String, VariableRange> out, String flag, String entry, boolean periodic) {
        String shown = flag + " '" + Quote.text(entry, 60) + "'";
        int eq = entry.indexOf('=');
        int colon = entry.indexOf(':', Math.max(0, eq));
        if (eq <= 0 || colon < 0 || entry.substring(0, eq).isBlank()) {
            throw new InvalidInputException(shown + ": expected VAR=LO:HI (theta=-3.14159:3.14159)");
        }
        String name = entry.substring(0, eq).trim();
        double lo = bound(shown, entry.substring(eq + 1, colon), "LO");
        double hi = bound(shown, entry.substring(colon + 1), "HI");
        if (!(hi > lo)) {
            throw new InvalidInputException(shown + ": LO must be below HI, got " + lo + " and " + hi);
        }
        VariableRange before = out.put(name, new VariableRange(lo, hi, periodic));
        if (before != null) {
            throw new InvalidInputException(shown + ": '" + Quote.text(name, 40) + "' is declared twice (--bounds and "
                    + "--periodic name each variable once; a period is its bounds)");
        }
    }

    private static double bound(String shown, String text, String what) {
        double v = io.github.qualmdp.files.Decimals.parse(text.trim());
        if (!Double.isFinite(v)) {
            throw new InvalidInputException(shown + ": " + what + " '" + Quote.text(text, 30) + "' is not a finite "
                    + "decimal number");
        }
        return v;
    }
}
