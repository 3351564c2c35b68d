package io.github.qualmdp.viewer;

/** Where the viewer reports a problem to the person: a message dialog in the window, a list in tests. */
@FunctionalInterface
public interface ErrorSink {
    /** Shows {@code message} (plain text, no stack trace) under {@code title}. */
    void show(String title, String message);
}
