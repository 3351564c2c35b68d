package io.github.qualmdp.files;

/**
 * User text quoted in a one-line message ({@link InvalidInputException}): control and line
 * separator characters become spaces and long text is cut, so that a 5 MB token or a stray
 * newline in an input never makes a message longer than a line.
 */
public final class Quote {
    /** The longest quotation {@link #oneLine} keeps. */
    public static final int MAX = 300;

    private Quote() {
    }

    /** {@code s} on one line, at most {@code max} characters (then {@code ...}); "null" for null. */
    public static String text(String s, int max) {
        if (s == null) {
            return "null";
        }
        StringBuilder b = new StringBuilder(Math.min(s.length(), max) + 3);
        for (int i = 0; i < s.length() && b.length() < max; i++) {
            char c = s.charAt(i);
            b.append(Character.isISOControl(c) || c == '\u2028' || c == '\u2029' ? ' ' : c);
        }
        if (s.length() > max) {
            b.append("...");
        }
        return b.toString();
    }

    /** {@code s} on one line, at most {@link #MAX} characters. */
    public static String oneLine(String s) {
        return text(s, MAX);
    }

    /**
     * A limit of the JSON parser in words, without the name of the Jackson method that sets it
     * ({@code StreamReadConstraints.getMaxNestingDepth()}), which means nothing to the file's author.
     */
    public static String jsonLimit(String jackson) {
        String m = jackson == null ? "" : jackson;
        java.util.regex.Matcher max = java.util.regex.Pattern.compile("maximum allowed \\((\\d+)").matcher(m);
        String limit = max.find() ? max.group(1) : "the parser's limit";
        if (m.contains("nesting depth")) {
            return "arrays and objects nested more than " + limit + " deep";
        }
        if (m.contains("Number value length") || m.contains("Number length")) {
            return "a number of more than " + limit + " digits; expected a number such as 0.5 or 1e-3";
        }
        if (m.contains("String value length") || m.contains("Name length")) {
            return "a string of more than " + limit + " characters";
        }
        return "beyond the JSON parser's limits: " + m.replaceAll(",? *from `[^`]*`", "");
    }
}
