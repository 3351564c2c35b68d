package io.github.qualmdp.files;

import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;

/**
 * What a folder holds of an earlier qualmdp run, read when a {@link RunFolder.Session} opens it: the
 * files that are provably qualmdp's ({@code ours}: those a record's manifest lists with a matching
 * digest, a verified cache, or the {@linkplain RunLayout#isOutputName output names} a killed run's
 * marker names), the names whose temporaries a killed run may have left ({@code listed}), the files
 * a record lists that changed since ({@code changed}, name to why), whether the folder is qualmdp's
 * at all, and a marker or record of a qualmdp name that does not parse as one. A marker or record is
 * read, never trusted: nothing it names beyond these rules counts as qualmdp's.
 *
 * @param ours          the earlier run's files present in the folder
 * @param listed        the names a killed run's marker lists
 * @param changed       files a record lists whose content changed since, with why
 * @param qualmdps      the folder holds a record or marker that parses
 * @param foreignMarker a file of the marker's name that does not parse as one
 * @param foreignRecord the name of a record file that does not parse as one, or null
 */
record EarlierRun(Set<String> ours, Set<String> listed, Map<String, String> changed, boolean qualmdps,
                  boolean foreignMarker, String foreignRecord) {
    /** What {@code dir}, whose entries (its lock aside) are {@code entries}, holds of an earlier run. */
    static EarlierRun of(Path dir, List<String> entries) {
        RunStatus.InProgress earlier = RunStatus.readMarker(dir.resolve(RunLayout.IN_PROGRESS));
        Set<String> ours = new TreeSet<>();
        boolean qualmdps = earlier != null;
        // a marker is read, not trusted: a name no qualmdp command writes (a user's notes.txt that a
        // tampered marker lists) is never the killed run's to delete
        List<String> killed = earlier == null ? List.of()
                : earlier.files().stream().filter(RunLayout::isOutputName).toList();
        ours.addAll(killed);
        Map<String, String> changed = new LinkedHashMap<>();
        // a marker is written whole (temporary, then move): a file of its name that does not parse
        // as one is not qualmdp's, and is replaced only under force
        boolean foreignMarker = earlier == null
                && Files.exists(dir.resolve(RunLayout.IN_PROGRESS), LinkOption.NOFOLLOW_LINKS);
        if (foreignMarker) {
            changed.put(RunLayout.IN_PROGRESS, "not a qualmdp in-progress marker (it does not parse as one)");
        }
        String foreignRecord = null;
        for (String n : RunLayout.RECORDS) {
            Path p = dir.resolve(n);
            if (!Files.exists(p, LinkOption.NOFOLLOW_LINKS)) {
                continue;
            }
            RunRecord r = RunStatus.readRecord(p);
            if (r == null) {
                if (!ours.contains(n)) {
                    foreignRecord = n;
                }
                continue;
            }
            qualmdps = true;
            ours.add(n);
            for (RunRecord.FileEntry f : r.files()) {
                String why = Files.exists(dir.resolve(f.name()), LinkOption.NOFOLLOW_LINKS)
                        ? RunStatus.mismatch(dir.resolve(f.name()), f) : null;
                if (why == null || RunLayout.isCache(f.name())) {
                    ours.add(f.name()); // a cache is checked by its own digests when it is read
                } else {
                    changed.put(f.name(), why + " (" + n + " lists it)");
                }
            }
        }
        // a qualmdp temporary outlives its write only under a marker (a killed run's, naming every
        // file it may leave) or as the marker's own (a run killed while writing it, proved by its
        // content): a temporary of a name only a record lists was not left by qualmdp
        Set<String> listed = new TreeSet<>(killed);
        ours.retainAll(entries);
        changed.keySet().removeAll(ours);
        return new EarlierRun(ours, listed, changed, qualmdps, foreignMarker, foreignRecord);
    }
}
