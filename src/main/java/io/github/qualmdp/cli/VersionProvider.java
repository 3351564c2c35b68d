package io.github.qualmdp.cli;

import picocli.CommandLine.IVersionProvider;

/** {@code --version}: the jar's version, Java's and Weka's. */
public final class VersionProvider implements IVersionProvider {
    /** The project version from the jar manifest, or {@code dev} when run from classes. */
    public static String version() {
        return io.github.qualmdp.learn.Provenances.qualmdpVersion();
    }

    @Override
    public String[] getVersion() {
        return new String[] {
            "qualmdp " + version(),
            "Java " + System.getProperty("java.version") + ", Weka " + io.github.qualmdp.learn.Provenances.wekaVersion(),
        };
    }
}
