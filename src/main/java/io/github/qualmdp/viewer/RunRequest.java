package io.github.qualmdp.viewer;

import io.github.qualmdp.job.Flags;

import java.nio.file.Path;
import java.util.List;
import java.util.Objects;

/**
 * The settings of the viewer's run panel: what {@code qualmdp run} is called with.
 *
 * @param scenario    bundled scenario name or scenario file
 * @param out         the output folder
 * @param seed        exploration seed
 * @param transitions transitions to explore (at least 1)
 * @param minLeaf     J48's minimum instances per leaf (at least 1)
 * @param maxParents  K2's most parents per node (at least 0)
 * @param score       K2's score: {@code ch}, {@code dirichlet} or {@code bdeu}
 */
public record RunRequest(String scenario, Path out, long seed, int transitions, int minLeaf, int maxParents,
                         String score) {
    public RunRequest {
        Objects.requireNonNull(scenario, "scenario");
        Objects.requireNonNull(out, "out");
        Objects.requireNonNull(score, "score");
        if (transitions < 1) {
            throw new IllegalArgumentException("transitions must be >= 1, got " + transitions);
        }
        if (minLeaf < 1) {
            throw new IllegalArgumentException("minLeaf must be >= 1, got " + minLeaf);
        }
        if (maxParents < 0) {
            throw new IllegalArgumentException("maxParents must be >= 0, got " + maxParents);
        }
    }

    /** The arguments of {@code qualmdp} for this run ({@code run SCENARIO --out DIR …}). */
    public List<String> args() {
        return List.of(Flags.RUN, scenario, Flags.OUT, out.toString(),
                Flags.SEED, Long.toString(seed), Flags.TRANSITIONS, Integer.toString(transitions),
                Flags.J48_MIN_LEAF, Integer.toString(minLeaf), Flags.MAX_PARENTS, Integer.toString(maxParents),
                Flags.SCORE, score);
    }
}
