package io.github.qualmdp.mdp;

import java.util.Arrays;
import java.util.List;

/**
 * A deterministic policy over flat states: {@code actions[state]} is an index into
 * {@code actionNames}, or {@link #NONE} for a state excluded from the model (never reached from
 * the observed states; see {@link FactoredMdp#restrictedToReachable(boolean[])}).
 */
public record Policy(List<String> actionNames, int[] actions) {
    /** The action of a state that the model excludes. */
    public static final int NONE = -1;

    public Policy {
        actionNames = List.copyOf(actionNames);
        actions = actions.clone();
        for (int s = 0; s < actions.length; s++) {
            if (actions[s] < NONE || actions[s] >= actionNames.size()) {
                throw new IllegalArgumentException("action " + actions[s] + " of state " + s + " is not one of "
                        + actionNames.size() + " actions");
            }
        }
    }

    /** A copy of the action indices. */
    @Override
    public int[] actions() {
        return actions.clone();
    }

    /** Number of states. */
    public int states() {
        return actions.length;
    }

    /** The action index of {@code state} ({@link #NONE} if excluded). */
    public int action(int state) {
        return actions[state];
    }

    /** Whether {@code state} has an action (it is part of the model). */
    public boolean isDefined(int state) {
        return actions[state] != NONE;
    }

    /** The action name of {@code state}, or {@code null} if the state is excluded. */
    public String actionName(int state) {
        int a = actions[state];
        return a == NONE ? null : actionNames.get(a);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Policy p && p.actionNames.equals(actionNames) && Arrays.equals(p.actions, actions);
    }

    @Override
    public int hashCode() {
        return 31 * actionNames.hashCode() + Arrays.hashCode(actions);
    }

    @Override
    public String toString() {
        return "Policy[states=" + actions.length + ", actions=" + actionNames + "]";
    }
}
