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
}
