package io.github.qualmdp.scenario;

import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.stream.LongStream;

/** Generated worlds shared by the tests of one JVM: each family's seeds 1..n, generated once. */
final class GeneratedFixtures {
    private static final Map<String, List<Scenario>> CACHE = new ConcurrentHashMap<>();

    private GeneratedFixtures() {
    }

    /** The worlds of {@code family} for seeds 1..{@code n}, in seed order. */
    static synchronized List<Scenario> worlds(WorldFamily family, int n) {
        List<Scenario> have = CACHE.get(family.name());
        if (have == null || have.size() < n) {
            have = LongStream.rangeClosed(1, n).parallel().mapToObj(s -> WorldGenerator.generate(family, s)).toList();
            CACHE.put(family.name(), have);
        }
        return have.subList(0, n);
    }
}
