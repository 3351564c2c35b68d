/**
 * Developer benchmarks of the pipeline's stages, apart from the user's command line: their own
 * entry point ({@link io.github.qualmdp.bench.BenchMain}: {@code java -cp target/qualmdp.jar
 * io.github.qualmdp.bench.BenchMain COMMAND}), one picocli command per stage (act, explore, k2,
 * learn, qtree, vi), child JVMs measured from outside ({@link io.github.qualmdp.bench.ChildRun})
 * and a read-bandwidth probe. Built and tested with the product; {@code docs/benchmarks.md}.
 */
package io.github.qualmdp.bench;
