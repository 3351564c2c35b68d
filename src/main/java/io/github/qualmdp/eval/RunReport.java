package io.github.qualmdp.eval;

import io.github.qualmdp.learn.Diagnostics;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.learn.ModelReport;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * {@code report.md} of one run: the comparison of the qualitative MDP with the grid baseline
 * against the oracle and a random walk, the Q-tree, and the learned DBN structures in words.
 * Holds no timings (they vary from run to run and live in {@code run.json}), so the same
 * scenario and seed give the same bytes.
 */
public final class RunReport {
    private RunReport() {
    }

    /** The Markdown text of the report. */
    public static String markdown(Experiment.Outcome o) {
        return markdown(o, null);
    }

    /**
     * The Markdown text of the report, with the refinement's splits and refined Q-tree when the
     * run refined, and the ablation table when {@code ablation} is not null.
     */
    public static String markdown(Experiment.Outcome o, List<Ablation.Row> ablation) {
        return markdown(o, ablation, null);
    }

    /**
     * The Markdown text of the report as {@link #markdown(Experiment.Outcome, List)}, with the
     * qualitative policy in words and the data diagnostics {@code d} (null: none).
     */
    public static String markdown(Experiment.Outcome o, List<Ablation.Row> ablation, Diagnostics d) {
        return markdown(o, ablation, d, null);
    }

    /**
     * The report as {@link #markdown(Experiment.Outcome, List, Diagnostics)}, with {@code legend}
     * ({@link ModelLegend}; null: none) under the comparison.
     */
    public static String markdown(Measurement o, List<Ablation.Row> ablation, Diagnostics d, String legend) {
        ScenarioResult r = o.result();
        StringBuilder b = new StringBuilder();
        b.append("# qualmdp run: ").append(o.name()).append("\n\n");
        b.append(o.description()).append("\n\n");
        b.append("Exploration: ").append(r.transitions()).append(" transitions, seed ").append(r.seed())
                .append(". Evaluation: ").append(r.oracle().episodes())
                .append(" episodes from ").append(o.starts()).append(", common random numbers, discount ")
                .append(o.discount()).append(".\n\n");
        b.append("## Comparison\n\n");
        b.append("| policy | q-states / cells | factored states | non-zero transitions | J (± s.e.) | normalized score |\n");
        b.append("|---|---:|---:|---:|---:|---:|\n");
        for (ModelScore m : r.models()) {
            b.append("| ").append(m.model()).append(" | ").append(m.qStates()).append(" | ").append(m.states())
                    .append(" | ").append(m.nonZeros()).append(" | ").append(j(m.returns()))
                    .append(" | ").append(ComparisonTable.num(m.score(), 3)).append(" |\n");
        }
        b.append("| oracle (").append(r.oracleStates()).append(" cells) | | | | ").append(j(r.oracle()))
                .append(" | 1 |\n");
        b.append("| random | | | | ").append(j(r.random())).append(" | 0 |\n\n");
        b.append("Normalized score = (J − J_random) / (J_oracle − J_random).\n\n");
        if (legend != null) {
            b.append(legend).append('\n');
        }
        b.append(ModelReport.qtree(o.qualitative()));
        b.append("## Policy (qualitative model)\n\n").append(ModelReport.policy(o.qualitative())).append('\n');
        if (d != null) {
            b.append(ModelReport.diagnostics(d));
        }
        if (o.refinement() != null) {
            b.append(refinement(o.refinement()));
        }
        if (ablation != null) {
            b.append("## Refinement ablation\n\nEach criterion alone and the default combination, refined from the "
                    + "same qualitative model with the same stopping rule, scored on the same episodes.\n\n")
                    .append(Ablation.markdown(ablation)).append('\n');
        }
        b.append("## Learned transition structures (qualitative model)\n\n");
        b.append(structures(o.qualitative()));
        b.append("\n## Learned transition structures (grid model)\n\n");
        b.append(structures(o.grid()));
        return b.toString();
    }

    /** The refinement section: settings, stop reason, every split and why, the refined Q-tree. */
    public static String refinement(io.github.qualmdp.refine.Refinement rf) {
        StringBuilder b = new StringBuilder("## Refinement\n\n");
        io.github.qualmdp.refine.RefineOptions ro = rf.options();
        b.append("Criteria: ").append(io.github.qualmdp.refine.RefineOptions.label(ro.criteria()))
                .append("; budget ").append(ro.maxQStates()).append(" q-states, at least ").append(ro.minSamples())
                .append(" samples on each side, minimum gain ").append(ro.minGain()).append(", at most ")
                .append(ro.maxRounds()).append(" rounds of ").append(ro.splitsPerRound()).append(" splits. ")
                .append(rf.splits().size()).append(" splits in ").append(rf.rounds()).append(" rounds; stopped: ")
                .append(rf.stopReason()).append(".\n\n");
        if (!rf.splits().isEmpty()) {
            b.append("| round | q-state | variable | threshold | criterion | gain |\n|---:|---|---|---:|---|---:|\n");
            for (io.github.qualmdp.refine.Split s : rf.splits()) {
                b.append("| ").append(s.round()).append(" | ").append(s.state()).append(" | ").append(s.variable())
                        .append(" | ").append(String.format(Locale.ROOT, "%.4f", s.threshold())).append(" | ")
                        .append(s.criterion().label()).append(" | ")
                        .append(String.format(Locale.ROOT, "%.4g", s.gain())).append(" |\n");
            }
            b.append("\nGain: reference, the reference model's Q-value kept per sample of the log; wall, the Gini "
                    + "impurity of blocked moves removed per sample; value and blocked, the fraction of the remaining "
                    + "squared error removed; reward-size "
                    + "and size-cap, the length of the halved side (m); gradient, the largest value difference to a "
                    + "neighbouring q-state times the halved side (value x m).\n\n");
            b.append("### Refined Q-tree\n\n")
                    .append(ModelReport.treeBlock(rf.model().abstraction().qtree(), "`refined-model.json`"));
        }
        return b.toString();
    }

    /** Each action's DBN in words: every t+1 node with its parents ({@link ModelReport#structures}). */
    public static String structures(LearnedModel m) {
        return ModelReport.structures(m);
    }

    private static String j(Returns r) {
        return r.episodes() > 1 ? String.format(Locale.ROOT, "%.3f ± %.3f", r.mean(), r.standardError())
                : String.format(Locale.ROOT, "%.3f ± –", r.mean());
    }
}
