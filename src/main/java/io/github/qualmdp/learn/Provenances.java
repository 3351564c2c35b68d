package io.github.qualmdp.learn;

import io.github.qualmdp.files.Provenance;

/** Builds the {@link Provenance} of learned models and the versions that every record names. */
public final class Provenances {
    private Provenances() {
    }

    /** Provenance of a model learned with {@code o} from data of digest {@code dataSha256}; {@code seed} may be null. */
    public static Provenance of(String dataSha256, int rows, Long seed, LearnOptions o) {
        return new Provenance(new Provenance.Data(dataSha256, rows), seed, options(o), versions());
    }

    /** The learning options as recorded. */
    public static Provenance.Options options(LearnOptions o) {
        return new Provenance.Options(o.rewardVariables(), o.maxRewardClasses(), o.j48().wekaOptions(),
                o.discretize().stream().map(Object::toString).toList(), o.k2().toString(), o.prior().label(),
                o.motion() == null ? null : o.motion().label(), o.solver().toString());
    }

    /** This program's versions: qualmdp (from the jar, {@code dev} from classes), Java's specification, Weka. */
    public static Provenance.Versions versions() {
        return new Provenance.Versions(qualmdpVersion(), System.getProperty("java.specification.version"),
                weka.core.Version.VERSION);
    }

    /** The project version from the jar manifest, or {@code dev} when run from classes. */
    public static String qualmdpVersion() {
        String v = Provenances.class.getPackage().getImplementationVersion();
        return v == null ? "dev" : v;
    }
}
