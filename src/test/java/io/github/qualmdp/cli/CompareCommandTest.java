package io.github.qualmdp.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.eval.OracleCache;
import io.github.qualmdp.files.RunLayout;
import io.github.qualmdp.files.RunStatus;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class CompareCommandTest {
    static CliHarness.Result compare(Path out, String... args) {
        String[] all = new String[4 + args.length];
        all[0] = "compare";
        all[1] = "one-goal";
        all[2] = "--seeds=1";
        all[3] = "--out=" + out;
        System.arraycopy(args, 0, all, 4, args.length);
        String[] tiny = {"--no-refine", "--transitions", "1500", "--eval-episodes", "50", "--repeat", "1",
            "--oracle-cell", "0.25", "--oracle-samples", "8"};
        String[] both = java.util.Arrays.copyOf(all, all.length + tiny.length);
        System.arraycopy(tiny, 0, both, all.length, tiny.length);
        return CliHarness.run(both);
    }

    @Test
    void aUsersFileOrLinkInTheOracleCacheFolderIsReplacedOnlyWithForce(@TempDir Path tmp) throws IOException {
        Path cache = Files.createDirectories(tmp.resolve("oracles"));
        Path mine = Files.writeString(cache.resolve(RunLayout.compareOracle("one-goal")), "my notes\n");
        CliHarness.Result r = compare(tmp.resolve("a"), "--oracle-cache", cache.toString());
        assertEquals(2, r.status(), r.err());
        assertTrue(r.err().contains(mine + ": exists and is not a qualmdp oracle cache; pass --force"), r.err());
        assertEquals("my notes\n", Files.readString(mine));
        assertFalse(Files.exists(tmp.resolve("a")), "refused before any work");

        Path victim = Files.writeString(tmp.resolve("victim.txt"), "the user's text\n");
        Files.delete(mine);
        Files.createSymbolicLink(mine, victim);
        r = compare(tmp.resolve("a"), "--oracle-cache", cache.toString());
        assertEquals(2, r.status(), r.err());
        assertTrue(r.err().contains("(a symbolic link)"), r.err());
        assertTrue(Files.isSymbolicLink(mine));

        r = compare(tmp.resolve("a"), "--oracle-cache", cache.toString(), "--force");
        assertEquals(0, r.status(), r.err());
        assertTrue(OracleCache.isCache(mine), "--force replaces the link with the cache");
        assertEquals("the user's text\n", Files.readString(victim));
        r = compare(tmp.resolve("b"), "--oracle-cache", cache.toString());
        assertEquals(0, r.status(), "qualmdp's own cache is reused without --force: " + r.err());
    }

    @Test
    void anOracleCacheThatIsTheOutputFolderIsTheFoldersOwn(@TempDir Path tmp) throws IOException {
        Path out = tmp.resolve("cmp");
        assertEquals(0, compare(out, "--oracle-cache", out.toString()).status());
        CliHarness.Result r = compare(out);
        assertEquals(0, r.status(), "the cache the first run left is listed in its manifest: " + r.err());
        assertEquals(RunStatus.State.COMPLETE, RunStatus.status(out).state());
    }
}
