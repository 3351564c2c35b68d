/**
 * Step 7 of the method: sufficient statistics, the Bayesian-Dirichlet scores, the in-house K2 search, CPT estimation and the two-stage dynamic Bayesian networks ({@code Dbn}) per action, with XML BIF export.
 */
package io.github.qualmdp.bn;
