package io.github.qualmdp.eval;

import io.github.qualmdp.files.Hashes;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.OutputFiles;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.ScenarioWriter;
import io.github.qualmdp.sim.World;

import java.io.ByteArrayInputStream;
import java.io.DataInputStream;
import java.io.DataOutputStream;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.Arrays;

/**
 * A solved {@link Oracle} kept in a file ({@code oracle.bin}) so that a rerun need not solve it
 * again. The file names what the oracle was computed from (the digest of the scenario, and of the
 * scenario, discount, oracle options and algorithm version together) and ends with the SHA-256 of
 * everything before it; it is used only when both match and every action and value is valid, and
 * is recomputed otherwise. Layout: magic {@code QOR4}, scenario digest and key (UTF), cell size,
 * sweeps, cell count, the actions (int) and values (double) of every cell, the 32-byte digest. The
 * scenario digest is {@link ScenarioWriter#digest}'s, over the scenario's canonical JSON, so that
 * renaming a field of a Java record changes no cache. A cache of the previous format ({@code QOR3},
 * its digests over the records' {@code toString()}) is still a qualmdp cache: it is replaced
 * without {@code --force}, recomputed by a run (its key is never taken for a new one) and still read
 * for the figures of the run that wrote it.
 */
public final class OracleCache {
    private static final int MAGIC = 0x514f5234; // "QOR4"
    /** The previous format's magic: digests over the records' {@code toString()}. */
    private static final int MAGIC_3 = 0x514f5233; // "QOR3"
    /** Bumped when the oracle's computation changes, so that older caches are not taken for new ones. */
    private static final String ALGORITHM = "oracle/2"; // 2: exact transitions as stencils away from obstacles

    private OracleCache() {
    }

    /** What an oracle for these inputs is keyed by: the digest of scenario, discount, options and algorithm. */
    public static String key(Scenario scenario, double gamma, Oracle.Options o) {
        return Hashes.sha256(ALGORITHM + "|" + ScenarioWriter.digest(scenario) + "|" + gamma + "|" + o);
    }

    /**
     * The oracle from {@code cache} when it holds a valid one for these inputs, else solved and, when
     * {@code write}, written there (atomically, replacing the file).
     */
    public static Oracle solve(Scenario scenario, World world, double gamma, Oracle.Options o, Path cache,
                               boolean write) {
        Oracle hit = Files.isRegularFile(cache, LinkOption.NOFOLLOW_LINKS) ? read(scenario, world, cache,
                key(scenario, gamma, o)) : null;
        if (hit != null) {
            return hit;
        }
        Oracle.requireFeasible(scenario, o);
        Oracle oracle = Oracle.solve(scenario, world, gamma, o);
        if (write) {
            write(cache, scenario, key(scenario, gamma, o), oracle);
        }
        return oracle;
    }

    /**
     * The valid cached oracle in {@code cache} for these inputs, or null (no such file, another
     * key, or damaged).
     */
    public static Oracle lookup(Scenario scenario, World world, double gamma, Oracle.Options o, Path cache) {
        return Files.isRegularFile(cache, LinkOption.NOFOLLOW_LINKS)
                ? read(scenario, world, cache, key(scenario, gamma, o)) : null;
    }

    /**
     * The oracle cached in {@code cache} for {@code scenario}, whatever settings it was solved with
     * (for the figures of a finished run).
     *
     * @throws InvalidInputException when the file is not a valid oracle cache of this scenario
     */
    public static Oracle read(Scenario scenario, World world, Path cache) {
        Oracle o = read(scenario, world, cache, null);
        if (o == null) {
            throw InvalidInputException.at(cache, "not a valid qualmdp oracle cache of scenario " + scenario.name()
                    + " (damaged, or of another scenario); run the scenario again to recompute it");
        }
        return o;
    }

