/**
 * Files that qualmdp writes and the errors it reports for what a user gave it: atomic writes,
 * the {@code --force} rule, owned output folders, and {@link io.github.qualmdp.files.InvalidInputException}.
 */
package io.github.qualmdp.files;
