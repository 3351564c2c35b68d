package io.github.qualmdp.bench;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;

/**
 * The read bandwidth a Java loop reaches: sums a {@code long[]} split into one contiguous chunk per
 * thread. With one stream a thread reads its chunk front to back; with four it reads the four
 * quarters of its chunk side by side, each into its own accumulator. A single sequential stream
 * of scalar loads (C2 does not vectorise this reduction) keeps too few cache-line misses in flight
 * to saturate memory, whatever the number of accumulators; four streams keep four times as many
 * and reach what a vectorised C loop reaches. Bytes counted as STREAM does (8 per element).
 */
final class ReadProbe {
    private ReadProbe() {
    }

    /** {best, median} bytes per second over {@code passes} timed passes after one untimed warm-up pass. */
    static double[] measure(long[] a, int threads, int streams, int passes) throws Exception {
        ExecutorService pool = Executors.newFixedThreadPool(threads, r -> {
            Thread t = new Thread(r, "read-probe");
            t.setDaemon(true);
            return t;
        });
        try {
            double[] ns = new double[passes];
            long sink = 0;
            for (int p = -1; p < passes; p++) {
                CountDownLatch go = new CountDownLatch(1);
                List<Future<Long>> fs = new ArrayList<>();
                for (int t = 0; t < threads; t++) {
                    int lo = (int) ((long) a.length * t / threads);
                    int hi = (int) ((long) a.length * (t + 1) / threads);
                    fs.add(pool.submit(() -> {
                        go.await();
                        return streams == 1 ? sum(a, lo, hi) : sum4(a, lo, hi);
                    }));
                }
                Thread.sleep(1); // let the workers reach the latch
                long t0 = System.nanoTime();
                go.countDown();
                for (Future<Long> f : fs) {
                    sink += f.get();
                }
                long el = System.nanoTime() - t0;
                if (p >= 0) {
                    ns[p] = el;
                }
            }
            if (sink != (long) a.length * (passes + 1) * a[0]) {
                throw new IllegalStateException("read probe summed " + sink);
            }
            Arrays.sort(ns);
            double bytes = 8.0 * a.length;
            return new double[] {bytes / (ns[0] / 1e9), bytes / (ns[passes / 2] / 1e9)};
        } finally {
            pool.shutdownNow();
        }
    }

    static long sum(long[] a, int lo, int hi) {
        long s = 0;
        for (int i = lo; i < hi; i++) {
            s += a[i];
        }
        return s;
    }

    /** The four quarters of [lo, hi) read side by side. */
    static long sum4(long[] a, int lo, int hi) {
        int q = (hi - lo) / 4;
        int b1 = lo + q;
        int b2 = lo + 2 * q;
        int b3 = lo + 3 * q;
        long s0 = 0;
        long s1 = 0;
        long s2 = 0;
        long s3 = 0;
        for (int i = 0; i < q; i++) {
            s0 += a[lo + i];
            s1 += a[b1 + i];
            s2 += a[b2 + i];
            s3 += a[b3 + i];
        }
        for (int i = lo + 4 * q; i < hi; i++) {
            s0 += a[i];
        }
        return s0 + s1 + s2 + s3;
    }
}
