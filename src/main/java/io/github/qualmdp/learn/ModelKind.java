package io.github.qualmdp.learn;

/** Which abstraction a learned model is built on. */
public enum ModelKind {
    /** The paper's q-states: one per leaf of the J48 reward tree. */
    QUALITATIVE("qualitative"),
    /** The paper's baseline: a uniform grid over the reward variables. */
    GRID("grid"),
    /** The paper's q-states split further after a first solution ({@code io.github.qualmdp.refine}). */
    REFINED("refined");

    private final String label;

    ModelKind(String label) {
        this.label = label;
    }

    /** The name used in files and tables. */
    public String label() {
        return label;
    }

    /** The kind whose {@link #label()} is {@code label}, or null. */
    public static ModelKind ofLabel(String label) {
        for (ModelKind k : values()) {
            if (k.label.equals(label)) {
                return k;
            }
        }
        return null;
    }
}
