/**
 * The use cases, between the command line and the domain: one job per thing a user asks for
 * ({@link io.github.qualmdp.job.LearnJob learn a log}, {@link io.github.qualmdp.job.RunJob run a
 * simulated system}, {@link io.github.qualmdp.job.CompareJob compare the models over systems},
 * {@link io.github.qualmdp.job.EvaluateJob score a model},
 * {@link io.github.qualmdp.job.ActJob answer a policy}, {@link io.github.qualmdp.job.ExploreJob
 * explore}, {@link io.github.qualmdp.job.AbstractJob abstract a log},
 * {@link io.github.qualmdp.job.FiguresJob redraw a folder's figures}). Each takes one settings
 * record, checked once in its constructor (a bad value is an
 * {@link io.github.qualmdp.files.InvalidInputException} naming the flag, as the command line
 * spells it), and returns an immutable result that the caller prints; what a job says while it
 * works (progress, notes, warnings) goes to a {@link io.github.qualmdp.job.Reporter}. Nothing here
 * imports picocli or Swing: the command line and the viewer both call the jobs.
 */
package io.github.qualmdp.job;