    /** Writes {@code oracle} to {@code cache} atomically. */
    static void write(Path cache, Scenario scenario, String key, Oracle oracle) {
        OutputFiles.write(cache, true, out -> {
            MessageDigest md = sha256();
            DataOutputStream d = new DataOutputStream(new java.security.DigestOutputStream(out, md));
            d.writeInt(MAGIC);
            d.writeUTF(ScenarioWriter.digest(scenario));
            d.writeUTF(key);
            d.writeDouble(oracle.cell());
            d.writeInt(oracle.iterations());
            int[] policy = oracle.policyArray();
            double[] values = oracle.valuesArray();
            d.writeInt(policy.length);
            for (int p : policy) {
                d.writeInt(p);
            }
            for (double v : values) {
                d.writeDouble(v);
            }
            d.flush();
            out.write(md.digest());
        });
    }

    /**
     * True when {@code file} is an oracle cache as qualmdp writes them, of any scenario and settings:
     * a regular file (not a link) with the magic and an intact digest. Anything else of a cache's
     * name is not qualmdp's to replace without {@code --force}.
     */
    public static boolean isCache(Path file) {
        byte[] bytes = Files.isRegularFile(file, LinkOption.NOFOLLOW_LINKS) ? intact(file) : null;
        int magic = bytes != null && bytes.length >= 4 ? ByteBuffer.wrap(bytes).getInt() : 0;
        return magic == MAGIC || magic == MAGIC_3;
    }

    /** The bytes of {@code cache} before its digest when the digest matches them, else null. */
    private static byte[] intact(Path cache) {
        byte[] bytes;
        try {
            long size = Files.size(cache);
            if (size < 4 + 32 || size > Integer.MAX_VALUE - 8) {
                return null;
            }
            bytes = Files.readAllBytes(cache);
        } catch (IOException | OutOfMemoryError e) {
            return null;
        }
        if (bytes.length < 36) {
            return null;
        }
        byte[] body = Arrays.copyOf(bytes, bytes.length - 32);
        return MessageDigest.isEqual(sha256().digest(body), Arrays.copyOfRange(bytes, bytes.length - 32, bytes.length))
                ? body : null;
    }

    /** The cached oracle, or null when the file is damaged, of another scenario or (with a key) of other settings. */
    private static Oracle read(Scenario scenario, World world, Path cache, String key) {
        byte[] body = intact(cache);
        if (body == null) {
            return null;
        }
        try (DataInputStream in = new DataInputStream(new ByteArrayInputStream(body))) {
            int magic = in.readInt();
            // a cache of the previous format serves the figures of its run, never a run's lookup by key
            boolean previous = magic == MAGIC_3 && key == null;
            if (magic != MAGIC && !previous) {
                return null;
            }
            String digest = previous ? Hashes.sha256(scenario.toString()) : ScenarioWriter.digest(scenario);
            if (!in.readUTF().equals(digest)) {
                return null;
            }
            String k = in.readUTF();
            if (key != null && !k.equals(key)) {
                return null;
            }
            double cell = in.readDouble();
            int iterations = in.readInt();
            int n = in.readInt();
            if (!(cell > 0) || !Double.isFinite(cell) || n < 1 || (long) n * 12 != in.available()) {
                return null;
            }
            int actions = world.schema().actions().size();
            int[] pol = new int[n];
            double[] val = new double[n];
            for (int i = 0; i < n; i++) {
                pol[i] = in.readInt();
                if (pol[i] < 0 || pol[i] >= actions) {
                    return null;
                }
            }
            for (int i = 0; i < n; i++) {
                val[i] = in.readDouble();
                if (!Double.isFinite(val[i])) {
                    return null;
                }
            }
            return Oracle.restore(scenario, cell, pol, val, iterations);
        } catch (IOException e) {
            return null;
        }
    }

    private static MessageDigest sha256() {
        try {
            return MessageDigest.getInstance("SHA-256");
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException("SHA-256 missing from this JVM", e);
        }
    }
}
