/**
 * The scenario file (docs/architecture.md §2): records for the area, regions, obstacles, noise and exploration settings, read from JSON with Jackson and validated where they enter; the bundled scenarios by name; seeded generated worlds of a family ({@link io.github.qualmdp.scenario.WorldGenerator}), the reachability check they pass, and a writer of scenario files.
 */
package io.github.qualmdp.scenario;
