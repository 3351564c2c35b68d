/**
 * Transition logs and their schema (state variables at t and t+1, action, reward), their ARFF and CSV input and output, and integer-coded discrete data sets ({@code DiscreteVariable}, {@code DiscreteDataset}) shared by the abstraction and the network learner.
 */
package io.github.qualmdp.data;
