package io.github.qualmdp.cli;

import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.WorldFamily;
import io.github.qualmdp.scenario.WorldGenerator;
import io.github.qualmdp.sim.control.ControlFamilies;
import io.github.qualmdp.sim.control.ControlSystem;

import java.util.List;

import picocli.CommandLine.ITypeConverter;
import picocli.CommandLine.TypeConversionException;

/**
 * A family of generated worlds or of control systems and the seeds of its members, as
 * {@code compare --generated} takes them: {@code FAMILY:SEEDS} ({@code standard:1001-1300},
 * {@code pendulum:101-200}), or {@code SEEDS} alone for the default robot family; the seeds in the
 * syntax of {@link SeedList}. Exactly one of {@code family} (a robot world family) and
 * {@code control} (a control-task family) is set.
 */
record GeneratedWorlds(WorldFamily family, ControlFamilies control, SeedList seeds) {
    /**
     * Parses {@code spec}.
     *
     * @throws IllegalArgumentException naming an unknown family (and the declared ones) or bad seeds
     */
    static GeneratedWorlds parse(String spec) {
        int colon = spec.indexOf(':');
        String name = colon < 0 ? WorldFamily.DEFAULT : spec.substring(0, colon).strip();
        SeedList seeds = SeedList.parse(colon < 0 ? spec : spec.substring(colon + 1));
        if (ControlFamilies.names().contains(name)) {
            return new GeneratedWorlds(null, ControlFamilies.of(name), seeds);
        }
        try {
            return new GeneratedWorlds(WorldFamily.named(name), null, seeds);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException(e.getMessage() + "; control families: "
                    + String.join(", ", ControlFamilies.names()), e);
        }
    }

    /** The label of the set in tables: {@code family:seeds}. */
    String label() {
        return (control != null ? control.family() : family.name()) + ":" + seeds.spec().strip();
    }

    /** The worlds of a robot family, in seed order (generated in parallel; each is a function of its seed); none for a control family. */
    List<Scenario> worlds() {
        return control != null ? List.of()
                : seeds.seeds().parallelStream().map(s -> WorldGenerator.generate(family, s)).toList();
    }

    /** The systems of a control family, in seed order; none for a robot family. */
    List<ControlSystem> systems() {
        return control == null ? List.of() : seeds.seeds().stream().map(control::create).toList();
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
