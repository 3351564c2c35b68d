/**
 * The figures, built with JFreeChart apart from any window and written as PNG headless: the area, the reward tree, the partition, the policies, the value function and the comparison.
 */
package io.github.qualmdp.chart;
