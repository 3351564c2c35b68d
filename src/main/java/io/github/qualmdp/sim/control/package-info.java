/**
 * Control tasks behind the {@link io.github.qualmdp.sim.DynamicSystem} seam (docs/architecture.md §2b):
 * pendulum swing-up, mountain car, a double integrator and cart-pole, each a family of systems
 * whose constants one seed draws ({@link io.github.qualmdp.sim.control.ControlFamilies}). A
 * {@link io.github.qualmdp.sim.control.ControlSystem} adds what a run needs around the dynamics:
 * its oracle grid, its exploration episode length, its discount for its time step and its
 * parameters. A step is a pure function of the state, the action and a fixed number of standard
 * normals, drawn from the generator passed in, so a system, a seed and a policy give one
 * trajectory.
 */
package io.github.qualmdp.sim.control;
