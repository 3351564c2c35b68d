package io.github.qualmdp.bn;

/**
 * Which candidate parents a {@link K2} search may consider for a node, on top of the ordering's
 * rule (only predecessors). {@link #ANY} allows every predecessor.
 */
@FunctionalInterface
public interface ParentFilter {
    /** Every predecessor in the ordering may be a parent. */
    ParentFilter ANY = (child, parent) -> true;

    /** Whether {@code parent} may become a parent of {@code child} (both node indices). */
    boolean allows(int child, int parent);
}
