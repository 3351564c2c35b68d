/**
 * The picocli command line: one {@code Callable<Integer>} per command, exit status 0 (success), 2 (bad input, one line naming the file and the problem) or 1 (internal error).
 * A command parses its flags (shared as mixins, each option declared once), builds the settings of a
 * job of {@link io.github.qualmdp.job}, runs it with {@link io.github.qualmdp.cli.Progress} as its
 * reporter and prints the job's result.
 */
package io.github.qualmdp.cli;
