package io.github.qualmdp.learn;

import io.github.qualmdp.bn.Dbn;
import io.github.qualmdp.bn.DbnLearner;
import io.github.qualmdp.qtree.QState;

import java.util.List;
import java.util.Objects;

/**
 * A model file as read back and checked ({@link ModelJson#readView}), for figures, the viewer and
 * any Java caller: its kind ({@code qualitative}, {@code grid}, …), the compiled policy, the value
 * of every factored state (mixed-radix order, last factor fastest, as
 * {@link CompiledPolicy#stateOf}) and the DBN of every action, in the schema's action order.
 *
 * @param kind   the model's {@code kind} field
 * @param policy the policy, ready to act on continuous states
 * @param values one value per factored state
 * @param dbns   one transition model per action
 */
public record ModelView(String kind, CompiledPolicy policy, double[] values, List<Dbn> dbns) {
    public ModelView {
        Objects.requireNonNull(kind, "kind");
        Objects.requireNonNull(policy, "policy");
        dbns = List.copyOf(dbns);
        if (values.length != policy.states()) {
            throw new IllegalArgumentException("values has " + values.length + " entries for " + policy.states()
                    + " factored states");
        }
        values = values.clone();
    }

    /** The value of every factored state (a copy). */
    @Override
    public double[] values() {
        return values.clone();
    }

    /** The view of a model in memory: what {@link ModelJson#readView} reads back from its file. */
    public static ModelView of(LearnedModel m) {
        return new ModelView(m.kind().label(), m.policy(), m.solution().values(),
                m.dbns().stream().map(DbnLearner.Learned::dbn).toList());
    }

    /** The q-states of the model's Q-tree, in id order. */
    public List<QState> qstates() {
        return policy.abstraction().qtree().states();
    }

    /** The value of the factored state of a continuous state given in schema order. */
    public double value(double[] state) {
        return values[policy.stateOf(state)];
    }

    /** The value of factored state {@code s}. */
    public double valueOfState(int s) {
        return values[s];
    }

    /** The action name for a continuous state given in schema order. */
    public String actionName(double[] state) {
        return policy.actionNames().get(policy.act(state));
    }
}
