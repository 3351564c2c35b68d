/**
 * Files that qualmdp writes and the errors it reports for what a user gave it: atomic writes and
 * the {@code --force} rule ({@link io.github.qualmdp.files.OutputFiles}), run folders with their
 * layout, record, manifest, in-progress marker and lock ({@link io.github.qualmdp.files.RunFolder},
 * {@link io.github.qualmdp.files.RunRecord}, {@link io.github.qualmdp.files.FolderLock}), the
 * provenance of outputs, and {@link io.github.qualmdp.files.InvalidInputException} with its helpers
 * for input text ({@link io.github.qualmdp.files.Decimals strict decimals},
 * {@link io.github.qualmdp.files.Quote one-line quotations}).
 */
package io.github.qualmdp.files;
