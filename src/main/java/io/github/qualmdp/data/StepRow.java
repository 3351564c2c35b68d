package io.github.qualmdp.data;

/** A step row's fields, copied out of its line: field i is {@code buf[off[i] .. off[i] + len[i])}. */
final class StepRow {
    byte[] buf = new byte[256];
    final int[] off;
    final int[] len;
    int used;
    long line;

    StepRow(int w) {
        off = new int[w];
        len = new int[w];
    }

    void set(int i, byte[] from, int at, int n) {
        if (used + n > buf.length) {
            buf = java.util.Arrays.copyOf(buf, Math.max(2 * buf.length, used + n));
        }
        System.arraycopy(from, at, buf, used, n);
        off[i] = used;
        len[i] = n;
        used += n;
    }

    boolean sameField(StepRow o, int i) {
        return java.util.Arrays.equals(buf, off[i], off[i] + len[i], o.buf, o.off[i], o.off[i] + len[i]);
    }
}
