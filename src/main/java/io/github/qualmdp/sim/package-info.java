/**
 * The continuous robot world of the paper: move dynamics with slip and Gaussian noise, clipping and obstacles, the reward of a position, the bound sensors, and random exploration into a transition log. Every random choice comes from a seeded generator passed in.
 */
package io.github.qualmdp.sim;
