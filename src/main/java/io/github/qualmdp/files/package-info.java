/**
 * Files that qualmdp writes and the errors it reports for what a user gave it: atomic writes,
 * the {@code --force} rule, owned output folders, and {@link io.github.qualmdp.files.InvalidInputException}
 * with its helpers for input text ({@link io.github.qualmdp.files.Decimals strict decimals},
 * {@link io.github.qualmdp.files.Quote one-line quotations}).
 */
package io.github.qualmdp.files;
