/**
 * The robot's motion as its log shows it, used as a prior for transition estimates: the
 * displacement of each action (the same wherever the robot is, away from obstacles), the free space
 * the robot visited ({@link io.github.qualmdp.motion.OccupancyMap}), and from both the distribution
 * of the q-state a move lands in ({@link io.github.qualmdp.motion.MotionPrior}). Needs only the log:
 * no simulator, no scenario.
 */
package io.github.qualmdp.motion;
