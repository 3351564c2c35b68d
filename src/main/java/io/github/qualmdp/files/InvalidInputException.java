package io.github.qualmdp.files;

import java.nio.file.Path;

/**
 * Input that a user supplied is wrong: a file that does not parse, a value out of range, a missing
 * column. The message is one line that names the file (and line, where known) and what was
 * expected; the CLI prints it and exits with status 2, without a stack trace.
 */
public class InvalidInputException extends IllegalArgumentException {
    private static final long serialVersionUID = 1L;

    /** A message that already names its source. */
    public InvalidInputException(String message) {
        super(message);
    }

    /** A message that already names its source, with the low-level cause kept for debugging. */
    public InvalidInputException(String message, Throwable cause) {
        super(message, cause);
    }

    /** {@code file: message}. */
    public static InvalidInputException at(Path file, String message) {
        return new InvalidInputException(file + ": " + message);
    }

    /** {@code file:line: message}; {@code line} counts from 1. */
    public static InvalidInputException at(Path file, long line, String message) {
        return new InvalidInputException(file + ":" + line + ": " + message);
    }
}
