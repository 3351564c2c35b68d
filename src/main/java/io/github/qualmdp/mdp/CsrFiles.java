package io.github.qualmdp.mdp;

import io.github.qualmdp.files.OutputFiles;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * A {@link FlatMdp} as the raw little-endian arrays that reference kernels outside Java read
 * ({@code ../shared/peers/csr_vi.c}): {@code indptr.i32} (S·A + 1 int32 row offsets, row
 * {@code s·A + a}), {@code indices.i32} (nnz int32 successors), {@code data.f64} (nnz float64
 * probabilities) and {@code R.f64} (S·A float64: the expected reward of row {@code s·A + a}, here
 * R(s) on every row of s). Such a kernel computing max<sub>a</sub> [R(s,a) + γ Σ P V] computes
 * R(s) + γ max<sub>a</sub> Σ P V, the same Bellman update as {@link ValueIteration}.
 */
public final class CsrFiles {
    private CsrFiles() {
    }

    /** The names of the four files, in the order they are written. */
    public static final java.util.List<String> FILES = java.util.List.of("indptr.i32", "indices.i32", "data.f64", "R.f64");

    /**
     * Refuses a {@code dir} that the four files cannot be written into, or that holds one of them
     * unless {@code force} ({@link OutputFiles#checkWritable}).
     *
     * @throws io.github.qualmdp.files.InvalidInputException naming the first such file
     */
    public static void checkWritable(Path dir, boolean force) {
        FILES.forEach(f -> OutputFiles.checkWritable(dir.resolve(f), force));
    }

    /**
     * Writes the four files of {@code mdp} into {@code dir} (atomically each; existing files only with
     * {@code force}, all checked before the first is written).
     */
    public static void write(FlatMdp mdp, Path dir, boolean force) {
        checkWritable(dir, force);
        int rows = mdp.states * mdp.actionCount;
        double[] r = new double[rows];
        for (int row = 0; row < rows; row++) {
            r[row] = mdp.reward[row / mdp.actionCount];
        }
        int nnz = mdp.rowPtr[rows];
        OutputFiles.write(dir.resolve(FILES.get(0)), force, out -> ints(out, mdp.rowPtr, rows + 1));
        OutputFiles.write(dir.resolve(FILES.get(1)), force, out -> ints(out, mdp.colIdx, nnz));
        OutputFiles.write(dir.resolve(FILES.get(2)), force, out -> doubles(out, mdp.prob, nnz));
        OutputFiles.write(dir.resolve(FILES.get(3)), force, out -> doubles(out, r, rows));
    }

    /** Reads a file of little-endian float64 values (such as the values a peer kernel writes). */
    public static double[] readDoubles(Path file) throws IOException {
        byte[] b;
        try (InputStream in = Files.newInputStream(file)) {
            b = in.readAllBytes();
        }
        if (b.length % 8 != 0) {
            throw new IOException(file + ": " + b.length + " bytes is not a whole number of float64 values");
        }
        double[] v = new double[b.length / 8];
        ByteBuffer.wrap(b).order(ByteOrder.LITTLE_ENDIAN).asDoubleBuffer().get(v);
        return v;
    }

    private static void ints(OutputStream out, int[] a, int n) throws IOException {
        ByteBuffer buf = ByteBuffer.allocate(1 << 16).order(ByteOrder.LITTLE_ENDIAN);
        for (int i = 0; i < n; i++) {
            if (buf.remaining() < 4) {
                out.write(buf.array(), 0, buf.position());
                buf.clear();
            }
            buf.putInt(a[i]);
        }
        out.write(buf.array(), 0, buf.position());
    }

    private static void doubles(OutputStream out, double[] a, int n) throws IOException {
        ByteBuffer buf = ByteBuffer.allocate(1 << 16).order(ByteOrder.LITTLE_ENDIAN);
        for (int i = 0; i < n; i++) {
            if (buf.remaining() < 8) {
                out.write(buf.array(), 0, buf.position());
                buf.clear();
            }
            buf.putDouble(a[i]);
        }
        out.write(buf.array(), 0, buf.position());
    }
}
