package io.github.qualmdp.eval;

import io.github.qualmdp.data.TransitionDataset;
import io.github.qualmdp.files.RunRecord;
import io.github.qualmdp.learn.LearnedModel;
import io.github.qualmdp.refine.Refinement;

import java.util.Map;

/**
 * What one measured run on a simulated system made, whatever the system: the log, the models, the
 * scores and the timings, and the words a report and a record need about the system. The robot
 * world's {@link Experiment.Outcome} and a control system's {@link Experiment.SystemOutcome} are
 * the two kinds, so that a run's report and record are written by one code path.
 */
public interface Measurement {
    /** The system's name. */
    String name();

    /** One sentence on the system (a scenario's description, a control system's constants). */
    String description();

    /** Where evaluation episodes start, as the report says it ("uniformly drawn free starts"). */
    String starts();

    /** The discount the models were solved and scored at. */
    double discount();

    /** How the run record names the system and digests it. */
    RunRecord.Input input();

    /** The exploration log. */
    TransitionDataset data();

    /** The paper's qualitative model. */
    LearnedModel qualitative();

    /** The grid baseline. */
    LearnedModel grid();

    /** The refinement, or null when none was asked. */
    Refinement refinement();

    /** The refined model, or null. */
    default LearnedModel refined() {
        return refinement() == null ? null : refinement().model();
    }

    /** The scores of every policy. */
    ScenarioResult result();

    /** Milliseconds per stage. */
    Map<String, Long> timingsMillis();
}
