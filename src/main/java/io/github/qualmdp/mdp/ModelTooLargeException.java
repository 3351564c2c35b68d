package io.github.qualmdp.mdp;

/**
 * Thrown before allocating a model whose estimated memory would not fit in the heap that is
 * left ({@link Runtime#maxMemory()} minus what is in use), or whose arrays would exceed Java's
 * array length limit. The message names the estimate in bytes and the heap limit.
 */
public class ModelTooLargeException extends IllegalArgumentException {
    private final long estimatedBytes;

    public ModelTooLargeException(String what, long estimatedBytes) {
        super(what + ": needs about " + estimatedBytes + " bytes (" + mib(estimatedBytes) + " MiB), but the heap"
                + " has " + available() + " bytes free of Runtime.maxMemory() = " + Runtime.getRuntime().maxMemory()
                + " bytes; raise -Xmx or shrink the model");
        this.estimatedBytes = estimatedBytes;
    }

    /** The estimated memory of the model, in bytes. */
    public long estimatedBytes() {
        return estimatedBytes;
    }

    /** Heap still available: maxMemory minus the memory in use now. */
    public static long available() {
        Runtime rt = Runtime.getRuntime();
        return rt.maxMemory() - (rt.totalMemory() - rt.freeMemory());
    }

    /** Throws unless {@code bytes} fit in the available heap. */
    public static void requireFits(String what, long bytes) {
        if (bytes < 0 || bytes > available()) {
            throw new ModelTooLargeException(what, bytes < 0 ? Long.MAX_VALUE : bytes);
        }
    }

    private static long mib(long b) {
        return b >> 20;
    }
}
