/**
 * The Swing viewer: figures as tabs, a scenario picker and a run panel. Reads what the pipeline writes; recomputes nothing on its own.
 */
package io.github.qualmdp.viewer;
