package io.github.qualmdp.viewer;

import io.github.qualmdp.chart.AreaGeometry;
import io.github.qualmdp.chart.RunData;
import io.github.qualmdp.learn.ModelView;
import io.github.qualmdp.sim.World;

import java.util.Locale;

/**
 * What the viewer says about a point of the area under the cursor: the position, the bound
 * sensors' values, and for a model its q-state, action and value (and the oracle's action and
 * value). Read from the run's files; nothing is recomputed.
 */
public final class HoverInfo {
    private HoverInfo() {
    }

    /** One line about {@code (x, y)} for {@code model} of {@code run} (null: the qualitative model); "" outside the area. */
    public static String describe(RunData run, ModelView model, double x, double y) {
        var a = run.plane().area();
        if (!(x >= a.xMin() && x <= a.xMax() && y >= a.yMin() && y <= a.yMax())) {
            return "";
        }
        ModelView m = model == null ? run.qualitative() : model;
        World w = run.world();
        StringBuilder b = new StringBuilder(w != null ? String.format(Locale.ROOT, "x %.2f m, y %.2f m", x, y)
                : String.format(Locale.ROOT, "%s %s, %s %s", run.plane().x(), AreaGeometry.number(x), run.plane().y(),
                AreaGeometry.number(y)));
        if (w != null && !w.isFree(x, y)) {
            return b.append("  |  obstacle").toString();
        }
        if (w != null) {
            b.append(String.format(Locale.ROOT, "  |  reward %s", AreaGeometry.rewardLabel(w.reward(x, y))));
            if (w.hasBoundSensors()) {
                b.append("  |  boundX ").append(World.BOUND_VALUES.get(w.boundX(x)))
                        .append(", boundY ").append(World.BOUND_VALUES.get(w.boundY(y)));
            }
        } else if (!run.plane().fixed().isEmpty()) {
            b.append("  |  ").append(run.plane().fixed());
        }
        double[] s = run.observe(x, y);
        b.append("  |  ").append(m.kind()).append(": ").append(AreaGeometry.qstateAt(run, m, x, y))
                .append(", action ").append(m.actionName(s))
                .append(String.format(Locale.ROOT, ", value %.3f", m.value(s)));
        if (run.oracle() != null) {
            b.append("  |  oracle: action ").append(World.ACTIONS.get(run.oracle().act(s)))
                    .append(String.format(Locale.ROOT, ", value %.3f", run.oracle().value(x, y)));
        }
        return b.toString();
    }
}
