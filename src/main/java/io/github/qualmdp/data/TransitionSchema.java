package io.github.qualmdp.data;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Objects;
import java.util.Set;

/**
 * The shape of a transition log: the state variables (each at t and at t+1), the action attribute
 * with its values, and the numeric reward attribute. The attribute order of the exploration ARFF
 * (docs/architecture.md §3) is {@code v_t…, action, v_t1…, reward}.
 */
public record TransitionSchema(List<StateVariable> variables, String actionName, List<String> actions,
                               String rewardName) {
    /** Default name of the action attribute. */
    public static final String ACTION = "action";
    /** Default name of the reward attribute. */
    public static final String REWARD = "reward";

    public TransitionSchema {
        variables = List.copyOf(variables);
        actions = List.copyOf(actions);
        Objects.requireNonNull(actionName, "actionName");
        Objects.requireNonNull(rewardName, "rewardName");
        if (variables.isEmpty()) {
            throw new IllegalArgumentException("a transition schema needs at least one state variable");
        }
        if (actions.isEmpty()) {
            throw new IllegalArgumentException("a transition schema needs at least one action");
        }
        if (actions.stream().distinct().count() != actions.size()) {
            throw new IllegalArgumentException("duplicate actions " + actions);
        }
        Set<String> names = new HashSet<>();
        // the fields are not assigned yet inside a compact constructor: list the names from the parameters
        List<String> all = new ArrayList<>();
        variables.forEach(v -> all.add(v.atT()));
        all.add(actionName);
        variables.forEach(v -> all.add(v.atT1()));
        all.add(rewardName);
        for (String n : all) {
            if (!names.add(n)) {
                throw new IllegalArgumentException("duplicate attribute name " + n);
            }
        }
    }

    /** Schema with the default {@code action} and {@code reward} attribute names. */
    public TransitionSchema(List<StateVariable> variables, List<String> actions) {
        this(variables, ACTION, actions, REWARD);
    }

    /** The attribute names in file order: {@code v_t…, action, v_t1…, reward}. */
    public List<String> attributeNames() {
        List<String> out = new ArrayList<>();
        variables.forEach(v -> out.add(v.atT()));
        out.add(actionName);
        variables.forEach(v -> out.add(v.atT1()));
        out.add(rewardName);
        return out;
    }

    /** Number of state variables (per time slice). */
    public int size() {
        return variables.size();
    }

    public StateVariable variable(int i) {
        return variables.get(i);
    }

    /** Index of the variable with base name {@code name}, or -1. */
    public int indexOf(String name) {
        for (int i = 0; i < variables.size(); i++) {
            if (variables.get(i).name().equals(name)) {
                return i;
            }
        }
        return -1;
    }

    /** Index of {@code action} among the actions, or -1. */
    public int actionIndex(String action) {
        return actions.indexOf(action);
    }
}
