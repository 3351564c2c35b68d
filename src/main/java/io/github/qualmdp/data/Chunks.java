package io.github.qualmdp.data;

import java.util.ArrayList;
import java.util.List;

/**
 * A column that grows in fixed chunks while a log is read (no doubling and copying of one big
 * array), then becomes one exact array; each chunk is released as it is copied, so turning all
 * columns into arrays one after the other needs only one column's worth of extra memory.
 */
final class Chunks {
    static final int SIZE = 1 << 16;

    /** Doubles. */
    static final class Doubles {
        private final List<double[]> full = new ArrayList<>();
        private double[] cur = new double[SIZE];
        private int n;
        private long size;

        void add(double v) {
            if (n == SIZE) {
                full.add(cur);
                cur = new double[SIZE];
                n = 0;
            }
            cur[n++] = v;
            size++;
        }

        long size() {
            return size;
        }

        /** The values as one array; this column is empty afterwards. */
        double[] toArray() {
            double[] out = new double[Math.toIntExact(size)];
            int at = 0;
            for (int i = 0; i < full.size(); i++) {
                System.arraycopy(full.get(i), 0, out, at, SIZE);
                full.set(i, null);
                at += SIZE;
            }
            System.arraycopy(cur, 0, out, at, n);
            full.clear();
            cur = new double[0];
            n = 0;
            size = 0;
            return out;
        }
    }

    /** Ints (nominal codes). */
    static final class Ints {
        private final List<int[]> full = new ArrayList<>();
        private int[] cur = new int[SIZE];
        private int n;
        private long size;

        void add(int v) {
            if (n == SIZE) {
                full.add(cur);
                cur = new int[SIZE];
                n = 0;
            }
            cur[n++] = v;
            size++;
        }

        long size() {
            return size;
        }

        /** The codes as one array; this column is empty afterwards. */
        int[] toArray() {
            int[] out = new int[Math.toIntExact(size)];
            int at = 0;
            for (int i = 0; i < full.size(); i++) {
                System.arraycopy(full.get(i), 0, out, at, SIZE);
                full.set(i, null);
                at += SIZE;
            }
            System.arraycopy(cur, 0, out, at, n);
            clear();
            return out;
        }

        /** The codes mapped through {@code map} as doubles; this column is empty afterwards. */
        double[] toDoubles(double[] map) {
            double[] out = new double[Math.toIntExact(size)];
            int at = 0;
            for (int i = 0; i < full.size(); i++) {
                int[] c = full.get(i);
                for (int j = 0; j < SIZE; j++) {
                    out[at++] = map[c[j]];
                }
                full.set(i, null);
            }
            for (int j = 0; j < n; j++) {
                out[at++] = map[cur[j]];
            }
            clear();
            return out;
        }

        /** The codes mapped through {@code map} into a new chunked column of doubles; this one is emptied. */
        Doubles mapToDoubles(double[] map) {
            Doubles d = new Doubles();
            for (int i = 0; i < full.size(); i++) {
                int[] c = full.get(i);
                for (int j = 0; j < SIZE; j++) {
                    d.add(map[c[j]]);
                }
                full.set(i, null);
            }
            for (int j = 0; j < n; j++) {
                d.add(map[cur[j]]);
            }
            clear();
            return d;
        }

        private void clear() {
            full.clear();
            cur = new int[0];
            n = 0;
            size = 0;
        }
    }

    private Chunks() {
    }
}
