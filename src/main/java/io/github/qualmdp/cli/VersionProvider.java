package io.github.qualmdp.cli;

import picocli.CommandLine.IVersionProvider;

/** {@code --version}: the jar's version, Java's and Weka's. */
public final class VersionProvider implements IVersionProvider {
    /** The project version from the jar manifest, or {@code dev} when run from classes. */
    public static String version() {
        String v = VersionProvider.class.getPackage().getImplementationVersion();
        return v == null ? "dev" : v;
    }

    @Override
    public String[] getVersion() {
        return new String[] {
            "qualmdp " + version(),
            "Java " + System.getProperty("java.version") + ", Weka " + weka.core.Version.VERSION,
        };
    }
}
