/**
 * The scenario file (DESIGN.md §2): records for the area, regions, obstacles, noise and exploration settings, read from JSON with Jackson and validated where they enter; the bundled scenarios by name.
 */
package io.github.qualmdp.scenario;
