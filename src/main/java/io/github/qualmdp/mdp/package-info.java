/**
 * Factored and flat (sparse) MDPs, value iteration (Jacobi and Gauss-Seidel) and policy iteration, and the policies they return.
 */
package io.github.qualmdp.mdp;
