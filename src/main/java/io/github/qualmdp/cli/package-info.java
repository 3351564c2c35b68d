/**
 * The picocli command line: one {@code Callable<Integer>} per command, exit status 0 (success), 2 (bad input, one line naming the file and the problem) or 1 (internal error).
 */
package io.github.qualmdp.cli;
