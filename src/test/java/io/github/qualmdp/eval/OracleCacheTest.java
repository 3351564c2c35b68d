package io.github.qualmdp.eval;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.scenario.Scenario;
import io.github.qualmdp.scenario.Scenarios;
import io.github.qualmdp.sim.World;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class OracleCacheTest {
    static Scenario scenario;
    static World world;
    static Oracle.Options options;
    static Oracle fresh;

    @TempDir
    Path tmp;

    @BeforeAll
    static void solve() {
        scenario = Scenarios.load("one-goal");
        world = new World(scenario);
        options = new Oracle.Options(0.25, 8, 7L);
        fresh = Oracle.solve(scenario, world, scenario.discount(), options);
    }

    Path cached() {
        Path f = tmp.resolve("oracle.bin");
        OracleCache.solve(scenario, world, scenario.discount(), options, f, true);
        return f;
    }

    static void assertSameOracle(Oracle a, Oracle b) {
        assertArrayEquals(a.policyArray(), b.policyArray());
        assertArrayEquals(a.valuesArray(), b.valuesArray());
    }

    /** Where the actions start: magic, two UTF strings (2-byte length + 64 hex each), cell, sweeps, count. */
    static int actionsOffset() {
        return 4 + 2 * (2 + 64) + 8 + 4 + 4;
    }

    @Test
    void aValidCacheIsReadBackExactly() {
        Path f = cached();
        Oracle hit = OracleCache.lookup(scenario, world, scenario.discount(), options, f);
        assertNotNull(hit);
        assertSameOracle(fresh, hit);
        assertSameOracle(fresh, OracleCache.read(scenario, world, f));
    }

    @Test
    void zeroedActionsAreDetectedAndRecomputed() throws IOException {
        Path f = cached();
        byte[] b = Files.readAllBytes(f);
        Arrays.fill(b, actionsOffset(), actionsOffset() + 4 * fresh.states(), (byte) 0);
        Files.write(f, b);
        assertNull(OracleCache.lookup(scenario, world, scenario.discount(), options, f), "its digest no longer matches");
        assertThrows(InvalidInputException.class, () -> OracleCache.read(scenario, world, f));
        Oracle again = OracleCache.solve(scenario, world, scenario.discount(), options, f, true);
        assertSameOracle(fresh, again);
        assertNotNull(OracleCache.lookup(scenario, world, scenario.discount(), options, f), "rewritten valid");
    }

    @Test
    void anInvalidActionIsRefusedEvenWithAMatchingDigest() throws Exception {
        Path f = cached();
        byte[] b = Files.readAllBytes(f);
        ByteBuffer.wrap(b).putInt(actionsOffset(), 7);
        byte[] body = Arrays.copyOf(b, b.length - 32);
        byte[] digest = java.security.MessageDigest.getInstance("SHA-256").digest(body);
        System.arraycopy(digest, 0, b, b.length - 32, 32);
        Files.write(f, b);
        assertNull(OracleCache.lookup(scenario, world, scenario.discount(), options, f));
    }

    @Test
    void aTruncatedOrForeignFileIsNoCache() throws IOException {
        Path f = cached();
        byte[] b = Files.readAllBytes(f);
        Files.write(f, Arrays.copyOf(b, b.length / 2));
        assertNull(OracleCache.lookup(scenario, world, scenario.discount(), options, f));
        Files.writeString(f, "not an oracle");
        assertNull(OracleCache.lookup(scenario, world, scenario.discount(), options, f));
        Files.write(f, new byte[0]);
        assertNull(OracleCache.lookup(scenario, world, scenario.discount(), options, f));
    }

    @Test
    void aCacheOfOtherInputsIsNotUsed() {
        Path f = cached();
        assertNull(OracleCache.lookup(scenario, world, 0.95, options, f), "another discount");
        assertNull(OracleCache.lookup(scenario, world, scenario.discount(), new Oracle.Options(0.25, 8, 8L), f));
        Scenario mixed = Scenarios.load("mixed");
        World mw = new World(mixed);
        assertNull(OracleCache.lookup(mixed, mw, mixed.discount(), options, f), "another scenario");
        InvalidInputException e = assertThrows(InvalidInputException.class, () -> OracleCache.read(mixed, mw, f));
        assertTrue(e.getMessage().contains("another scenario"), e.getMessage());
    }

    @Test
    void solvingWithoutWriteLeavesTheFileAsItWas() throws IOException {
        Path f = cached();
        byte[] before = Files.readAllBytes(f);
        Scenario mixed = Scenarios.load("mixed");
        OracleCache.solve(mixed, new World(mixed), mixed.discount(), options, f, false);
        assertArrayEquals(before, Files.readAllBytes(f));
        assertEquals(fresh.states(), OracleCache.read(scenario, world, f).states());
    }

    /**
     * A cache as the previous format wrote it, by that format's layout (magic QOR3, digests over the
     * records' toString()), written here independently of OracleCache's writer.
     */
    static byte[] previousFormat(Oracle o) throws Exception {
        java.io.ByteArrayOutputStream bytes = new java.io.ByteArrayOutputStream();
        java.io.DataOutputStream d = new java.io.DataOutputStream(bytes);
        d.writeInt(0x514f5233);
        d.writeUTF(io.github.qualmdp.files.Hashes.sha256(scenario.toString()));
        d.writeUTF(io.github.qualmdp.files.Hashes.sha256("oracle/2|" + scenario + "|" + scenario.discount() + "|"
                + options));
        d.writeDouble(o.cell());
        d.writeInt(o.iterations());
        d.writeInt(o.policyArray().length);
        for (int a : o.policyArray()) {
            d.writeInt(a);
        }
        for (double v : o.valuesArray()) {
            d.writeDouble(v);
        }
        d.flush();
        byte[] body = bytes.toByteArray();
        byte[] sum = java.security.MessageDigest.getInstance("SHA-256").digest(body);
        byte[] all = Arrays.copyOf(body, body.length + sum.length);
        System.arraycopy(sum, 0, all, body.length, sum.length);
        return all;
    }

    @Test
    void aCacheOfThePreviousFormatIsQualmdpsIsRecomputedByARunAndStillServesItsFigures() throws Exception {
        Path f = tmp.resolve("oracle.bin");
        Files.write(f, previousFormat(fresh));
        assertTrue(OracleCache.isCache(f), "replaced without --force: it is qualmdp's");
        assertNull(OracleCache.lookup(scenario, world, scenario.discount(), options, f),
                "its key over toString() is never taken for a new one");
        assertSameOracle(fresh, OracleCache.read(scenario, world, f));
        Oracle again = OracleCache.solve(scenario, world, scenario.discount(), options, f, true);
        assertSameOracle(fresh, again);
        assertEquals(0x514f5234, ByteBuffer.wrap(Files.readAllBytes(f)).getInt(), "rewritten in the new format");
        assertNotNull(OracleCache.lookup(scenario, world, scenario.discount(), options, f));
    }

    @Test
    void theScenarioDigestIsTheSha256OfItsCanonicalJsonFile() throws Exception {
        Path file = tmp.resolve("s.json");
        Files.writeString(file, io.github.qualmdp.scenario.ScenarioWriter.json(scenario));
        byte[] sum = java.security.MessageDigest.getInstance("SHA-256").digest(Files.readAllBytes(file));
        StringBuilder hex = new StringBuilder();
        for (byte b : sum) {
            hex.append(String.format("%02x", b));
        }
        assertEquals(hex.toString(), io.github.qualmdp.scenario.ScenarioWriter.digest(scenario));
        // the file read back is the same scenario, with the same digest; another discount is another
        assertEquals(hex.toString(), io.github.qualmdp.scenario.ScenarioWriter.digest(Scenarios.read(file)));
        assertTrue(!hex.toString().equals(io.github.qualmdp.scenario.ScenarioWriter.digest(
                scenario.withDiscount(0.5))));
    }
}
