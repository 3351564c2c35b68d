/**
 * Steps 1 to 6 of the method: the reward tree learned with Weka J48, the Q-tree and its q-states (boxes of {@code <=} / {@code >} constraints), discretizers for the other continuous variables, qualification of samples and the temporally ordered, per-action qualified data sets.
 */
package io.github.qualmdp.qtree;
