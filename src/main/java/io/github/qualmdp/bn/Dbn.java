package io.github.qualmdp.bn;

import io.github.qualmdp.data.DiscreteVariable;

import java.util.List;

/**
 * A two-stage dynamic Bayesian network: the transition model of one action. Its nodes are the
 * state variables at t (indices {@code 0 … n-1}) followed by the same variables at t+1
 * ({@code n … 2n-1}), in the temporal order {@code Q_t, d_t…, Q_t1, d_t1…}. Nodes at t have no
 * parents (they are given); {@code cpts.get(i)} is the CPT of node {@code n + i}, whose parents
 * all come before it in the order (the t slice and earlier t+1 nodes).
 */
public record Dbn(String action, List<DiscreteVariable> nodes, int sliceSize, List<Cpt> cpts) {
    public Dbn {
        nodes = List.copyOf(nodes);
        cpts = List.copyOf(cpts);
        if (sliceSize < 1 || nodes.size() != 2 * sliceSize) {
            throw new IllegalArgumentException(nodes.size() + " nodes for a slice of " + sliceSize);
        }
        if (cpts.size() != sliceSize) {
            throw new IllegalArgumentException(cpts.size() + " CPTs for " + sliceSize + " t+1 nodes");
        }
        for (int i = 0; i < sliceSize; i++) {
            Cpt c = cpts.get(i);
            int node = sliceSize + i;
            if (c.node() != node) {
                throw new IllegalArgumentException("CPT " + i + " is for node " + c.node() + ", expected " + node);
            }
            if (c.cardinality() != nodes.get(node).cardinality()) {
                throw new IllegalArgumentException("CPT of " + nodes.get(node).name() + " has cardinality "
                        + c.cardinality());
            }
            for (int j = 0; j < c.parents().length; j++) {
                int p = c.parents()[j];
                if (p < 0 || p >= node) {
                    throw new IllegalArgumentException("parent " + p + " of node " + node
                            + " does not come before it in the temporal order");
                }
                if (c.parentCardinalities()[j] != nodes.get(p).cardinality()) {
                    throw new IllegalArgumentException("parent " + nodes.get(p).name() + " cardinality mismatch");
                }
            }
        }
    }

    /** The CPT of the t+1 copy of state variable {@code var} (0-based within the slice). */
    public Cpt cptOf(int var) {
        return cpts.get(var);
    }

    /** The parents (node indices) of the t+1 copy of state variable {@code var}. */
    public int[] parentsOf(int var) {
        return cpts.get(var).parents();
    }
}
