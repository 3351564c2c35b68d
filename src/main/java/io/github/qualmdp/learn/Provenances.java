package io.github.qualmdp.learn;

import io.github.qualmdp.files.Provenance;

/** Builds the {@link Provenance} of learned models and the versions that every record names. */
public final class Provenances {
    private Provenances() {
    }

    /** Provenance of a model learned with {@code o} from data of digest {@code dataSha256}; {@code seed} may be null. */
    public static Provenance of(String dataSha256, int rows, Long seed, LearnOptions o) {
        return new Provenance(new Provenance.Data(dataSha256, rows), seed, null, options(o, RewardTime.T), versions());
    }

    /** Provenance of a model learned from a log whose rewards belong to the states at {@code rewardOf}. */
    public static Provenance of(String dataSha256, int rows, Long seed, LearnOptions o, RewardTime rewardOf) {
        return new Provenance(new Provenance.Data(dataSha256, rows), seed, null, options(o, rewardOf), versions());
    }

    /** Provenance of a model learned from an exploration of scenario {@code s}. */
    public static Provenance of(String dataSha256, int rows, Long seed, LearnOptions o,
                                io.github.qualmdp.scenario.Scenario s) {
        return new Provenance(new Provenance.Data(dataSha256, rows), seed, scenario(s), options(o, RewardTime.T),
                versions());
    }

    /** How a model records scenario {@code s}: its name and the digest of its canonical JSON ({@code ScenarioWriter.digest}). */
    public static Provenance.Scenario scenario(io.github.qualmdp.scenario.Scenario s) {
        return new Provenance.Scenario(s.name(), io.github.qualmdp.scenario.ScenarioWriter.digest(s));
    }

    /**
     * Whether {@code sha256} is how a model file records scenario {@code s}: its digest now, or the
     * digest of its {@code toString()} that the previous version recorded (such a model stays
     * evaluable in its scenario).
     */
    public static boolean recordedAs(io.github.qualmdp.scenario.Scenario s, String sha256) {
        return scenario(s).sha256().equals(sha256)
                || io.github.qualmdp.files.Hashes.sha256(s.toString()).equals(sha256);
    }

    /** The learning options as recorded (rewards at t). */
    public static Provenance.Options options(LearnOptions o) {
        return options(o, RewardTime.T);
    }

    /** The learning options as recorded, with the rewards' time. */
    public static Provenance.Options options(LearnOptions o, RewardTime rewardOf) {
        return new Provenance.Options(rewardOf.label(), o.rewardVariables(), o.maxRewardClasses(), o.j48().wekaOptions(),
                o.discretize().stream().map(Object::toString).toList(), o.k2().toString(), o.prior().label(),
                o.motion() == null ? null : o.motion().label(), o.solver().toString(), o.j48().sampleLimit());
    }

    /** This program's versions: qualmdp (from the jar, {@code dev} from classes), Java's specification, Weka. */
    public static Provenance.Versions versions() {
        return new Provenance.Versions(qualmdpVersion(), System.getProperty("java.specification.version"),
                wekaVersion());
    }

    /** Where the Weka jar keeps its Maven coordinates, version included. */
    static final String WEKA_POM = "/META-INF/maven/nz.ac.waikato.cms.weka/weka-stable/pom.properties";

    /**
     * The version of the Weka jar on the class path, from its Maven metadata ({@code 3.8.7}): Weka's
     * own {@code weka.core.Version} reads a {@code version.txt} that says {@code 3.8.8-SNAPSHOT} in
     * the 3.8.7 release. Falls back to that text when the metadata is missing.
     */
    public static String wekaVersion() {
        String v = WEKA_VERSION;
        if (v == null) {
            v = weka.core.Version.VERSION;
            try (java.io.InputStream in = weka.core.Version.class.getResourceAsStream(WEKA_POM)) {
                if (in != null) {
                    java.util.Properties p = new java.util.Properties();
                    p.load(in);
                    v = p.getProperty("version", v);
                }
            } catch (java.io.IOException e) {
                // keep Weka's own text
            }
            WEKA_VERSION = v;
        }
        return v;
    }

    private static volatile String WEKA_VERSION;

    /** The project version from the jar manifest, or {@code dev} when run from classes. */
    public static String qualmdpVersion() {
        String v = Provenances.class.getPackage().getImplementationVersion();
        return v == null ? "dev" : v;
    }
}
