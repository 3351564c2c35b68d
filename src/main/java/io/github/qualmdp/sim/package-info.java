/**
 * Simulated systems: the seam {@link io.github.qualmdp.sim.DynamicSystem} (variables with bounds
 * and periods, actions, dynamics, reward of a state and an action, termination, starts), the
 * paper's continuous robot world behind it ({@link io.github.qualmdp.sim.World}: move dynamics
 * with slip and Gaussian noise, clipping and obstacles, the reward of a position, the bound
 * sensors), and random exploration of any system into a transition log. Every random choice comes
 * from a seeded generator passed in.
 */
package io.github.qualmdp.sim;
