package io.github.qualmdp.cli;

import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.WorldFamily;
import io.github.qualmdp.scenario.WorldGenerator;

import java.util.List;

import picocli.CommandLine.ITypeConverter;
import picocli.CommandLine.TypeConversionException;

/**
 * A family of generated worlds and the seeds of its worlds, as {@code compare --generated} takes
 * them: {@code FAMILY:SEEDS} ({@code standard:1001-1300}), or {@code SEEDS} alone for the default
 * family; the seeds in the syntax of {@link SeedList}.
 */
record GeneratedWorlds(WorldFamily family, SeedList seeds) {
    /**
     * Parses {@code spec}.
     *
     * @throws IllegalArgumentException naming an unknown family (and the declared ones) or bad seeds
     */
    static GeneratedWorlds parse(String spec) {
        int colon = spec.indexOf(':');
        String name = colon < 0 ? WorldFamily.DEFAULT : spec.substring(0, colon).strip();
        return new GeneratedWorlds(WorldFamily.named(name), SeedList.parse(colon < 0 ? spec : spec.substring(colon + 1)));
    }

    /** The label of the set in tables: {@code family:seeds}. */
    String label() {
        return family.name() + ":" + seeds.spec().strip();
    }

    /** The worlds, in seed order (generated in parallel; each is a function of its seed). */
    List<Scenario> worlds() {
        return seeds.seeds().parallelStream().map(s -> WorldGenerator.generate(family, s)).toList();
    }

    @Override
    public String toString() {
        return label();
    }

    /** Picocli's converter: a bad spec is a usage error (exit status 2). */
    static final class Converter implements ITypeConverter<GeneratedWorlds> {
        @Override
        public GeneratedWorlds convert(String value) {
            try {
                return parse(value);
            } catch (IllegalArgumentException e) {
                throw new TypeConversionException(e.getMessage());
            }
        }
    }
}
