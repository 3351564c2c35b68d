package io.github.qualmdp.refine;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.List;

import org.junit.jupiter.api.Test;

/** The registry: every criterion parses by its label, and the refusal lists every label, in order. */
class CriterionRegistryTest {
    @Test
    void everyLabelParsesAndTheRefusalListsThemAll() {
        List<String> labels = Arrays.stream(Criterion.values()).map(Criterion::label).toList();
        assertEquals(labels, Criterion.labels());
        for (Criterion c : Criterion.values()) {
            assertEquals(c, Criterion.parse(c.label()));
            assertEquals(c, Criterion.parse(" " + c.label().toUpperCase(java.util.Locale.ROOT).replace('-', '_')));
        }
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> Criterion.parse("nope"));
        assertEquals("unknown refinement criterion 'nope', expected one of reward-size, wall, gap, obstacle, extent, "
                + "size-cap, reference, spread, regret, value, policy, blocked, gradient", e.getMessage());
        List<String> listed = new java.util.ArrayList<>();
        new Criterion.Labels().forEach(listed::add);
        assertEquals(labels, listed);
    }

    @Test
    void whatACriterionReadsFollowsFromItsEntry() {
        for (Criterion c : Criterion.values()) {
            assertTrue(!(c.readsMap() && c.readsReference()), c.label());
        }
        assertEquals(List.of(Criterion.OBSTACLE), Arrays.stream(Criterion.values()).filter(Criterion::readsMap).toList());
        assertEquals(List.of(Criterion.REFERENCE, Criterion.SPREAD, Criterion.REGRET),
                Arrays.stream(Criterion.values()).filter(Criterion::readsReference).toList());
    }
}
