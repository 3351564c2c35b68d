package io.github.qualmdp.scenario;

import java.util.Objects;

/**
 * A reward region: every position in {@code shape} earns {@code reward} (the first region in file
 * order that contains a position decides). The name is for people (charts, reports); a file may
 * omit it, and the reader then names the region {@code region<k>} (k from 1).
 */
public record Region(String name, Shape shape, double reward) {
    public Region {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(shape, "shape");
        if (name.isBlank()) {
            throw new IllegalArgumentException("name is blank");
        }
        Checks.finite("reward", reward);
    }
}
