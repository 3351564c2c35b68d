/**
 * The policy as code: a learned model's policy written as a self-contained source file with no
 * dependency ({@code qualmdp export-policy}), for a controller that runs no JVM. A
 * {@link io.github.qualmdp.export.PolicyProgram} holds what a language needs, apart from any
 * language: the state variables in schema order with their checks (the Q-tree's domain, the
 * discretizers' cut points, the nominal values), the Q-tree's nested {@code <=} tests, the
 * factors' mixed radix and the action table. A {@link io.github.qualmdp.export.SourceLanguage}
 * writes it in one language (Python, C, Java); {@link io.github.qualmdp.export.TreeCode} writes the
 * tests as nested {@code if}s split into functions of bounded depth, and
 * {@link io.github.qualmdp.export.Literals} writes every number so that it reads back to the same
 * double, so that a generated file answers exactly as {@code qualmdp act}. Imports {@code learn},
 * {@code qtree} and {@code data}, nothing of the command line.
 */
package io.github.qualmdp.export;
