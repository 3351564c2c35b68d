/**
 * Transition logs and their schema (state variables at t and t+1, action, reward); their input,
 * in one pass from ARFF or CSV straight into primitive columns with strict validation and limits
 * ({@code TransitionIO}, {@code LogFormat}), and output ({@code ArffWriter}: Weka's ARFF layout with
 * shortest round-trip numbers; CSV); and integer-coded discrete data sets ({@code DiscreteVariable},
 * {@code DiscreteDataset}) shared by the abstraction and the network learner.
 */
package io.github.qualmdp.data;
