package io.github.qualmdp.data;

/**
 * The values of a log's terminal column ({@link LogFormat#terminalColumn()}): {@code 1} or
 * {@code true} when the row's next state ended its episode, {@code 0} or {@code false} when not
 * (either case of the words). Anything else is refused by the readers at its line and column:
 * a flag that is half a number (0.5) or a word ({@code yes}) is a column read wrongly, not a
 * state that is a little terminal.
 */
final class TerminalFlags {
    /** What a value of the column must be, as the readers' errors say it. */
    static final String EXPECTED = "expected 0 or 1 (or true/false) for whether the next state ended the episode";

    private TerminalFlags() {
    }

    /** 1 for a terminal flag, 0 for not, -1 for anything else, of the bytes {@code b[off..off+len)}. */
    static int parse(byte[] b, int off, int len) {
        if (len == 1) {
            return b[off] == '1' ? 1 : b[off] == '0' ? 0 : -1;
        }
        if (len == 4 && word(b, off, "true")) {
            return 1;
        }
        if (len == 5 && word(b, off, "false")) {
            return 0;
        }
        return -1;
    }

    private static boolean word(byte[] b, int off, String w) {
        for (int i = 0; i < w.length(); i++) {
            if ((b[off + i] | 0x20) != w.charAt(i)) {
                return false;
            }
        }
        return true;
    }
}
