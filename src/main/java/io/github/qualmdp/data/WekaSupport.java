package io.github.qualmdp.data;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.logging.Level;
import java.util.logging.Logger;

/**
 * Tames Weka's start-up side effects (docs/architecture.md §4) before any Weka class runs: its package
 * manager's home ({@code WEKA_HOME}) goes to one folder per user under the temporary folder
 * ({@code qualmdp-wekahome-<user>}, reused by every run) instead of {@code ~/wekafiles}, and the
 * netlib ARPACK warnings are silenced. Idempotent and thread-safe;
 * every class that calls Weka calls {@link #init()} first.
 */
public final class WekaSupport {
    private static final Logger NETLIB = Logger.getLogger("com.github.fommil.netlib");
    private static volatile boolean done;

    private WekaSupport() {
    }

    /** Prepares Weka once per JVM; honours an explicit {@code WEKA_HOME} environment variable. */
    public static synchronized void init() {
        if (done) {
            return;
        }
        NETLIB.setLevel(Level.OFF);
        Logger.getLogger("com.github.fommil.netlib.ARPACK").setLevel(Level.OFF);
        Logger.getLogger("com.github.fommil.netlib.BLAS").setLevel(Level.OFF);
        Logger.getLogger("com.github.fommil.netlib.LAPACK").setLevel(Level.OFF);
        String home = System.getenv("WEKA_HOME");
        if (home == null || home.isBlank()) {
            try {
                String user = System.getProperty("user.name", "user").replaceAll("[^A-Za-z0-9._-]", "_");
                Path dir = Path.of(System.getProperty("java.io.tmpdir"), "qualmdp-wekahome-" + user);
                Files.createDirectories(dir);
                home = dir.toString();
            } catch (IOException e) {
                throw new UncheckedIOException("cannot create a WEKA_HOME folder", e);
            }
        }
        weka.core.Environment.getSystemWide().addVariableSystemWide("WEKA_HOME", home);
        done = true;
    }
}
